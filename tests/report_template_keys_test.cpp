// Every tag of every report template is a key of the data it is rendered with
// (report/report/template_keys.hpp): the has_operating bug of issue #16, where
// {{#`has_operating`}} never matched and the report said "no operating range" above a margin
// table, is caught here and by every report a test renders (render.cpp refuses unknown keys).
#include <gtest/gtest.h>

#include <string>

#include "report/design_report.hpp"
#include "report/render.hpp"
#include "report/template_keys.hpp"
#include "report/templates.hpp"
#include "rotor/case_results.hpp"
#include "rotor/io/case_file.hpp"

namespace rotor::report {
namespace {

using kainjow::mustache::data;
using kainjow::mustache::list;
using Strings = std::vector<std::string>;

TEST(TemplateKeys, ABacktickedSectionKeyIsUnresolved) {
  data d;
  d.set("has_operating", true);
  d.set("from", "9000");
  const std::string text = "{{#`has_operating`}}from {{from}}{{/`has_operating`}}";
  EXPECT_EQ(unresolved_template_keys(text, d, {}), (Strings{"#`has_operating`"}));
  EXPECT_EQ(unresolved_template_keys("{{#has_operating}}from {{from}}{{/has_operating}}", d, {}),
            Strings{});
}

TEST(TemplateKeys, KeysInsideListItemsResolveInEachItemOrOutside) {
  data item;
  item.set("label", "a");
  list items;
  items.push_back(item);
  data d;
  d.set("items", items);
  d.set("title", "t");
  EXPECT_EQ(unresolved_template_keys("{{#items}}{{label}} {{title}} {{lable}}{{/items}}", d, {}),
            (Strings{" lable"}));
}

TEST(TemplateKeys, ASectionThatRendersNothingIsNotChecked) {
  data d;
  d.set("flag", false);
  d.set("empty", list{});
  d.set("on", true);
  EXPECT_EQ(unresolved_template_keys("{{#flag}}{{x}}{{/flag}}{{#empty}}{{y}}{{/"
                                     "empty}}{{^on}}{{z}}{{/on}}{{^flag}}{{w}}{{/flag}}",
                                     d, {}),
            (Strings{" w"}));
}

TEST(TemplateKeys, PartialsAreCheckedInTheirContextAndUnknownPartialsListed) {
  data d;
  d.set("a", "1");
  EXPECT_EQ(unresolved_template_keys("{{> p}}{{> q}}", d, {{"p", "{{a}} {{{b}}}"}}),
            (Strings{" b", ">q"}));
}

TEST(TemplateKeys, UnbalancedSectionsAreListed) {
  data d;
  d.set("a", true);
  EXPECT_EQ(unresolved_template_keys("{{#a}}x", d, {}), (Strings{"/a"}));
  EXPECT_EQ(unresolved_template_keys("x{{/a}}", d, {}), (Strings{"/a"}));
}

TEST(TemplateKeys, RenderingWithAnUnknownKeyThrows) {
  data d;  // design_campbell_warning uses {{warning}}
  EXPECT_THROW(render_prose("prose/design_campbell_warning.md", d), std::logic_error);
  d.set("warning", "w");
  EXPECT_NO_THROW(render_prose("prose/design_campbell_warning.md", d));
}

// Static: every tag of every embedded template is a plain key (no backticks, spaces or
// punctuation inside the braces) and every section is closed.
TEST(TemplateKeys, EveryEmbeddedTemplateUsesPlainKeysInBalancedSections) {
  ASSERT_FALSE(embedded_templates().empty());
  for (const auto& [name, text] : embedded_templates()) {
    SCOPED_TRACE(name);
    std::vector<std::string> open;
    for (const TemplateTag& tag : template_tags(text)) {
      if (tag.kind == '!') continue;
      EXPECT_TRUE(is_plain_key(tag.key)) << "tag {{" << tag.kind << tag.key << "}}";
      if (tag.kind == '#' || tag.kind == '^') open.push_back(tag.key);
      if (tag.kind == '/') {
        ASSERT_FALSE(open.empty()) << "{{/" << tag.key << "}} closes nothing";
        EXPECT_EQ(open.back(), tag.key);
        open.pop_back();
      }
    }
    EXPECT_TRUE(open.empty());
  }
}

// Dynamic: the design report of a case with an operating range and of one without renders in
// both formats (each template's keys checked against the data actually given), and the
// operating-range sentence takes the branch the case calls for.
TEST(TemplateKeys, DesignReportsWithAndWithoutOperatingRangeRenderWithKnownKeys) {
  for (const std::string& file : {std::string(ROTOR_TEST_DATA_DIR) + "/report/escaping.toml",
                                  std::string(ROTOR_CASES_DIR) + "/thesis/case2-full-2el.toml"}) {
    SCOPED_TRACE(file);
    const Case c = load_case(file);
    const BuiltReport built = build_design_report(c, run_case(c), "0123456789abcdef");
    std::string md;
    ASSERT_NO_THROW(md = render_markdown(built.document));
    ASSERT_NO_THROW(render_html(built.document));
    const bool says_none = md.find("gives no operating speed range") != std::string::npos;
    EXPECT_EQ(says_none, !c.operating.has_value());
    EXPECT_EQ(md.find("The operating range of this case is") != std::string::npos,
              c.operating.has_value());
  }
}

}  // namespace
}  // namespace rotor::report
