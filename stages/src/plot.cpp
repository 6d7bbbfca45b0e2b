// Canvas primitives, nice ticks, the XY plot and the segment map of plot.hpp.
#include "sedrock/stages/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <cairo.h>

#include <cstring>

namespace sedrock::app {

namespace colours {
Colour palette(std::size_t i) {
  static constexpr Colour kTen[10] = {{31, 119, 180}, {214, 39, 40},  {44, 160, 44},  {255, 127, 14},
                                      {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
                                      {188, 189, 34},  {23, 190, 207}};
  return kTen[i % 10];
}

Colour ramp(double t) {
  if (!(t >= 0)) t = 0;  // NaN too
  if (t > 1) t = 1;
  // blue (0) -> cyan-green (0.5) -> red (1), through a few stops.
  static constexpr double kStops[5][3] = {{49, 54, 149}, {69, 117, 180}, {116, 173, 98}, {244, 109, 67}, {165, 0, 38}};
  const double s = t * 4;
  const int k = std::min(3, static_cast<int>(s));
  const double f = s - k;
  Colour c;
  for (int a = 0; a < 3; ++a)
    c[a] = static_cast<std::uint8_t>(std::lround(kStops[k][a] + f * (kStops[k + 1][a] - kStops[k][a])));
  return c;
}
}  // namespace colours

// ---------------------------------------------------------------- Canvas

namespace {

constexpr const char* kFontFamily = "DejaVu Sans";

void select_font(cairo_t* cr, double scale) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, kFontPixels * scale);
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, fo);
  cairo_font_options_destroy(fo);
}

/// A 1 × 1 surface for measuring text, one per thread. The first use checks that the font
/// exists: with no font installed cairo draws nothing and says nothing.
cairo_t* measuring_context() {
  thread_local struct Scratch {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1);
    cairo_t* cr = cairo_create(surface);
    Scratch() {
      select_font(cr, 1);
      cairo_text_extents_t e;
      cairo_text_extents(cr, "M", &e);
      if (!(e.width > 0))
        throw std::runtime_error(std::string("pictures: no font found for \"") + kFontFamily +
                                 "\" (install the Debian package fonts-dejavu-core)");
    }
    ~Scratch() {
      cairo_destroy(cr);
      cairo_surface_destroy(surface);
    }
  } scratch;
  return scratch.cr;
}

bool finite(double a, double b, double c = 0, double d = 0) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d);
}

}  // namespace

struct Canvas::Cairo {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  ~Cairo() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }
};

Canvas::Canvas(int width, int height, Colour background) : width_(width), height_(height) {
  if (width < 1 || height < 1) throw std::invalid_argument("Canvas: width and height must be positive");
  if (width > 32767 || height > 32767) throw std::invalid_argument("Canvas: width and height must be at most 32767");
  cairo_ = std::make_unique<Cairo>();
  cairo_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  if (cairo_surface_status(cairo_->surface) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("Canvas: ") + cairo_status_to_string(cairo_surface_status(cairo_->surface)));
  cairo_->cr = cairo_create(cairo_->surface);
  // Pixel (i, j) is centred on (i, j): cairo's pixel i spans [i, i + 1].
  cairo_translate(cairo_->cr, 0.5, 0.5);
  cairo_set_source_rgb(cairo_->cr, background[0] / 255.0, background[1] / 255.0, background[2] / 255.0);
  cairo_paint(cairo_->cr);
  reset_clip();
}

Canvas::~Canvas() = default;
Canvas::Canvas(Canvas&&) noexcept = default;
Canvas& Canvas::operator=(Canvas&&) noexcept = default;

Colour Canvas::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width() || y >= height()) throw std::out_of_range("Canvas::pixel outside the canvas");
  cairo_surface_flush(cairo_->surface);
  const unsigned char* data = cairo_image_surface_get_data(cairo_->surface);
  const int stride = cairo_image_surface_get_stride(cairo_->surface);
  std::uint32_t v;
  std::memcpy(&v, data + static_cast<std::size_t>(y) * stride + 4 * static_cast<std::size_t>(x), 4);
  return {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
}

voxel::RgbImage Canvas::image() const {
  voxel::RgbImage im;
  im.width = width();
  im.height = height();
  im.rgb.resize(3 * static_cast<std::size_t>(width()) * static_cast<std::size_t>(height()));
  cairo_surface_flush(cairo_->surface);
  const unsigned char* data = cairo_image_surface_get_data(cairo_->surface);
  const int stride = cairo_image_surface_get_stride(cairo_->surface);
  for (int y = 0; y < height(); ++y)
    for (int x = 0; x < width(); ++x) {
      std::uint32_t v;
      std::memcpy(&v, data + static_cast<std::size_t>(y) * stride + 4 * static_cast<std::size_t>(x), 4);
      im.set(x, y, {static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)});
    }
  return im;
}

void Canvas::set_clip(int x0, int y0, int x1, int y1) {
  clip_ = {std::max(0, x0), std::max(0, y0), std::min(width() - 1, x1), std::min(height() - 1, y1)};
  cairo_t* cr = cairo_->cr;
  cairo_reset_clip(cr);
  if (clip_[2] < clip_[0] || clip_[3] < clip_[1]) {
    cairo_rectangle(cr, -0.5, -0.5, 0, 0);  // nothing may be drawn
  } else {
    cairo_rectangle(cr, clip_[0] - 0.5, clip_[1] - 0.5, clip_[2] - clip_[0] + 1, clip_[3] - clip_[1] + 1);
  }
  cairo_clip(cr);
}

void Canvas::reset_clip() { set_clip(0, 0, width() - 1, height() - 1); }

void Canvas::begin(Colour c, bool antialias) const {
  cairo_t* cr = cairo_->cr;
  cairo_new_path(cr);
  cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  cairo_set_antialias(cr, antialias ? CAIRO_ANTIALIAS_GRAY : CAIRO_ANTIALIAS_NONE);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
}

void Canvas::line(double x0, double y0, double x1, double y1, Colour c, double width) {
  if (!finite(x0, y0, x1, y1) || !(width > 0)) return;
  begin(c, antialias_);
  cairo_t* cr = cairo_->cr;
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

void Canvas::polyline(const std::vector<std::array<double, 2>>& points, Colour c, double width) {
  if (points.size() < 2 || !(width > 0)) return;
  begin(c, antialias_);
  cairo_t* cr = cairo_->cr;
  cairo_set_line_width(cr, width);
  bool open = false;
  for (const auto& p : points) {
    if (!finite(p[0], p[1])) {  // a gap
      open = false;
      continue;
    }
    if (open) cairo_line_to(cr, p[0], p[1]);
    else cairo_move_to(cr, p[0], p[1]);
    open = true;
  }
  cairo_stroke(cr);
}

void Canvas::circle(double cx, double cy, double r, Colour c, double width) {
  if (!finite(cx, cy, r) || !(r > 0) || !(width > 0)) return;
  begin(c, antialias_);
  cairo_t* cr = cairo_->cr;
  cairo_set_line_width(cr, width);
  cairo_arc(cr, cx, cy, r, 0, 2 * M_PI);
  cairo_stroke(cr);
}

void Canvas::disc(double cx, double cy, double r, Colour c) {
  if (!finite(cx, cy, r) || !(r > 0)) return;
  begin(c, antialias_);
  cairo_t* cr = cairo_->cr;
  cairo_arc(cr, cx, cy, r, 0, 2 * M_PI);
  cairo_fill(cr);
}

void Canvas::rect(int x0, int y0, int x1, int y1, Colour c, int width) {
  if (width < 1) return;
  if (x1 < x0) std::swap(x0, x1);
  if (y1 < y0) std::swap(y0, y1);
  // Four filled bands, so that a width-w outline covers exactly w pixel rows and columns.
  const int a = (width - 1) / 2, b = width - 1 - a;
  fill_rect(x0 - a, y0 - a, x1 + b, y0 + b, c);
  fill_rect(x0 - a, y1 - a, x1 + b, y1 + b, c);
  fill_rect(x0 - a, y0 - a, x0 + b, y1 + b, c);
  fill_rect(x1 - a, y0 - a, x1 + b, y1 + b, c);
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Colour c) {
  if (x1 < x0 || y1 < y0) return;
  begin(c, false);
  cairo_t* cr = cairo_->cr;
  cairo_rectangle(cr, x0 - 0.5, y0 - 0.5, x1 - x0 + 1.0, y1 - y0 + 1.0);
  cairo_fill(cr);
}

void Canvas::draw_image(int x, int y, const voxel::RgbImage& im, int zoom) {
  if (im.width < 1 || im.height < 1) return;
  if (im.rgb.size() != 3 * static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height))
    throw std::invalid_argument("Canvas::draw_image: the image's pixels do not match its size");
  if (zoom < 1) zoom = 1;
  cairo_surface_t* src = cairo_image_surface_create(CAIRO_FORMAT_RGB24, im.width, im.height);
  unsigned char* data = cairo_image_surface_get_data(src);
  const int stride = cairo_image_surface_get_stride(src);
  for (int j = 0; j < im.height; ++j)
    for (int i = 0; i < im.width; ++i) {
      const std::size_t o = 3 * (static_cast<std::size_t>(j) * im.width + i);
      const std::uint32_t v = (std::uint32_t(im.rgb[o]) << 16) | (std::uint32_t(im.rgb[o + 1]) << 8) | im.rgb[o + 2];
      std::memcpy(data + static_cast<std::size_t>(j) * stride + 4 * static_cast<std::size_t>(i), &v, 4);
    }
  cairo_surface_mark_dirty(src);
  cairo_t* cr = cairo_->cr;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_translate(cr, x - 0.5, y - 0.5);
  cairo_scale(cr, zoom, zoom);
  cairo_set_source_surface(cr, src, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0, 0, im.width, im.height);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_surface_destroy(src);
}

double Canvas::text_width(const std::string& s, double scale) {
  cairo_t* cr = measuring_context();
  cairo_set_font_size(cr, kFontPixels * scale);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

double Canvas::text_height(double scale) {
  cairo_t* cr = measuring_context();
  cairo_set_font_size(cr, kFontPixels * scale);
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  return f.ascent + f.descent;
}

double Canvas::fit_scale(const std::string& s, double scale, double max_width) {
  const double w = text_width(s, scale);
  if (!(w > max_width) || !(max_width > 0)) return scale;
  return std::max(scale / 3, scale * max_width / w);
}

void Canvas::text(double x, double y, const std::string& s, Colour c, double scale, HAlign h, VAlign v,
                  bool vertical) {
  if (s.empty() || !finite(x, y, scale) || !(scale > 0)) return;
  measuring_context();  // the font check
  cairo_t* cr = cairo_->cr;
  cairo_save(cr);
  cairo_new_path(cr);
  select_font(cr, scale);
  cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  cairo_font_extents_t f;
  cairo_font_extents(cr, &f);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  const double w = e.x_advance, hgt = f.ascent + f.descent;
  // (x, y) is a pixel centre; the box's edges run along pixel edges: shift back by half a pixel.
  cairo_translate(cr, x - 0.5, y - 0.5);
  if (vertical) cairo_rotate(cr, -M_PI / 2);
  // In the text's own frame (x along the reading direction, y down the glyphs), the box's anchor.
  const double ax = h == HAlign::Left ? 0 : (h == HAlign::Centre ? -w / 2 : -w);
  const double ay = v == VAlign::Top ? 0 : (v == VAlign::Middle ? -hgt / 2 : -hgt);
  double ox = ax, oy = ay;
  if (vertical) {  // the anchor refers to the rotated box as it lies on the canvas
    const double bx = h == HAlign::Left ? 0 : (h == HAlign::Centre ? -hgt / 2 : -hgt);
    const double by = v == VAlign::Top ? 0 : (v == VAlign::Middle ? -w / 2 : -w);
    // Canvas (X, Y) = (fy, -fx) in the rotated frame: the box spans X in [0, hgt], Y in [-w, 0].
    ox = -(by + w);
    oy = bx;
  }
  cairo_move_to(cr, ox, oy + f.ascent);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

void Canvas::write(const std::string& path) const { voxel::write_png(path, image()); }

// ---------------------------------------------------------------- legend, colour bar, scale bar

namespace {
/// The legend's layout: its size and the top-left corner of each swatch, from (x, y).
std::array<int, 2> legend_layout(int x, int y, const std::vector<LegendEntry>& entries, double scale, bool horizontal,
                                 std::vector<std::array<int, 2>>* at) {
  if (entries.empty()) return {0, 0};
  const double th = Canvas::text_height(scale);
  const int pad = static_cast<int>(std::lround(0.5 * th)), sw = static_cast<int>(std::lround(th));
  int w = pad, cx = x + pad, cy = y + pad;
  for (const auto& e : entries) {
    const int ew = sw + pad / 2 + static_cast<int>(std::ceil(Canvas::text_width(e.label, scale)));
    if (at) at->push_back(horizontal ? std::array<int, 2>{cx, y + pad} : std::array<int, 2>{x + pad, cy});
    if (horizontal) {
      cx += ew + pad;
      w += ew + pad;
    } else {
      cy += sw + pad / 2;
      w = std::max(w, pad + ew + pad);
    }
  }
  const int h = horizontal ? pad + sw + pad : cy - y - pad / 2 + pad;
  return {w, h};
}
}  // namespace

std::array<int, 2> legend_size(const std::vector<LegendEntry>& entries, double scale, bool horizontal) {
  return legend_layout(0, 0, entries, scale, horizontal, nullptr);
}

std::array<int, 2> draw_legend(Canvas& cv, int x, int y, const std::vector<LegendEntry>& entries, double scale,
                               bool horizontal) {
  std::vector<std::array<int, 2>> at;
  const auto size = legend_layout(x, y, entries, scale, horizontal, &at);
  if (entries.empty()) return size;
  const int sw = static_cast<int>(std::lround(Canvas::text_height(scale)));
  const int pad = static_cast<int>(std::lround(0.5 * Canvas::text_height(scale)));
  cv.fill_rect(x, y, x + size[0], y + size[1], colours::white);
  cv.rect(x, y, x + size[0], y + size[1], colours::grey);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int sx = at[i][0], sy = at[i][1];
    cv.fill_rect(sx, sy, sx + sw - 1, sy + sw - 1, entries[i].colour);
    cv.rect(sx, sy, sx + sw - 1, sy + sw - 1, colours::black);
    cv.text(sx + sw + pad / 2, sy + sw / 2.0, entries[i].label, colours::black, scale, HAlign::Left, VAlign::Middle);
  }
  return size;
}

void draw_colour_bar(Canvas& cv, int x0, int y0, int x1, int y1, double lo, double hi, AxisScale scale,
                     const std::string& label, double text_scale) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
    throw std::invalid_argument("draw_colour_bar: the range must be finite with lo < hi");
  if (scale == AxisScale::Log10 && !(lo > 0))
    throw std::invalid_argument("draw_colour_bar: a log10 bar needs lo > 0");
  if (x1 < x0 || y1 <= y0) throw std::invalid_argument("draw_colour_bar: empty pixel rectangle");
  auto f = [&](double v) { return scale == AxisScale::Log10 ? std::log10(v) : v; };
  for (int y = y0; y <= y1; ++y) cv.fill_rect(x0, y, x1, y, colours::ramp(double(y1 - y) / double(y1 - y0)));
  cv.rect(x0 - 1, y0 - 1, x1 + 1, y1 + 1, colours::black);
  const auto ticks = nice_ticks(lo, hi, scale, std::max(3, (y1 - y0) / 60));
  const auto labels = tick_labels(ticks, scale);
  const bool aa = cv.antialias();
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const double t = (f(ticks[i]) - f(lo)) / (f(hi) - f(lo));
    const int y = y1 - static_cast<int>(std::lround(t * (y1 - y0)));
    cv.fill_rect(x1 + 1, y, x1 + 5, y, colours::black);
    cv.text(x1 + 8, y, labels[i], colours::black, text_scale, HAlign::Left, VAlign::Middle);
  }
  cv.set_antialias(aa);
  if (!label.empty()) cv.text(x0, y0 - 4, label, colours::black, text_scale, HAlign::Left, VAlign::Bottom);
}

double draw_scale_bar(Canvas& cv, int x, int y, double px_per_m, double max_px, double text_scale) {
  if (!(px_per_m > 0) || !std::isfinite(px_per_m) || !(max_px > 0))
    throw std::invalid_argument("draw_scale_bar: px_per_m and max_px must be positive");
  const double max_m = max_px / px_per_m;
  double len = std::pow(10.0, std::floor(std::log10(max_m)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * len <= max_m * (1 + 1e-12)) {
      len *= m;
      break;
    }
  const int px = std::max(1, static_cast<int>(std::lround(len * px_per_m)));
  cv.fill_rect(x, y - 2, x + px - 1, y + 2, colours::black);
  cv.fill_rect(x, y - 6, x + 1, y + 6, colours::black);
  cv.fill_rect(x + px - 2, y - 6, x + px - 1, y + 6, colours::black);
  char buf[64];
  const double um = len * 1e6;
  if (um >= 1000) std::snprintf(buf, sizeof buf, "%g mm", um / 1000);
  else std::snprintf(buf, sizeof buf, "%g µm", um);
  cv.text(x + px / 2.0, y + 8, buf, colours::black, text_scale, HAlign::Centre, VAlign::Top);
  return len;
}

// ---------------------------------------------------------------- ticks

std::vector<double> nice_ticks(double lo, double hi, AxisScale scale, int target) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi)) return {};
  target = std::max(2, target);
  std::vector<double> t;
  if (scale == AxisScale::Log10) {
    if (!(lo > 0)) return {};
    const double l0 = std::log10(lo), l1 = std::log10(hi);
    const int d0 = static_cast<int>(std::ceil(l0 - 1e-9)), d1 = static_cast<int>(std::floor(l1 + 1e-9));
    if (d1 - d0 + 1 >= 3) {  // three decades or more: decades only
      const int every = std::max(1, (d1 - d0 + target) / target);
      for (int d = d0; d <= d1; d += every) t.push_back(std::pow(10.0, d));
      return t;
    }
    for (int d = static_cast<int>(std::floor(l0)) - 1; d <= static_cast<int>(std::ceil(l1)); ++d)
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, d);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
      }
    if (t.size() >= 3) return t;
    return nice_ticks(lo, hi, AxisScale::Linear, target);  // less than a factor of ~2.5: linear steps
  }
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) {
    double v = k * step;
    if (std::abs(v) < 1e-9 * step) v = 0;
    t.push_back(v);
  }
  return t;
}

namespace {
std::string clean_exponent(std::string s) {
  // "2.5e-05" -> "2.5e-5", "1e+06" -> "1e6"
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::string mant = s.substr(0, e), ex = s.substr(e + 1);
  if (mant.find('.') != std::string::npos) {  // "1.50" -> "1.5", "1.00" -> "1"
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  bool neg = false;
  if (!ex.empty() && (ex[0] == '+' || ex[0] == '-')) {
    neg = ex[0] == '-';
    ex = ex.substr(1);
  }
  while (ex.size() > 1 && ex[0] == '0') ex = ex.substr(1);
  return mant + "e" + (neg ? "-" : "") + ex;
}
}  // namespace

std::vector<std::string> tick_labels(const std::vector<double>& ticks, AxisScale scale) {
  std::vector<std::string> out;
  char buf[64];
  if (ticks.empty()) return out;
  double amax = 0;
  for (double v : ticks) amax = std::max(amax, std::abs(v));
  if (scale == AxisScale::Log10) {
    for (double v : ticks) {
      if (v >= 1e-3 && v < 1e5) std::snprintf(buf, sizeof buf, "%.6g", v);
      else std::snprintf(buf, sizeof buf, "%.2e", v);
      out.push_back(clean_exponent(buf));
    }
    return out;
  }
  const double step = ticks.size() > 1 ? std::abs(ticks[1] - ticks[0]) : (amax > 0 ? amax : 1);
  const int step_exp = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  const bool exponent_form = amax >= 1e5 || (amax > 0 && amax < 1e-3);
  for (double v : ticks) {
    if (v == 0) {
      out.push_back("0");
      continue;
    }
    if (exponent_form) {
      const int e = static_cast<int>(std::floor(std::log10(std::abs(v)) + 1e-9));
      std::snprintf(buf, sizeof buf, "%.*e", std::max(0, e - step_exp), v);
    } else {
      std::snprintf(buf, sizeof buf, "%.*f", std::max(0, -step_exp), v);
    }
    out.push_back(clean_exponent(buf));
  }
  return out;
}

// ---------------------------------------------------------------- Plot

Plot& Plot::x_range(double lo, double hi) {
  if (!(lo < hi)) throw std::invalid_argument("Plot::x_range: lo must be below hi");
  x_fixed_ = true;
  x_lo_ = lo;
  x_hi_ = hi;
  return *this;
}

Plot& Plot::y_range(double lo, double hi) {
  if (!(lo < hi)) throw std::invalid_argument("Plot::y_range: lo must be below hi");
  y_fixed_ = true;
  y_lo_ = lo;
  y_hi_ = hi;
  return *this;
}

Series& Plot::add_series(const std::string& label, std::vector<double> x, std::vector<double> y) {
  if (x.size() != y.size()) throw std::invalid_argument("Plot::add_series '" + label + "': x and y differ in length");
  Series s;
  s.label = label;
  s.x = std::move(x);
  s.y = std::move(y);
  s.colour = colours::palette(series_.size());
  series_.push_back(std::move(s));
  return series_.back();
}

Plot& Plot::vline(double x, const std::string& label, Colour c) {
  refs_.push_back({true, x, c, label});
  return *this;
}

Plot& Plot::hline(double y, const std::string& label, Colour c) {
  refs_.push_back({false, y, c, label});
  return *this;
}

namespace {

struct Axis {
  AxisScale scale;
  double lo, hi;  // in value space
  double p0, p1;  // pixel positions of lo and hi
  double f(double v) const { return scale == AxisScale::Log10 ? std::log10(v) : v; }
  bool valid(double v) const { return std::isfinite(v) && (scale == AxisScale::Linear || v > 0); }
  double to_px(double v) const { return p0 + (f(v) - f(lo)) / (f(hi) - f(lo)) * (p1 - p0); }
};

void auto_range(AxisScale scale, std::vector<double> values, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (double v : values) {
    if (!std::isfinite(v) || (scale == AxisScale::Log10 && !(v > 0))) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) {  // no data
    lo = scale == AxisScale::Log10 ? 1 : 0;
    hi = scale == AxisScale::Log10 ? 10 : 1;
    return;
  }
  if (scale == AxisScale::Log10) {
    double l0 = std::log10(lo), l1 = std::log10(hi);
    if (l1 - l0 < 1e-12) {
      l0 -= 0.5;
      l1 += 0.5;
    }
    const double pad = 0.04 * (l1 - l0);
    lo = std::pow(10.0, l0 - pad);
    hi = std::pow(10.0, l1 + pad);
    return;
  }
  if (hi - lo < 1e-300 + 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
    const double d = lo != 0 ? 0.1 * std::abs(lo) : 1;
    lo -= d;
    hi += d;
    return;
  }
  const double pad = 0.04 * (hi - lo);
  lo -= pad;
  hi += pad;
}

void draw_marker(Canvas& cv, Marker m, double x, double y, double r, Colour c) {
  switch (m) {
    case Marker::None: break;
    case Marker::Disc: cv.disc(x, y, r, c); break;
    case Marker::Circle: cv.circle(x, y, r, c, 1.5); break;
    case Marker::Square: {
      const int a = static_cast<int>(std::lround(x - r)), b = static_cast<int>(std::lround(y - r));
      const int e = static_cast<int>(std::lround(2 * r));
      cv.fill_rect(a, b, a + e, b + e, c);
      break;
    }
    case Marker::Triangle: {
      const double h = 1.2 * r;
      cv.line(x, y - h, x - h, y + h * 0.8, c, 1.5);
      cv.line(x - h, y + h * 0.8, x + h, y + h * 0.8, c, 1.5);
      cv.line(x + h, y + h * 0.8, x, y - h, c, 1.5);
      break;
    }
    case Marker::Cross:
      cv.line(x - r, y - r, x + r, y + r, c, 1.5);
      cv.line(x - r, y + r, x + r, y - r, c, 1.5);
      break;
    case Marker::Plus:
      cv.line(x - r, y, x + r, y, c, 1.5);
      cv.line(x, y - r, x, y + r, c, 1.5);
      break;
  }
}

}  // namespace

namespace {

/// A plot's pixel frame: the font scale, the text and tick sizes, and the data rectangle.
struct Frame {
  double s = 1;
  int si = 1, th = 0, tick_len = 0, pad = 0, left = 0, right = 0, top = 0, bottom = 0;
};

/// The reference lines and their labels (a later vertical label moves down past an earlier one).
void draw_reference_lines(Canvas& cv, const std::vector<ReferenceLine>& refs, const Axis& xa, const Axis& ya, const Frame& f) {
  const double s = f.s;
  const int th = f.th, pad = f.pad, left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  auto tw = [&](const std::string& t) { return static_cast<int>(std::ceil(Canvas::text_width(t, s))); };
  std::vector<std::array<int, 3>> vlabels;  // x0, x1, y of the vertical lines' labels drawn so far
  for (const auto& r : refs) {
    if (!(r.vertical ? xa : ya).valid(r.value)) continue;
    if (r.vertical) {
      const double p = xa.to_px(r.value);
      cv.line(p, top, p, bottom, r.colour, 1.5);
      if (!r.label.empty()) {
        // Right of the line, or left of it where it would run past the frame's right edge. Two
        // lines close together: the later label goes one line lower instead of over the first.
        const int w = tw(r.label);
        int x0 = static_cast<int>(p) + pad;
        if (x0 + w > right - pad) x0 = std::max(left + pad, static_cast<int>(p) - pad - w);
        const int x1 = x0 + w;
        int y = top + pad;
        for (bool moved = true; moved;) {
          moved = false;
          for (const auto& v : vlabels)
            if (v[2] == y && x0 < v[1] + pad && v[0] < x1 + pad) {
              y += th + pad;
              moved = true;
            }
        }
        vlabels.push_back({x0, x1, y});
        cv.text(x0, y, r.label, r.colour, s);
      }
    } else {
      const double p = ya.to_px(r.value);
      cv.line(left, p, right, p, r.colour, 1.5);
      if (!r.label.empty())
        cv.text(right - pad, static_cast<int>(p) - pad, r.label, r.colour, s, HAlign::Right, VAlign::Bottom);
    }
  }
}

/// The series' lines and markers; returns the pixels they cover (for the legend's placement).
std::vector<std::array<double, 2>> draw_series(Canvas& cv, const std::vector<Series>& series, const Axis& xa, const Axis& ya) {
  std::vector<std::array<double, 2>> all_points;  // for the legend placement
  for (const auto& se : series) {
    std::vector<std::array<double, 2>> run;
    auto flush = [&] {
      if (se.draw_line && run.size() > 1) cv.polyline(run, se.colour, se.line_width);
      run.clear();
    };
    for (std::size_t i = 0; i < se.x.size(); ++i) {
      if (!xa.valid(se.x[i]) || !ya.valid(se.y[i])) {
        flush();  // a gap in the line
        continue;
      }
      const std::array<double, 2> p{xa.to_px(se.x[i]), ya.to_px(se.y[i])};
      if (!run.empty() && se.draw_line)
        for (int k = 1; k < 8; ++k)
          all_points.push_back({run.back()[0] + k / 8.0 * (p[0] - run.back()[0]),
                                run.back()[1] + k / 8.0 * (p[1] - run.back()[1])});
      run.push_back(p);
      all_points.push_back(p);
    }
    flush();
    if (se.marker != Marker::None)
      for (std::size_t i = 0; i < se.x.size(); ++i)
        if (xa.valid(se.x[i]) && ya.valid(se.y[i]))
          draw_marker(cv, se.marker, xa.to_px(se.x[i]), ya.to_px(se.y[i]), se.marker_size, se.colour);
  }
  return all_points;
}

/// The legend in the corner that hides the fewest data points.
void draw_plot_legend(Canvas& cv, const std::vector<Series>& series, const std::vector<std::array<double, 2>>& all_points,
                      const Frame& f) {
  const double s = f.s;
  const int si = f.si, th = f.th, pad = f.pad, left = f.left, right = f.right, top = f.top, bottom = f.bottom;
  auto tw = [&](const std::string& t) { return static_cast<int>(std::ceil(Canvas::text_width(t, s))); };
  std::vector<const Series*> entries;
  int lw = 0;
  for (const auto& se : series)
    if (!se.label.empty()) {
      entries.push_back(&se);
      lw = std::max(lw, tw(se.label));
    }
  if (!entries.empty()) {
    const int sample = 12 * si, row = th + 2 * si;
    const int bw = pad + sample + pad + lw + pad, bh = pad + static_cast<int>(entries.size()) * row - 2 * si + pad;
    const int inset = 2 * pad;
    const std::array<std::array<int, 2>, 4> corners = {{{right - inset - bw, top + inset},
                                                         {left + inset, top + inset},
                                                         {right - inset - bw, bottom - inset - bh},
                                                         {left + inset, bottom - inset - bh}}};
    std::size_t best = 0, best_hidden = std::numeric_limits<std::size_t>::max();
    for (std::size_t k = 0; k < corners.size(); ++k) {
      std::size_t hidden = 0;
      for (const auto& p : all_points)
        if (p[0] >= corners[k][0] && p[0] <= corners[k][0] + bw && p[1] >= corners[k][1] &&
            p[1] <= corners[k][1] + bh)
          ++hidden;
      if (hidden < best_hidden) {
        best_hidden = hidden;
        best = k;
      }
    }
    const int bx = corners[best][0], by = corners[best][1];
    cv.fill_rect(bx, by, bx + bw, by + bh, colours::white);
    cv.rect(bx, by, bx + bw, by + bh, colours::grey, 1);
    cv.set_antialias(true);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Series& se = *entries[i];
      const int cy = by + pad + static_cast<int>(i) * row + th / 2 - si;  // the middle of the glyphs' body
      if (se.draw_line) cv.line(bx + pad, cy, bx + pad + sample, cy, se.colour, se.line_width);
      if (se.marker != Marker::None) draw_marker(cv, se.marker, bx + pad + sample / 2.0, cy, se.marker_size, se.colour);
      cv.text(bx + pad + sample + pad, by + pad + static_cast<int>(i) * row, se.label, colours::black, s);
    }
    cv.set_antialias(false);
  }
}

}  // namespace

Canvas Plot::render() const {
  Canvas cv(width_, height_);
  const double s = width_ >= 500 && height_ >= 350 ? 2 : 1;  // font scale
  const int si = static_cast<int>(s);
  const int th = static_cast<int>(std::ceil(Canvas::text_height(s))), tick_len = 3 * si + 2, pad = 4 * si;
  auto tw = [&](const std::string& t) { return static_cast<int>(std::ceil(Canvas::text_width(t, s))); };

  // Ranges and ticks first: the tick labels set the margins.
  Axis xa{x_scale_, x_lo_, x_hi_, 0, 0}, ya{y_scale_, y_lo_, y_hi_, 0, 0};
  if (!x_fixed_ || !y_fixed_) {
    std::vector<double> xs, ys;
    for (const auto& se : series_)
      for (std::size_t i = 0; i < se.x.size(); ++i) {
        if (!xa.valid(se.x[i]) || !ya.valid(se.y[i])) continue;
        xs.push_back(se.x[i]);
        ys.push_back(se.y[i]);
      }
    for (const auto& r : refs_) (r.vertical ? xs : ys).push_back(r.value);
    if (!x_fixed_) auto_range(x_scale_, xs, xa.lo, xa.hi);
    if (!y_fixed_) auto_range(y_scale_, ys, ya.lo, ya.hi);
  }
  const auto xt = nice_ticks(xa.lo, xa.hi, x_scale_, std::max(3, width_ / (60 * si)));
  const auto yt = nice_ticks(ya.lo, ya.hi, y_scale_, std::max(3, height_ / (50 * si)));
  const auto xl = tick_labels(xt, x_scale_), yl = tick_labels(yt, y_scale_);
  int ylw = 0, xlw_last = 0;
  for (const auto& l : yl) ylw = std::max(ylw, tw(l));
  if (!xl.empty()) xlw_last = tw(xl.back());

  const int top = pad + (title_.empty() ? th / 2 : th + 2 * pad);
  const int left = pad + (y_label_.empty() ? 0 : th + 2 * pad) + ylw + tick_len + pad;
  const int bottom = height_ - 1 - (tick_len + pad + th + (x_label_.empty() ? pad : th + 3 * pad));
  const int right = width_ - 1 - std::max(3 * pad, xlw_last / 2 + pad);
  if (right - left < 20 || bottom - top < 20) throw std::invalid_argument("Plot: the canvas is too small");
  xa.p0 = left;
  xa.p1 = right;
  ya.p0 = bottom;
  ya.p1 = top;

  // Grid, frame, ticks and labels.
  for (double v : xt) {
    const int p = static_cast<int>(std::lround(xa.to_px(v)));
    cv.fill_rect(p, top + 1, p, bottom - 1, colours::light_grey);
  }
  for (double v : yt) {
    const int p = static_cast<int>(std::lround(ya.to_px(v)));
    cv.fill_rect(left + 1, p, right - 1, p, colours::light_grey);
  }
  cv.rect(left, top, right, bottom, colours::black, 1);
  for (std::size_t i = 0; i < xt.size(); ++i) {
    const int p = static_cast<int>(std::lround(xa.to_px(xt[i])));
    cv.fill_rect(p, bottom - tick_len, p, bottom, colours::black);
    cv.text(p, bottom + tick_len + pad, xl[i], colours::black, s, HAlign::Centre, VAlign::Top);
  }
  for (std::size_t i = 0; i < yt.size(); ++i) {
    const int p = static_cast<int>(std::lround(ya.to_px(yt[i])));
    cv.fill_rect(left, p, left + tick_len, p, colours::black);
    cv.text(left - pad, p, yl[i], colours::black, s, HAlign::Right, VAlign::Middle);
  }
  if (!title_.empty()) {  // centred on the frame, shrunk if it would not fit the canvas
    const double ts = Canvas::fit_scale(title_, s, width_ - 2 * pad);
    const double half = Canvas::text_width(title_, ts) / 2;
    const double cx = std::clamp((left + right) / 2.0, pad + half, width_ - 1 - pad - half);
    cv.text(cx, pad, title_, colours::black, ts, HAlign::Centre, VAlign::Top);
  }
  if (!x_label_.empty())
    cv.text((left + right) / 2, height_ - 1 - pad, x_label_, colours::black, s, HAlign::Centre, VAlign::Bottom);
  if (!y_label_.empty())
    cv.text(pad, (top + bottom) / 2, y_label_, colours::black, s, HAlign::Left, VAlign::Middle, true);

  // Data inside the frame.
  cv.set_clip(left + 1, top + 1, right - 1, bottom - 1);
  cv.set_antialias(true);
  const Frame f{s, si, th, tick_len, pad, left, right, top, bottom};
  draw_reference_lines(cv, refs_, xa, ya, f);
  const std::vector<std::array<double, 2>> all_points = draw_series(cv, series_, xa, ya);
  cv.set_antialias(false);
  draw_plot_legend(cv, series_, all_points, f);
  cv.reset_clip();
  return cv;
}

void Plot::write(const std::string& path) const { render().write(path); }

// ---------------------------------------------------------------- segment map

double draw_segment_map(Canvas& cv, int px0, int py0, int px1, int py1, const std::array<double, 4>& e,
                        const std::vector<MapSegment>& segments, double line_width, Colour outline) {
  if (!(e[1] > e[0]) || !(e[3] > e[2])) throw std::invalid_argument("draw_segment_map: empty physical extent");
  if (px1 <= px0 || py1 <= py0) throw std::invalid_argument("draw_segment_map: empty pixel rectangle");
  const double scale = std::min((px1 - px0) / (e[1] - e[0]), (py1 - py0) / (e[3] - e[2]));
  const double ox = px0 + 0.5 * ((px1 - px0) - scale * (e[1] - e[0]));
  const double oy = py0 + 0.5 * ((py1 - py0) - scale * (e[3] - e[2]));
  auto X = [&](double x) { return ox + (x - e[0]) * scale; };
  auto Y = [&](double y) { return oy + (e[3] - y) * scale; };
  const auto saved = cv.clip();
  const bool aa = cv.antialias();
  cv.set_clip(std::max(px0, saved[0]), std::max(py0, saved[1]), std::min(px1, saved[2]), std::min(py1, saved[3]));
  cv.rect(static_cast<int>(std::lround(X(e[0]))), static_cast<int>(std::lround(Y(e[3]))),
          static_cast<int>(std::lround(X(e[1]))), static_cast<int>(std::lround(Y(e[2]))), outline, 1);
  cv.set_antialias(true);
  for (const auto& sg : segments) cv.line(X(sg.x0), Y(sg.y0), X(sg.x1), Y(sg.y1), sg.colour, line_width);
  cv.set_antialias(aa);
  cv.set_clip(saved[0], saved[1], saved[2], saved[3]);
  return scale;
}

}  // namespace sedrock::app
