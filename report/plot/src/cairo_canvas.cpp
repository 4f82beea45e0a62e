#include "rotor/plot/cairo_canvas.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <pango/pangocairo.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>

#include "rotor/plot/control_characters.hpp"
#include "rotor/plot/theme.hpp"

namespace rotor::plot {

namespace {

void replace_all(std::string& s, std::string_view from, std::string_view to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos)) {
    s.replace(pos, from.size(), to);
    pos += to.size();
  }
}

// Pango 1.50 sizes <sup>/<sub> from the font's OS/2 metrics, which for DejaVu Sans gives an
// exponent larger than its base; spell them out as a relative size and shift instead.
// Control characters other than tab and newline become U+FFFD first: escape_markup already
// removes them from case text, and a NUL in markup built elsewhere would cut the text short.
std::string portable_markup(std::string_view markup) {
  std::string s = replace_control_characters(markup, "\t\n");
  replace_all(s, "<sup>", R"(<span size="70%" baseline_shift="superscript">)");
  replace_all(s, "<sub>", R"(<span size="70%" baseline_shift="subscript">)");
  replace_all(s, "</sup>", "</span>");
  replace_all(s, "</sub>", "</span>");
  return s;
}

}  // namespace

struct CairoCanvas::Impl {
  cairo_t* cr = nullptr;
  PangoLayout* layout = nullptr;
  PangoFontDescription* font = nullptr;
  // Logical extents and baseline (Pango units) of the markup last set on `layout`.
  PangoRectangle logical{};
  int baseline = 0;

  void set_source(const Colour& c) const { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

  void lay_out(std::string_view markup, const TextStyle& style) {
    pango_font_description_set_size(font,
                                    static_cast<int>(std::lround(style.size_pt * PANGO_SCALE)));
    pango_font_description_set_weight(font, style.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
    pango_font_description_set_style(font, style.italic ? PANGO_STYLE_ITALIC : PANGO_STYLE_NORMAL);
    pango_layout_set_font_description(layout, font);
    // <sup> and <sub> scale from the context's font, not the layout's: keep them in step.
    pango_context_set_font_description(pango_layout_get_context(layout), font);
    pango_layout_context_changed(layout);
    const std::string text = portable_markup(markup);
    // Checking first keeps a caller's stray "&" from blanking the label: it is shown as typed.
    if (pango_parse_markup(text.c_str(), static_cast<int>(text.size()), 0, nullptr, nullptr,
                           nullptr, nullptr)) {
      pango_layout_set_markup(layout, text.c_str(), static_cast<int>(text.size()));
    } else {
      pango_layout_set_attributes(layout, nullptr);
      pango_layout_set_text(layout, text.c_str(), static_cast<int>(text.size()));
    }
    pango_layout_get_extents(layout, nullptr, &logical);
    baseline = pango_layout_get_baseline(layout);
  }
};

CairoCanvas::CairoCanvas(cairo_t* cr) : impl_(std::make_unique<Impl>()) {
  impl_->cr = cr;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  impl_->layout = pango_cairo_create_layout(cr);
  PangoContext* context = pango_layout_get_context(impl_->layout);
  // One user unit is one point, so 72 "dpi" makes a 9 pt font 9 user units tall.
  pango_cairo_context_set_resolution(context, 72.0);
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  pango_cairo_context_set_font_options(context, options);
  cairo_font_options_destroy(options);
  pango_layout_context_changed(impl_->layout);
  impl_->font = pango_font_description_new();
  pango_font_description_set_family(impl_->font, kTheme.font_family);
}

CairoCanvas::~CairoCanvas() {
  pango_font_description_free(impl_->font);
  g_object_unref(impl_->layout);
}

void CairoCanvas::move_to(Point p) { cairo_move_to(impl_->cr, p.x, p.y); }
void CairoCanvas::line_to(Point p) { cairo_line_to(impl_->cr, p.x, p.y); }
void CairoCanvas::curve_to(Point c1, Point c2, Point end) {
  cairo_curve_to(impl_->cr, c1.x, c1.y, c2.x, c2.y, end.x, end.y);
}
void CairoCanvas::close_path() { cairo_close_path(impl_->cr); }

void CairoCanvas::stroke(const Stroke& s) {
  cairo_t* cr = impl_->cr;
  cairo_set_line_width(cr, s.width);
  cairo_set_dash(cr, s.dash.data(), static_cast<int>(s.dash.size()), 0.0);
  impl_->set_source(s.colour);
  cairo_stroke(cr);
}

void CairoCanvas::fill(const Colour& colour) {
  impl_->set_source(colour);
  cairo_fill(impl_->cr);
}

void CairoCanvas::push_clip(const Rect& r) {
  cairo_save(impl_->cr);
  cairo_new_path(impl_->cr);
  cairo_rectangle(impl_->cr, r.x, r.y, r.width, r.height);
  cairo_clip(impl_->cr);
}

void CairoCanvas::pop_clip() { cairo_restore(impl_->cr); }

void CairoCanvas::text(Point anchor, std::string_view markup, const TextStyle& style) {
  if (markup.empty()) return;
  impl_->lay_out(markup, style);
  const PangoRectangle& r = impl_->logical;
  const double w = r.width / double{PANGO_SCALE};
  const double h = r.height / double{PANGO_SCALE};
  double dx = r.x / double{PANGO_SCALE};
  double dy = r.y / double{PANGO_SCALE};
  switch (style.halign) {
    case HAlign::kLeft:
      break;
    case HAlign::kCenter:
      dx += w / 2.0;
      break;
    case HAlign::kRight:
      dx += w;
      break;
  }
  switch (style.valign) {
    case VAlign::kTop:
      break;
    case VAlign::kMiddle:
      dy += h / 2.0;
      break;
    case VAlign::kBaseline:
      dy = impl_->baseline / double{PANGO_SCALE};
      break;
    case VAlign::kBottom:
      dy += h;
      break;
  }
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_translate(cr, anchor.x, anchor.y);
  if (style.rotation_deg != 0.0) cairo_rotate(cr, -style.rotation_deg * std::numbers::pi / 180.0);
  cairo_move_to(cr, -dx, -dy);
  impl_->set_source(style.colour);
  pango_cairo_update_layout(cr, impl_->layout);
  pango_cairo_show_layout(cr, impl_->layout);
  cairo_restore(cr);
}

Extents CairoCanvas::text_extents(std::string_view markup, const TextStyle& style) {
  if (markup.empty()) return {};
  impl_->lay_out(markup, style);
  return {impl_->logical.width / double{PANGO_SCALE}, impl_->logical.height / double{PANGO_SCALE}};
}

namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const std::filesystem::path& path, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("rotor::plot: cannot " + std::string(what) + " " + path.string() +
                             ": " + cairo_status_to_string(status));
  }
}

// Writes beside the target and renames, so a crash or a full disk never leaves a truncated
// figure under the final name.
void write_atomically(const std::filesystem::path& path, const std::string& bytes) {
  // Appending piecewise sidesteps a GCC 12 -Wrestrict false positive on chained operator+.
  std::string name = ".";
  name += path.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += ".tmp";
  const std::filesystem::path tmp = path.parent_path() / name;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("rotor::plot: cannot open " + tmp.string() + " for writing");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("rotor::plot: cannot write " + tmp.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error("rotor::plot: cannot rename " + tmp.string() + " to " + path.string() +
                             ": " + ec.message());
  }
}

// Cairo names surfaces after a process-wide counter ("surface17"), so the same figure drawn
// twice in one process would differ; number them by first appearance instead.
std::string renumber_surface_ids(const std::string& svg) {
  static const std::regex kId("surface([0-9]+)");
  std::unordered_map<std::string, int> ids;
  std::string out;
  out.reserve(svg.size());
  auto last = svg.cbegin();
  for (std::sregex_iterator it(svg.begin(), svg.end(), kId), end; it != end; ++it) {
    const auto& m = *it;
    out.append(last, m[0].first);
    auto [pos, inserted] = ids.try_emplace(m[1].str(), static_cast<int>(ids.size()) + 1);
    out += "surface" + std::to_string(pos->second);
    last = m[0].second;
  }
  out.append(last, svg.cend());
  return out;
}

}  // namespace

void render_png(const Figure& figure,
                const std::filesystem::path& path,
                int width_px,
                int height_px,
                double dpi) {
  if (width_px <= 0 || height_px <= 0 || !(dpi > 0.0)) {
    throw std::invalid_argument("rotor::plot::render_png: size and dpi must be positive");
  }
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px);
  std::string bytes;
  cairo_status_t status = cairo_surface_status(surface);
  if (status == CAIRO_STATUS_SUCCESS) {
    cairo_t* cr = cairo_create(surface);
    const double scale = dpi / 72.0;
    cairo_scale(cr, scale, scale);
    {
      CairoCanvas canvas(cr);
      draw(figure, canvas, width_px / scale, height_px / scale);
    }
    status = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_flush(surface);
    if (status == CAIRO_STATUS_SUCCESS) {
      status = cairo_surface_write_to_png_stream(surface, append_bytes, &bytes);
    }
  }
  cairo_surface_destroy(surface);
  check(status, path, "render");
  write_atomically(path, bytes);
}

std::string render_svg(const Figure& figure,
                       const std::filesystem::path& path,
                       double width_pt,
                       double height_pt) {
  if (!(width_pt > 0.0) || !(height_pt > 0.0)) {
    throw std::invalid_argument("rotor::plot::render_svg: size must be positive");
  }
  std::string bytes;
  cairo_surface_t* surface =
      cairo_svg_surface_create_for_stream(append_bytes, &bytes, width_pt, height_pt);
  cairo_status_t status = cairo_surface_status(surface);
  if (status == CAIRO_STATUS_SUCCESS) {
    cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
    cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PT);
    cairo_t* cr = cairo_create(surface);
    {
      CairoCanvas canvas(cr);
      draw(figure, canvas, width_pt, height_pt);
    }
    status = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  }
  cairo_surface_destroy(surface);
  check(status, path, "render");
  std::string svg = renumber_surface_ids(bytes);
  write_atomically(path, svg);
  return svg;
}

}  // namespace rotor::plot
