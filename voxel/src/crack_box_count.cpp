// Exact box counting of segments (2D), discs (3D) and points over shifted grids.
#include "sedrock/voxel/crack_box_count.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {

using V3 = std::array<double, 3>;

double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double cross2(const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

/// Distance from the origin to the segment p–q (2D).
double origin_segment_distance(const std::array<double, 2>& p, const std::array<double, 2>& q) {
  const double dx = q[0] - p[0], dy = q[1] - p[1], l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? -(p[0] * dx + p[1] * dy) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p[0] + t * dx, p[1] + t * dy);
}

/// Convex hull (Andrew's monotone chain), counter-clockwise, collinear points dropped.
std::vector<std::array<double, 2>> convex_hull(std::vector<std::array<double, 2>> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<std::array<double, 2>> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

bool inside_closed(double v, double lo, double hi) {
  const double slack = 1e-9 * std::max(hi - lo, std::abs(lo) + std::abs(hi)) + 1e-300;
  return v >= lo - slack && v <= hi + slack;
}

void check_common(const AlignedBox& specimen, int dimension, const CrackBoxCountOptions& opt) {
  for (int a = 0; a < dimension; ++a)
    if (!(specimen.extent(a) > 0) || !std::isfinite(specimen.lo[a]) || !std::isfinite(specimen.hi[a]))
      throw InputError("box counting: the specimen has no positive, finite extent along axis " + std::to_string(a));
  if (opt.offsets < 1) throw InputError("box counting: 'offsets' must be >= 1");
  if (opt.box_sizes_m.empty()) throw InputError("box counting: no box sizes");
  for (double a : opt.box_sizes_m)
    if (!(a > 0) || !std::isfinite(a)) throw InputError("box counting: box sizes must be positive and finite");
}

/// One grid: its origin and its number of boxes along each axis.
struct Grid {
  int dimension;
  double a;
  V3 origin;
  std::array<std::int64_t, 3> n{1, 1, 1};
  double boxes() const { return static_cast<double>(n[0]) * static_cast<double>(n[1]) * static_cast<double>(n[2]); }
  std::int64_t id(std::int64_t i, std::int64_t j, std::int64_t k) const { return (k * n[1] + j) * n[0] + i; }
  V3 lo(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return {origin[0] + i * a, origin[1] + j * a, dimension == 3 ? origin[2] + k * a : 0.0};
  }
};

Grid make_grid(const AlignedBox& specimen, int dimension, double a, const V3& offset) {
  Grid g{dimension, a, {0, 0, 0}};
  for (int ax = 0; ax < dimension; ++ax) {
    g.origin[ax] = specimen.lo[ax] - offset[ax];
    const double cells = (specimen.extent(ax) + offset[ax]) / a;
    if (cells > 4e18) throw InputError("box counting: box size " + std::to_string(a) + " m gives too many boxes");
    g.n[ax] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(cells - 1e-9)));
  }
  if (g.boxes() > 4.6e18) throw InputError("box counting: box size " + std::to_string(a) + " m gives more than 2^62 boxes");
  return g;
}

/// Count the distinct boxes of grid `g` met by the shapes. `bounds(s, lo, hi)` gives a shape's
/// bounding box; `meets(s, box_lo, box_hi)` the exact test.
template <class Shape, class Bounds, class Meets>
std::int64_t count_grid(const std::vector<Shape>& shapes, const Grid& g, Bounds bounds, Meets meets) {
  std::vector<std::int64_t> ids;
  ids.reserve(shapes.size() * 4);
  for (const auto& s : shapes) {
    V3 blo, bhi;
    bounds(s, blo, bhi);
    std::array<std::int64_t, 3> i0{0, 0, 0}, i1{0, 0, 0};
    bool outside = false;
    for (int ax = 0; ax < g.dimension; ++ax) {
      // Closed boxes: box i = [o + i a, o + (i+1) a] meets [blo, bhi] iff i in [ceil(l - 1), floor(h)].
      const double l = (blo[ax] - g.origin[ax]) / g.a, h = (bhi[ax] - g.origin[ax]) / g.a;
      const double lo_i = std::max(0.0, std::ceil(l - 1)), hi_i = std::min(static_cast<double>(g.n[ax] - 1), std::floor(h));
      if (lo_i > hi_i) {
        outside = true;
        break;
      }
      i0[ax] = static_cast<std::int64_t>(lo_i);
      i1[ax] = static_cast<std::int64_t>(hi_i);
    }
    if (outside) continue;
    for (std::int64_t k = i0[2]; k <= i1[2]; ++k)
      for (std::int64_t j = i0[1]; j <= i1[1]; ++j)
        for (std::int64_t i = i0[0]; i <= i1[0]; ++i) {
          const V3 lo = g.lo(i, j, k);
          const V3 hi{lo[0] + g.a, lo[1] + g.a, lo[2] + (g.dimension == 3 ? g.a : 0.0)};
          if (meets(s, lo, hi)) ids.push_back(g.id(i, j, k));
        }
  }
  std::sort(ids.begin(), ids.end());
  return static_cast<std::int64_t>(std::unique(ids.begin(), ids.end()) - ids.begin());
}

/// N(a) for every size: over the m^d offsets, the minimum (or mean) count.
template <class CountAt>
std::vector<BoxCountAt> over_offsets(const AlignedBox& specimen, int dimension, const CrackBoxCountOptions& opt,
                                     CountAt count_at) {
  std::vector<BoxCountAt> out;
  const int m = opt.offsets;
  const int combos = dimension == 3 ? m * m * m : m * m;
  for (double a : opt.box_sizes_m) {
    BoxCountAt r;
    r.box_size_m = a;
    double best = std::numeric_limits<double>::infinity(), best_boxes = 0, sum = 0, sum_boxes = 0;
    for (int c = 0; c < combos; ++c) {
      const V3 off{(c % m) * a / m, ((c / m) % m) * a / m, dimension == 3 ? (c / (m * m)) * a / m : 0.0};
      const Grid g = make_grid(specimen, dimension, a, off);
      const double n = static_cast<double>(count_at(g));
      sum += n;
      sum_boxes += g.boxes();
      if (n < best) {
        best = n;
        best_boxes = g.boxes();
      }
    }
    if (opt.statistic == OffsetStatistic::Minimum) {
      r.count = best;
      r.grid_boxes = best_boxes;
    } else {
      r.count = sum / combos;
      r.grid_boxes = sum_boxes / combos;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

bool segment_intersects_box_2(const Segment2& s, const std::array<double, 2>& lo, const std::array<double, 2>& hi) {
  double t0 = 0, t1 = 1;
  for (int ax = 0; ax < 2; ++ax) {
    const double p = s.a[ax], d = s.b[ax] - s.a[ax];
    if (d == 0) {
      if (p < lo[ax] || p > hi[ax]) return false;
      continue;
    }
    double ta = (lo[ax] - p) / d, tb = (hi[ax] - p) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

bool disc_intersects_box_3(const Disc3& d, const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  const V3& c = d.centre;
  const V3& n = d.normal;
  const double r = d.radius;
  // The disc lies in the ball of radius r: a box farther away cannot meet it; a box holding the
  // centre always does.
  double dist2 = 0;
  for (int ax = 0; ax < 3; ++ax) {
    const double v = std::clamp(c[ax], lo[ax], hi[ax]) - c[ax];
    dist2 += v * v;
  }
  if (dist2 > r * r) return false;
  if (dist2 == 0) return true;
  // Signed distances of the corners to the disc's plane.
  V3 corner[8];
  double s[8];
  bool pos = false, neg = false;
  for (int k = 0; k < 8; ++k) {
    corner[k] = {(k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]};
    s[k] = dot(n, sub(corner[k], c));
    pos |= s[k] > 0;
    neg |= s[k] < 0;
  }
  if (pos != neg && (pos || neg)) {
    // All corners on one side, except perhaps some exactly on the plane.
    bool touching = false;
    for (double v : s) touching |= v == 0;
    if (!touching) return false;
  }
  // The section of the box by the plane: corners on it and crossings of the 12 edges.
  std::vector<V3> pts;
  for (int k = 0; k < 8; ++k)
    if (s[k] == 0) pts.push_back(corner[k]);
  for (int k = 0; k < 8; ++k)
    for (int bit : {1, 2, 4}) {
      const int j = k | bit;
      if (j == k) continue;
      if ((s[k] < 0 && s[j] > 0) || (s[k] > 0 && s[j] < 0)) {
        const double t = s[k] / (s[k] - s[j]);
        const V3 p{corner[k][0] + t * (corner[j][0] - corner[k][0]), corner[k][1] + t * (corner[j][1] - corner[k][1]),
                   corner[k][2] + t * (corner[j][2] - corner[k][2])};
        pts.push_back(p);
      }
    }
  if (pts.empty()) return false;
  // In-plane coordinates about the centre: u, w orthonormal, both normal to n.
  int e = 0;
  for (int ax = 1; ax < 3; ++ax)
    if (std::abs(n[ax]) < std::abs(n[e])) e = ax;
  V3 axis{0, 0, 0};
  axis[e] = 1;
  V3 u = cross(n, axis);
  const double ul = std::sqrt(dot(u, u));
  u = {u[0] / ul, u[1] / ul, u[2] / ul};
  const V3 w = cross(n, u);
  std::vector<std::array<double, 2>> q;
  q.reserve(pts.size());
  for (const auto& p : pts) {
    const V3 rel = sub(p, c);
    q.push_back({dot(u, rel), dot(w, rel)});
  }
  const auto hull = convex_hull(q);
  if (hull.size() >= 3) {
    bool inside = true;
    for (size_t i = 0; i < hull.size() && inside; ++i)
      inside = cross2(hull[i], hull[(i + 1) % hull.size()], {0, 0}) >= 0;
    if (inside) return true;
  }
  // Otherwise the nearest point of the section (a polygon, a segment or a point) decides.
  double best = std::numeric_limits<double>::infinity();
  if (hull.size() == 1) {
    best = std::hypot(hull[0][0], hull[0][1]);
  } else if (hull.size() == 2) {
    best = origin_segment_distance(hull[0], hull[1]);
  } else {
    for (size_t i = 0; i < hull.size(); ++i)
      best = std::min(best, origin_segment_distance(hull[i], hull[(i + 1) % hull.size()]));
  }
  return best <= r;
}

std::vector<BoxCountAt> box_count_segments_2(const std::vector<Segment2>& segments, const AlignedBox& specimen,
                                             const CrackBoxCountOptions& opt) {
  check_common(specimen, 2, opt);
  for (size_t i = 0; i < segments.size(); ++i) {
    const auto& s = segments[i];
    for (int ax = 0; ax < 2; ++ax) {
      if (!std::isfinite(s.a[ax]) || !std::isfinite(s.b[ax]))
        throw InputError("box counting: segment " + std::to_string(i) + " is not finite");
      if (!inside_closed(0.5 * (s.a[ax] + s.b[ax]), specimen.lo[ax], specimen.hi[ax]))
        throw InputError("box counting: segment " + std::to_string(i) + " lies outside the specimen");
    }
  }
  auto bounds = [](const Segment2& s, V3& lo, V3& hi) {
    lo = {std::min(s.a[0], s.b[0]), std::min(s.a[1], s.b[1]), 0};
    hi = {std::max(s.a[0], s.b[0]), std::max(s.a[1], s.b[1]), 0};
  };
  auto meets = [](const Segment2& s, const V3& lo, const V3& hi) {
    return segment_intersects_box_2(s, {lo[0], lo[1]}, {hi[0], hi[1]});
  };
  return over_offsets(specimen, 2, opt, [&](const Grid& g) { return count_grid(segments, g, bounds, meets); });
}

std::vector<BoxCountAt> box_count_discs_3(const std::vector<Disc3>& discs, const AlignedBox& specimen,
                                          const CrackBoxCountOptions& opt) {
  check_common(specimen, 3, opt);
  for (size_t i = 0; i < discs.size(); ++i) {
    const auto& d = discs[i];
    const std::string who = "box counting: disc " + std::to_string(i);
    for (int ax = 0; ax < 3; ++ax) {
      if (!std::isfinite(d.centre[ax]) || !std::isfinite(d.normal[ax])) throw InputError(who + " is not finite");
      if (!inside_closed(d.centre[ax], specimen.lo[ax], specimen.hi[ax]))
        throw InputError(who + " lies outside the specimen");
    }
    if (!(std::abs(std::sqrt(dot(d.normal, d.normal)) - 1) <= 1e-6)) throw InputError(who + ": the normal is not a unit vector");
    if (!(d.radius >= 0) || !std::isfinite(d.radius)) throw InputError(who + ": the radius must be finite and >= 0");
  }
  auto bounds = [](const Disc3& d, V3& lo, V3& hi) {
    for (int ax = 0; ax < 3; ++ax) {
      const double h = d.radius * std::sqrt(std::max(0.0, 1 - d.normal[ax] * d.normal[ax]));
      lo[ax] = d.centre[ax] - h;
      hi[ax] = d.centre[ax] + h;
    }
  };
  auto meets = [](const Disc3& d, const V3& lo, const V3& hi) { return disc_intersects_box_3(d, lo, hi); };
  return over_offsets(specimen, 3, opt, [&](const Grid& g) { return count_grid(discs, g, bounds, meets); });
}

std::vector<BoxCountAt> box_count_points(const std::vector<std::array<double, 3>>& points, const AlignedBox& specimen,
                                         int dimension, const CrackBoxCountOptions& opt) {
  if (dimension != 2 && dimension != 3) throw InputError("box counting: dimension must be 2 or 3");
  check_common(specimen, dimension, opt);
  for (size_t i = 0; i < points.size(); ++i)
    for (int ax = 0; ax < dimension; ++ax)
      if (!std::isfinite(points[i][ax]) || !inside_closed(points[i][ax], specimen.lo[ax], specimen.hi[ax]))
        throw InputError("box counting: point " + std::to_string(i) + " lies outside the specimen");
  return over_offsets(specimen, dimension, opt, [&](const Grid& g) {
    std::vector<std::int64_t> ids;
    ids.reserve(points.size());
    for (const auto& p : points) {
      std::array<std::int64_t, 3> idx{0, 0, 0};
      for (int ax = 0; ax < dimension; ++ax) {
        const double f = std::floor((p[ax] - g.origin[ax]) / g.a);
        idx[ax] = std::clamp<std::int64_t>(static_cast<std::int64_t>(f), 0, g.n[ax] - 1);
      }
      ids.push_back(g.id(idx[0], idx[1], idx[2]));
    }
    std::sort(ids.begin(), ids.end());
    return static_cast<std::int64_t>(std::unique(ids.begin(), ids.end()) - ids.begin());
  });
}

std::vector<double> geometric_box_sizes(double a_max, double a_min, double factor) {
  if (!(a_min > 0) || !std::isfinite(a_max) || !(a_min <= a_max))
    throw InputError("box sizes: need 0 < smallest box <= largest box (got " + std::to_string(a_min) + " and " +
                     std::to_string(a_max) + " m)");
  if (!(factor > 1) || !std::isfinite(factor)) throw InputError("box sizes: the factor must be > 1");
  std::vector<double> out;
  for (int k = 0;; ++k) {
    const double a = a_max / std::pow(factor, k);
    if (a < a_min * (1 - 1e-9)) break;
    out.push_back(a);
    if (out.size() > 200) throw InputError("box sizes: more than 200 sizes in the series");
  }
  return out;
}

}  // namespace sedrock::voxel
