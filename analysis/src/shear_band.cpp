#include "sedrock/analysis/shear_band.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace sedrock::analysis {
namespace {

using Pt = std::array<double, 2>;

/// The part of a convex polygon where n·p <= c (Sutherland–Hodgman against one half-plane).
std::vector<Pt> clip_below(const std::vector<Pt>& poly, double nx, double ny, double c) {
  std::vector<Pt> out;
  const std::size_t m = poly.size();
  for (std::size_t k = 0; k < m; ++k) {
    const Pt& p = poly[k];
    const Pt& q = poly[(k + 1) % m];
    const double dp = nx * p[0] + ny * p[1] - c, dq = nx * q[0] + ny * q[1] - c;
    if (dp <= 0) out.push_back(p);
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
      const double t = dp / (dp - dq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  return out;
}

double polygon_area(const std::vector<Pt>& poly) {
  double a = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Pt& p = poly[k];
    const Pt& q = poly[(k + 1) % poly.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * std::abs(a);
}

/// Area of the box where n·p < c.
double area_below(const Rect& box, double nx, double ny, double c) {
  const std::vector<Pt> rect{{box.x0, box.y0}, {box.x1, box.y0}, {box.x1, box.y1}, {box.x0, box.y1}};
  return polygon_area(clip_below(rect, nx, ny, c));
}

}  // namespace

double slab_area_in_rect(const Rect& box, double nx, double ny, double a, double b) {
  return std::max(0.0, area_below(box, nx, ny, b) - area_below(box, nx, ny, a));
}

ShearBand find_shear_band(const std::vector<double>& x_m, const std::vector<double>& y_m, const Rect& box,
                          double width_m, double step_deg) {
  const std::size_t n = x_m.size();
  if (y_m.size() != n) throw std::invalid_argument("find_shear_band: x and y differ in length");
  if (n < 3) throw std::invalid_argument("find_shear_band: needs at least 3 points");
  if (!(std::isfinite(width_m) && width_m > 0)) throw std::invalid_argument("find_shear_band: width_m must be > 0");
  if (!(std::isfinite(step_deg) && step_deg > 0 && step_deg <= 90))
    throw std::invalid_argument("find_shear_band: step_deg must lie in (0, 90]");
  const double area = (box.x1 - box.x0) * (box.y1 - box.y0);
  if (!(std::isfinite(area) && box.x1 > box.x0 && box.y1 > box.y0))
    throw std::invalid_argument("find_shear_band: the box has no area");
  const double density = double(n) / area;
  const std::array<Pt, 4> corners{{{box.x0, box.y0}, {box.x1, box.y0}, {box.x1, box.y1}, {box.x0, box.y1}}};
  ShearBand best;
  double best_excess = -1e300;
  std::vector<double> r(n);
  const int n_dir = int(std::ceil(180.0 / step_deg - 1e-9));
  for (int k = 0; k < n_dir; ++k) {
    const double dir_deg = k * step_deg;
    const double t = dir_deg * M_PI / 180.0;
    // Band direction (sin t, cos t) from +y towards +x; its normal (cos t, −sin t).
    const double nx = std::cos(t), ny = -std::sin(t);
    for (std::size_t i = 0; i < n; ++i) r[i] = nx * x_m[i] + ny * y_m[i];
    std::sort(r.begin(), r.end());
    double lo = 1e300, hi = -1e300;
    for (const Pt& c : corners) {
      lo = std::min(lo, nx * c[0] + ny * c[1]);
      hi = std::max(hi, nx * c[0] + ny * c[1]);
    }
    lo = std::min(lo, r.front());
    hi = std::max(hi, r.back());
    const double stride = width_m / 4;
    const long n_off = long(std::ceil((hi - lo) / stride)) + 1;
    for (long o = 0; o < n_off; ++o) {
      const double a = lo + double(o) * stride - width_m + stride;  // strips overhanging an edge too
      const double b = a + width_m;
      const long inside = long(std::lower_bound(r.begin(), r.end(), b) - std::lower_bound(r.begin(), r.end(), a));
      const double expected = density * slab_area_in_rect(box, nx, ny, a, b);
      const double excess = double(inside) - expected;
      if (excess > best_excess) {
        best_excess = excess;
        best.direction_deg = dir_deg;
        best.angle_from_load_deg = dir_deg <= 90 ? dir_deg : 180 - dir_deg;
        best.points_in_band = inside;
        best.expected_uniform = expected;
      }
    }
  }
  return best;
}

}  // namespace sedrock::analysis
