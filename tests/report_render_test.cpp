// Reports from case text that tries to inject markup: every format shows it as text
// (report/report/render.hpp, design_report.hpp, definition_report.hpp).
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "report/definition.hpp"
#include "report/definition_report.hpp"
#include "report/design_report.hpp"
#include "report/render.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/case_file.hpp"
#include "support/control_characters.hpp"

namespace rotor::report {
namespace {

const std::string kDir = std::string(ROTOR_TEST_DATA_DIR) + "/report";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class DesignReportOfHostileCase : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Case c = load_case(kDir + "/escaping.toml");
    built_ = new BuiltReport(build_design_report(c, run_case(c), "0123456789abcdef"));
    html_ = new std::string(render_html(built_->document));
    md_ = new std::string(render_markdown(built_->document));
  }
  static void TearDownTestSuite() {
    delete built_;
    delete html_;
    delete md_;
  }
  static BuiltReport* built_;
  static std::string* html_;
  static std::string* md_;
};
BuiltReport* DesignReportOfHostileCase::built_ = nullptr;
std::string* DesignReportOfHostileCase::html_ = nullptr;
std::string* DesignReportOfHostileCase::md_ = nullptr;

TEST_F(DesignReportOfHostileCase, HtmlShowsTheTitleAsText) {
  EXPECT_FALSE(contains(*html_, "<script>"));
  EXPECT_TRUE(contains(*html_, "<title>&lt;script&gt;alert(1)&lt;/script&gt; &amp; |"));
  EXPECT_TRUE(contains(*html_, "<h1>&lt;script&gt;alert(1)&lt;/script&gt;"));
  EXPECT_FALSE(contains(*html_, "<img src=x"));
  EXPECT_FALSE(contains(*html_, "<svg onload"));
  EXPECT_FALSE(contains(*html_, "<b>"));
  EXPECT_TRUE(contains(*html_, "&lt;svg onload=alert(4)&gt;"));  // the bearing name, a table cell
}

TEST_F(DesignReportOfHostileCase, MarkdownShowsTheTitleAsText) {
  EXPECT_FALSE(contains(*md_, "<script>"));
  EXPECT_FALSE(contains(*md_, "<img src=x"));
  EXPECT_TRUE(contains(*md_,
                       "# &lt;script&gt;alert(1)&lt;/script&gt; &amp; \\| \\*bold\\* "
                       "\\[link\\](javascript:alert(2)) &lt;b&gt;"));
  // A table cell with a pipe stays one cell.
  EXPECT_TRUE(contains(*md_, "| &lt;svg onload=alert(4)&gt; |"));
}

TEST_F(DesignReportOfHostileCase, HasEveryPartOfADesignReport) {
  for (const char* id : {"id=\"model\"", "id=\"critical-speeds\"", "id=\"response\"",
                         "id=\"peaks\"", "id=\"orbits\"", "id=\"methods\"", "id=\"versions\""})
    EXPECT_TRUE(contains(*html_, id)) << id;
  // Every figure the document shows is one the report writes, and the reverse.
  std::size_t shown = 0;
  for (const ReportSection& s : built_->document.sections)
    for (const Block& b : s.blocks)
      if (b.kind == Block::Kind::kFigure && !b.figure.stem.empty()) {
        ++shown;
        EXPECT_TRUE(contains(*html_, "src=\"figures/" + b.figure.stem + ".svg\""));
        EXPECT_TRUE(contains(*md_, "(figures/" + b.figure.stem + ".png)"));
      }
  EXPECT_EQ(shown, built_->figures.size());
  // The damped rotor has an operating range: the peak table gives a verdict.
  EXPECT_TRUE(contains(*html_, "class=\"num pass\"") || contains(*html_, "class=\"fail\"") ||
              contains(*html_, "class=\"pass\""));
}

TEST_F(DesignReportOfHostileCase, RenderingIsDeterministic) {
  EXPECT_EQ(render_html(built_->document), *html_);
  EXPECT_EQ(render_markdown(built_->document), *md_);
}

TEST(DefinitionReport, FigureLabelsFromTheDefinitionAreEscapedMarkup) {
  const ReportDefinition d = load_report_definition(kDir + "/small_report.toml");
  Evaluator evaluator(kDir);
  const BuiltReport built = build_definition_report(d, evaluator);
  ASSERT_EQ(built.figures.size(), 3u);
  const auto* chart = std::get_if<plot::XYChart>(&built.figures[1].figure);
  ASSERT_NE(chart, nullptr);
  ASSERT_FALSE(chart->series.empty());
  EXPECT_EQ(chart->series[0].label, "midspan &lt;b&gt;bold&lt;/b&gt;");
  ASSERT_EQ(chart->markers.size(), 1u);
  EXPECT_EQ(chart->markers[0].label, "&lt;marker&gt; &amp; co");
  const std::string html = render_html(built.document);
  EXPECT_TRUE(contains(html, "Small &lt;report&gt; &amp; test"));
  EXPECT_FALSE(contains(html, "<b>raw HTML</b>"));  // cmark's safe mode
  EXPECT_TRUE(contains(html, "first &lt;critical&gt; | speed"));
  const std::string md = render_markdown(built.document);
  EXPECT_TRUE(contains(md, "first &lt;critical&gt; \\| speed"));
}

TEST(DefinitionReport, TableDifferencesAreComputedFromTheRow) {
  const ReportDefinition d = load_report_definition(kDir + "/small_report.toml");
  Evaluator evaluator(kDir);
  const BuiltReport built = build_definition_report(d, evaluator);
  const Table* table = nullptr;
  for (const ReportSection& s : built.document.sections)
    for (const Block& b : s.blocks)
      if (b.kind == Block::Kind::kTable && b.table.number == "1") table = &b.table;
  ASSERT_NE(table, nullptr);
  const auto& row = table->rows.at(0);
  // The critical speed, then (value - 5000) / 5000 in percent, recomputed here from the text.
  const double value = std::stod(row[2].text);
  const double expected = 100.0 * (value - 5000.0) / 5000.0;
  EXPECT_NEAR(std::stod(row[3].text), expected, 0.006);  // printed to 0.01 %
}

TEST(EscapeHtml, EscapesAsMustacheDoes) {
  EXPECT_EQ(escape_html("<a href=\"x\">'&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&apos;&amp;&apos;&lt;/a&gt;");
  EXPECT_EQ(escape_html("Rotor — 25 in\tline\nnext"), "Rotor — 25 in\tline\nnext");
}

using rotor::testing::has_control_character;
const std::string& kControls = rotor::testing::kControlCharacters;
const std::string& kReplaced = rotor::testing::kControlCharactersReplaced;

TEST(EscapeHtml, ControlCharactersBecomeReplacementCharacters) {
  EXPECT_EQ(escape_html(kControls), kReplaced);
}

TEST(RenderDocument, NoControlCharacterReachesEitherFormat) {
  Document doc;
  doc.title = kControls;
  doc.subtitle = kControls;
  doc.facts = {{kControls, kControls}};
  ReportSection section{"s", kControls, {prose_block("Prose " + kControls)}};
  Table t;
  t.id = "t";
  t.caption = kControls;
  t.header = {kControls};
  t.rows = {{text_cell(kControls)}};
  t.note = kControls;
  section.blocks.push_back(table_block(t));
  Figure f;
  f.id = "f";
  f.caption = kControls;
  f.note = kControls;
  f.assumption = kControls;
  f.pending = kControls;
  section.blocks.push_back(figure_block(f));
  doc.sections.push_back(section);
  const std::string html = render_html(doc);
  const std::string md = render_markdown(doc);
  EXPECT_FALSE(has_control_character(html));
  EXPECT_FALSE(has_control_character(md));
  EXPECT_TRUE(contains(html, "<title>" + kReplaced + "</title>"));
  EXPECT_TRUE(contains(md, "# " + kReplaced + "\n"));
}

// Definition prose (F6): report.md dropped nothing of it; it must show what report.html shows.
TEST(RenderDocument, MarkdownProseHasNoRawHtmlOrScriptLinks) {
  Document doc;
  doc.title = "t";
  ReportSection section{"s", "S", {}};
  for (const char* prose :
       {"<script>alert(1)</script>\n\nAfter.", "An <img src=x onerror=alert(1)>.",
        "<iframe src=\"https://example.com/\"></iframe>", "<style>body{display:none}</style>",
        "[x](javascript:alert(1))", "<a href=\"javascript:alert(1)\">x</a>"})
    section.blocks.push_back(prose_block(prose));
  doc.sections.push_back(section);
  const std::string md = render_markdown(doc);
  const std::string html = render_html(doc);
  const std::string body = html.substr(html.find("<main>"));  // past the template's own <style>
  for (const char* bad : {"<script", "onerror", "<iframe", "<style", "javascript:"}) {
    EXPECT_FALSE(contains(md, bad)) << bad;
    EXPECT_FALSE(contains(body, bad)) << bad;
  }
  EXPECT_FALSE(contains(md, "<a href"));  // the link's text stays, as in the HTML
  EXPECT_TRUE(contains(body, "<p><a href=\"\">x</a></p>"));
}

// A Campbell diagram whose modes could not be told apart (CampbellDiagram::warning) says so in
// the design report, above the figure.
TEST(DesignReport, AnAmbiguousCampbellDiagramSaysSo) {
  const Case c = parse_case(
      "[case]\nname = \"c\"\nunits = \"SI\"\n\n[[material]]\nname = \"steel\"\nE = 2.1e11\n"
      "density = 7850\n\n[[section]]\nlength = 0.6\nod = 0.05\n\n[[section]]\nlength = 0.6\n"
      "od = 0.05\n\n[[bearing]]\nnode = 1\nk = 1e7\nc = 1e3\n\n[[bearing]]\nnode = 3\nk = 1e7\n"
      "c = 1e3\n\n[[unbalance]]\nnode = 2\namount = 1e-4\n\n[sweep]\nfrom = 100\nto = 8000\n"
      "points = 30\n\n[campbell]\nspeeds = { from = 500, to = 8000, points = 3 }\nmodes = 2\n",
      "c.toml");
  CaseResults results = run_case(c);
  ASSERT_FALSE(results.campbell.points.empty());
  results.campbell.warning = "modes could not be told apart";
  const std::string md =
      render_markdown(build_design_report(c, results, "0123456789abcdef").document);
  EXPECT_TRUE(contains(md,
                       "**The mode numbers, crossings and onsets of this diagram are not "
                       "vouched for:** modes could not be told apart."))
      << md;
}

}  // namespace
}  // namespace rotor::report
