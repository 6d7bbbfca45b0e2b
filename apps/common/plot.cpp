// Canvas primitives, nice ticks, the XY plot and the segment map of plot.hpp.
#include "plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "plot_font.hpp"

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

namespace {
double clamp01(double v) { return v < 0 ? 0 : (v > 1 ? 1 : v); }

/// Interval [lo, hi] of x where a <= c0 + c1·x <= b (empty: lo > hi).
void linear_interval(double c0, double c1, double a, double b, double& lo, double& hi) {
  if (std::abs(c1) < 1e-12) {
    if (c0 >= a && c0 <= b) {
      lo = -std::numeric_limits<double>::infinity();
      hi = std::numeric_limits<double>::infinity();
    } else {
      lo = 1;
      hi = 0;
    }
    return;
  }
  double x0 = (a - c0) / c1, x1 = (b - c0) / c1;
  if (x0 > x1) std::swap(x0, x1);
  lo = x0;
  hi = x1;
}
}  // namespace

// ---------------------------------------------------------------- Canvas

Canvas::Canvas(int width, int height, Colour background) {
  if (width < 1 || height < 1) throw std::invalid_argument("Canvas: width and height must be positive");
  image_.width = width;
  image_.height = height;
  image_.rgb.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (std::size_t i = 0; i < image_.rgb.size(); i += 3) {
    image_.rgb[i] = background[0];
    image_.rgb[i + 1] = background[1];
    image_.rgb[i + 2] = background[2];
  }
  reset_clip();
}

Colour Canvas::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width() || y >= height()) throw std::out_of_range("Canvas::pixel outside the canvas");
  const std::size_t o = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width()) + static_cast<std::size_t>(x));
  return {image_.rgb[o], image_.rgb[o + 1], image_.rgb[o + 2]};
}

void Canvas::set_clip(int x0, int y0, int x1, int y1) {
  clip_ = {std::max(0, x0), std::max(0, y0), std::min(width() - 1, x1), std::min(height() - 1, y1)};
}

void Canvas::reset_clip() { clip_ = {0, 0, width() - 1, height() - 1}; }

void Canvas::set_pixel(int x, int y, Colour c) {
  if (x < clip_[0] || y < clip_[1] || x > clip_[2] || y > clip_[3]) return;
  image_.set(x, y, c);
}

void Canvas::blend_pixel(int x, int y, Colour c, double alpha) {
  if (x < clip_[0] || y < clip_[1] || x > clip_[2] || y > clip_[3]) return;
  alpha = clamp01(alpha);
  if (alpha <= 0) return;
  const std::size_t o = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width()) + static_cast<std::size_t>(x));
  for (int a = 0; a < 3; ++a) {
    const double v = image_.rgb[o + a] * (1 - alpha) + c[a] * alpha;
    image_.rgb[o + a] = static_cast<std::uint8_t>(std::lround(v));
  }
}

// Distance-based coverage: without anti-aliasing a pixel is in when its centre is within the
// shape (signed distance <= 0); with it, coverage ramps over one pixel across the edge.
void Canvas::cover(int x, int y, Colour c, double signed_distance) {
  if (antialias_) {
    blend_pixel(x, y, c, clamp01(0.5 - signed_distance));
  } else if (signed_distance <= 1e-9) {
    set_pixel(x, y, c);
  }
}

void Canvas::line(double x0, double y0, double x1, double y1, Colour c, double width) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const double r = std::max(0.0, width / 2);
  const double reach = r + 1.0;  // pixels beyond this distance are never touched
  double dx = x1 - x0, dy = y1 - y0;
  const double len = std::hypot(dx, dy);
  double tx = 1, ty = 0;
  if (len > 0) {
    tx = dx / len;
    ty = dy / len;
  }
  const int ylo = std::max(clip_[1], static_cast<int>(std::floor(std::min(y0, y1) - reach)));
  const int yhi = std::min(clip_[3], static_cast<int>(std::ceil(std::max(y0, y1) + reach)));
  for (int y = ylo; y <= yhi; ++y) {
    // The capsule of radius `reach` cut by this row is one interval: the union of the cuts of
    // its two end discs and of its middle rectangle.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& e : {std::array<double, 2>{x0, y0}, std::array<double, 2>{x1, y1}}) {
      const double h = reach * reach - (y - e[1]) * (y - e[1]);
      if (h >= 0) {
        lo = std::min(lo, e[0] - std::sqrt(h));
        hi = std::max(hi, e[0] + std::sqrt(h));
      }
    }
    double a0, a1, b0, b1;
    linear_interval(tx * (-x0) + ty * (y - y0), tx, 0, len, a0, a1);       // along the segment
    linear_interval(-ty * (-x0) + tx * (y - y0), -ty, -reach, reach, b0, b1);  // across it
    const double m0 = std::max(a0, b0), m1 = std::min(a1, b1);
    if (m0 <= m1) {
      lo = std::min(lo, m0);
      hi = std::max(hi, m1);
    }
    if (!(lo <= hi)) continue;
    const int xa = std::max(clip_[0], static_cast<int>(std::floor(lo)));
    const int xb = std::min(clip_[2], static_cast<int>(std::ceil(hi)));
    for (int x = xa; x <= xb; ++x) {
      const double px = x - x0, py = y - y0;
      const double t = std::clamp(px * tx + py * ty, 0.0, len);
      const double d = std::hypot(px - t * tx, py - t * ty);
      cover(x, y, c, d - r);
    }
  }
}

void Canvas::polyline(const std::vector<std::array<double, 2>>& p, Colour c, double width) {
  for (std::size_t i = 1; i < p.size(); ++i) line(p[i - 1][0], p[i - 1][1], p[i][0], p[i][1], c, width);
  if (p.size() == 1) line(p[0][0], p[0][1], p[0][0], p[0][1], c, width);
}

void Canvas::circle(double cx, double cy, double r, Colour c, double width) {
  const double hw = std::max(0.0, width / 2), reach = r + hw + 1;
  const int x0 = std::max(clip_[0], static_cast<int>(std::floor(cx - reach)));
  const int x1 = std::min(clip_[2], static_cast<int>(std::ceil(cx + reach)));
  const int y0 = std::max(clip_[1], static_cast<int>(std::floor(cy - reach)));
  const int y1 = std::min(clip_[3], static_cast<int>(std::ceil(cy + reach)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) cover(x, y, c, std::abs(std::hypot(x - cx, y - cy) - r) - hw);
}

void Canvas::disc(double cx, double cy, double r, Colour c) {
  const double reach = r + 1;
  const int x0 = std::max(clip_[0], static_cast<int>(std::floor(cx - reach)));
  const int x1 = std::min(clip_[2], static_cast<int>(std::ceil(cx + reach)));
  const int y0 = std::max(clip_[1], static_cast<int>(std::floor(cy - reach)));
  const int y1 = std::min(clip_[3], static_cast<int>(std::ceil(cy + reach)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) cover(x, y, c, std::hypot(x - cx, y - cy) - r);
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Colour c) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  for (int y = std::max(y0, clip_[1]); y <= std::min(y1, clip_[3]); ++y)
    for (int x = std::max(x0, clip_[0]); x <= std::min(x1, clip_[2]); ++x) image_.set(x, y, c);
}

void Canvas::rect(int x0, int y0, int x1, int y1, Colour c, int width) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  const int w = std::max(1, width), a = (w - 1) / 2, b = w - 1 - a;
  fill_rect(x0 - a, y0 - a, x1 + b, y0 + b, c);
  fill_rect(x0 - a, y1 - a, x1 + b, y1 + b, c);
  fill_rect(x0 - a, y0 - a, x0 + b, y1 + b, c);
  fill_rect(x1 - a, y0 - a, x1 + b, y1 + b, c);
}

int Canvas::text_width(const std::string& s, int scale) {
  const auto n = static_cast<int>(font::decode_utf8(s).size());
  return n == 0 ? 0 : (n * font::kAdvance - (font::kAdvance - font::kGlyphWidth)) * std::max(1, scale);
}

void Canvas::text(int x, int y, const std::string& s, Colour c, int scale, HAlign h, VAlign v, bool vertical) {
  scale = std::max(1, scale);
  const auto codes = font::decode_utf8(s);
  const int w = text_width(s, scale), ht = text_height(scale);
  const int bw = vertical ? ht : w, bh = vertical ? w : ht;  // the drawn bounding box
  int left = x, top = y;
  if (h == HAlign::Centre) left -= bw / 2;
  else if (h == HAlign::Right) left -= bw - 1;
  if (v == VAlign::Middle) top -= bh / 2;
  else if (v == VAlign::Bottom) top -= bh - 1;
  for (std::size_t k = 0; k < codes.size(); ++k) {
    const font::Glyph g = font::glyph(codes[k]);
    for (int r = 0; r < font::kGlyphHeight; ++r)
      for (int col = 0; col < font::kGlyphWidth; ++col) {
        if (!(g.rows[r] & (1u << col))) continue;
        // (gx, gy): the ink's position in the horizontal text's box, in font pixels.
        const int gx = static_cast<int>(k) * font::kAdvance + col, gy = r;
        int px, py;
        if (vertical) {  // a quarter turn counter-clockwise: text reads upwards
          px = left + gy * scale;
          py = top + (w / scale - 1 - gx) * scale;
        } else {
          px = left + gx * scale;
          py = top + gy * scale;
        }
        fill_rect(px, py, px + scale - 1, py + scale - 1, c);
      }
  }
}

void Canvas::write(const std::string& path) const { voxel::write_png(path, image_); }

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

Canvas Plot::render() const {
  Canvas cv(width_, height_);
  const int s = width_ >= 500 && height_ >= 350 ? 2 : 1;  // font scale
  const int th = Canvas::text_height(s), tick_len = 3 * s + 2, pad = 4 * s;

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
  const auto xt = nice_ticks(xa.lo, xa.hi, x_scale_, std::max(3, width_ / (60 * s)));
  const auto yt = nice_ticks(ya.lo, ya.hi, y_scale_, std::max(3, height_ / (50 * s)));
  const auto xl = tick_labels(xt, x_scale_), yl = tick_labels(yt, y_scale_);
  int ylw = 0, xlw_last = 0;
  for (const auto& l : yl) ylw = std::max(ylw, Canvas::text_width(l, s));
  if (!xl.empty()) xlw_last = Canvas::text_width(xl.back(), s);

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
  if (!title_.empty()) cv.text((left + right) / 2, pad, title_, colours::black, s, HAlign::Centre, VAlign::Top);
  if (!x_label_.empty())
    cv.text((left + right) / 2, height_ - 1 - pad, x_label_, colours::black, s, HAlign::Centre, VAlign::Bottom);
  if (!y_label_.empty())
    cv.text(pad, (top + bottom) / 2, y_label_, colours::black, s, HAlign::Left, VAlign::Middle, true);

  // Data inside the frame.
  cv.set_clip(left + 1, top + 1, right - 1, bottom - 1);
  cv.set_antialias(true);
  std::vector<std::array<int, 3>> vlabels;  // x0, x1, y of the vertical lines' labels drawn so far
  for (const auto& r : refs_) {
    if (!(r.vertical ? xa : ya).valid(r.value)) continue;
    if (r.vertical) {
      const double p = xa.to_px(r.value);
      cv.line(p, top, p, bottom, r.colour, 1.5);
      if (!r.label.empty()) {
        // Right of the line, or left of it where it would run past the frame's right edge. Two
        // lines close together: the later label goes one line lower instead of over the first.
        const int w = Canvas::text_width(r.label, s);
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
  std::vector<std::array<double, 2>> all_points;  // for the legend placement
  for (const auto& se : series_) {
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
  cv.set_antialias(false);

  // Legend in the corner that hides the fewest data points.
  std::vector<const Series*> entries;
  int lw = 0;
  for (const auto& se : series_)
    if (!se.label.empty()) {
      entries.push_back(&se);
      lw = std::max(lw, Canvas::text_width(se.label, s));
    }
  if (!entries.empty()) {
    const int sample = 12 * s, row = th + 2 * s;
    const int bw = pad + sample + pad + lw + pad, bh = pad + static_cast<int>(entries.size()) * row - 2 * s + pad;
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
      const int cy = by + pad + static_cast<int>(i) * row + th / 2 - s;  // the middle of the glyphs' body
      if (se.draw_line) cv.line(bx + pad, cy, bx + pad + sample, cy, se.colour, se.line_width);
      if (se.marker != Marker::None) draw_marker(cv, se.marker, bx + pad + sample / 2.0, cy, se.marker_size, se.colour);
      cv.text(bx + pad + sample + pad, by + pad + static_cast<int>(i) * row, se.label, colours::black, s);
    }
    cv.set_antialias(false);
  }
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
