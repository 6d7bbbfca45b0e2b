// Unit: the exact segment–box and disc–box predicates (hand cases and a brute-force comparison on
// random cases), the grid counts over offsets, the centres count, the geometric size series.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sedrock/voxel/crack_box_count.hpp"
#include "sedrock/voxel/errors.hpp"

using namespace sedrock::voxel;

namespace {

using A2 = std::array<double, 2>;
using A3 = std::array<double, 3>;

/// Distance from a point to the closed box (0 inside).
double point_box_distance(const A3& p, const A3& lo, const A3& hi, int dim) {
  double d2 = 0;
  for (int a = 0; a < dim; ++a) {
    const double v = std::max({lo[a] - p[a], 0.0, p[a] - hi[a]});
    d2 += v * v;
  }
  return std::sqrt(d2);
}

/// Brute force: the smallest distance from the segment to the box, by ternary search (the
/// distance to a convex set is convex along the segment).
double segment_box_distance(const Segment2& s, const A2& lo, const A2& hi) {
  auto f = [&](double t) {
    return point_box_distance({s.a[0] + t * (s.b[0] - s.a[0]), s.a[1] + t * (s.b[1] - s.a[1]), 0}, {lo[0], lo[1], 0},
                              {hi[0], hi[1], 0}, 2);
  };
  // The smallest value seen is kept: on a plateau of zeros the bracket drifts to its edge.
  double l = 0, r = 1, best = std::min(f(0), f(1));
  for (int k = 0; k < 200; ++k) {
    const double m1 = l + (r - l) / 3, m2 = r - (r - l) / 3, f1 = f(m1), f2 = f(m2);
    best = std::min({best, f1, f2});
    if (f1 < f2) r = m2;
    else l = m1;
  }
  return best;
}

/// Brute force: the smallest distance from the disc to the box, by nested ternary searches over
/// the disc in polar-free form (u, w) in [-R, R]², restricted to the disc (convex over a convex set).
double disc_box_distance(const Disc3& d, const A3& lo, const A3& hi) {
  A3 n = d.normal, e{1, 0, 0};
  if (std::abs(n[0]) > 0.6) e = {0, 1, 0};
  A3 u{n[1] * e[2] - n[2] * e[1], n[2] * e[0] - n[0] * e[2], n[0] * e[1] - n[1] * e[0]};
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& v : u) v /= ul;
  const A3 w{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
  const double R = d.radius;
  auto at = [&](double p, double q) {
    A3 x;
    for (int a = 0; a < 3; ++a) x[a] = d.centre[a] + p * u[a] + q * w[a];
    return point_box_distance(x, lo, hi, 3);
  };
  // Ternary searches keeping the smallest value seen (a plateau of zeros would drift to its edge).
  auto search = [](double l, double r, auto&& f) {
    double best = std::min(f(l), f(r));
    for (int k = 0; k < 100; ++k) {
      const double m1 = l + (r - l) / 3, m2 = r - (r - l) / 3, f1 = f(m1), f2 = f(m2);
      best = std::min({best, f1, f2});
      if (f1 < f2) r = m2;
      else l = m1;
    }
    return best;
  };
  auto over_q = [&](double p) {  // min over the chord at p
    const double h = std::sqrt(std::max(0.0, R * R - p * p));
    return search(-h, h, [&](double q) { return at(p, q); });
  };
  return search(-R, R, over_q);
}

}  // namespace

TEST(SegmentBox, HandCases) {
  const A2 lo{0, 0}, hi{1, 1};
  EXPECT_TRUE(segment_intersects_box_2({{0.2, 0.2}, {0.3, 0.4}}, lo, hi));    // inside
  EXPECT_TRUE(segment_intersects_box_2({{-1, 0.5}, {2, 0.5}}, lo, hi));       // through, both ends out
  EXPECT_TRUE(segment_intersects_box_2({{-0.5, 0.5}, {0.5, 1.5}}, lo, hi));   // touches the corner (0,1)
  EXPECT_FALSE(segment_intersects_box_2({{-0.5, 0.6}, {0.4, 1.5}}, lo, hi));  // passes the corner outside
  EXPECT_TRUE(segment_intersects_box_2({{0.5, 1}, {0.7, 1}}, lo, hi));        // along the top edge
  EXPECT_FALSE(segment_intersects_box_2({{0.5, 1.01}, {0.7, 1.01}}, lo, hi));
  EXPECT_TRUE(segment_intersects_box_2({{0.5, 0.5}, {0.5, 0.5}}, lo, hi));    // a point inside
  EXPECT_FALSE(segment_intersects_box_2({{1.5, 0.5}, {1.5, 0.5}}, lo, hi));
  EXPECT_FALSE(segment_intersects_box_2({{1.2, -1}, {1.2, 2}}, lo, hi));      // vertical, beside
  EXPECT_FALSE(segment_intersects_box_2({{2, 0}, {3, 1}}, lo, hi));           // on the diagonal's line, beyond
}

TEST(SegmentBox, AgreesWithBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 2);
  int decided = 0;
  for (int k = 0; k < 20000; ++k) {
    const Segment2 s{{u(rng), u(rng)}, {u(rng), u(rng)}};
    const A2 lo{0, 0}, hi{1, 1};
    const double d = segment_box_distance(s, lo, hi);
    if (d > 0 && d < 1e-9) continue;  // too close to call in floating point
    ++decided;
    EXPECT_EQ(segment_intersects_box_2(s, lo, hi), d == 0) << k << " distance " << d;
  }
  EXPECT_GT(decided, 19000);
}

TEST(DiscBox, HandCases) {
  const A3 lo{0, 0, 0}, hi{1, 1, 1};
  EXPECT_TRUE(disc_intersects_box_3({{0.5, 0.5, 0.5}, {0, 0, 1}, 0.01}, lo, hi));  // centre inside
  EXPECT_TRUE(disc_intersects_box_3({{1.5, 0.5, 0.5}, {0, 0, 1}, 0.6}, lo, hi));   // reaches in sideways
  EXPECT_FALSE(disc_intersects_box_3({{1.5, 0.5, 0.5}, {0, 0, 1}, 0.4}, lo, hi));
  EXPECT_FALSE(disc_intersects_box_3({{0.5, 0.5, 1.5}, {0, 0, 1}, 10}, lo, hi));   // parallel, above
  EXPECT_TRUE(disc_intersects_box_3({{0.5, 0.5, 1.0}, {0, 0, 1}, 0.1}, lo, hi));   // in the top face's plane
  EXPECT_TRUE(disc_intersects_box_3({{0.5, 0.5, 1.3}, {1, 0, 0}, 0.31}, lo, hi));  // edge-on, dips in
  EXPECT_FALSE(disc_intersects_box_3({{0.5, 0.5, 1.3}, {1, 0, 0}, 0.29}, lo, hi));
  // The case a "plane cuts the box and the ball touches it" test gets wrong: centre (1.1, .5, .5)
  // is 0.1 from the box, its plane x + z = 1.6 cuts the box, but within the plane the box's
  // section is sqrt(0.02) = 0.141 away.
  const double s = 1 / std::sqrt(2.0);
  EXPECT_FALSE(disc_intersects_box_3({{1.1, 0.5, 0.5}, {s, 0, s}, 0.12}, lo, hi));
  EXPECT_TRUE(disc_intersects_box_3({{1.1, 0.5, 0.5}, {s, 0, s}, 0.15}, lo, hi));
  // A plane that cuts off a small corner (x + y + z = 2.99): the section, a triangle of side
  // 0.014 near (1, 1, 1), lies between 0.2404 and 0.26 from the centre.
  const double t = 1 / std::sqrt(3.0);
  EXPECT_TRUE(disc_intersects_box_3({{1.1, 1.1, 0.79}, {t, t, t}, 0.26}, lo, hi));
  EXPECT_FALSE(disc_intersects_box_3({{1.1, 1.1, 0.79}, {t, t, t}, 0.23}, lo, hi));
}

TEST(DiscBox, AgreesWithBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 1.8), r(0.05, 0.9);
  std::normal_distribution<double> g(0, 1);
  int decided = 0, hits = 0;
  for (int k = 0; k < 3000; ++k) {
    Disc3 d;
    d.centre = {u(rng), u(rng), u(rng)};
    A3 n{g(rng), g(rng), g(rng)};
    const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    d.normal = {n[0] / nl, n[1] / nl, n[2] / nl};
    d.radius = r(rng);
    const double dist = disc_box_distance(d, {0, 0, 0}, {1, 1, 1});
    // The nested ternary search converges to ~1e-12; cases within 1e-7 of touching are skipped.
    if (dist > 1e-10 && dist < 1e-7) continue;
    ++decided;
    const bool brute = dist <= 1e-10;
    hits += brute;
    EXPECT_EQ(disc_intersects_box_3(d, {0, 0, 0}, {1, 1, 1}), brute) << k << " distance " << dist;
  }
  EXPECT_GT(decided, 2900);
  EXPECT_GT(hits, 300);           // both outcomes well represented
  EXPECT_LT(hits, decided - 300);
}

TEST(CrackBoxCount, CountsOverOffsets) {
  // One horizontal segment across [0.1, 0.9] at y = 0.3 in the unit square, a = 0.25: offset 0
  // meets columns 0..3 of row 1 (4 boxes); the best shifted grid cannot do better than 4.
  CrackBoxCountOptions opt;
  opt.box_sizes_m = {0.25};
  opt.offsets = 4;
  const AlignedBox sq{{0, 0, 0}, {1, 1, 0}};
  auto n = box_count_segments_2({{{0.1, 0.3}, {0.9, 0.3}}}, sq, opt);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_EQ(n[0].count, 4);
  // On a grid line (y = 0.25) with offset 0 the closed boxes of rows 0 and 1 both meet it: 8; a
  // shifted grid gives 4 again, the mean over offsets is in between.
  n = box_count_segments_2({{{0.1, 0.25}, {0.9, 0.25}}}, sq, opt);
  EXPECT_EQ(n[0].count, 4);
  opt.offsets = 1;
  n = box_count_segments_2({{{0.1, 0.25}, {0.9, 0.25}}}, sq, opt);
  EXPECT_EQ(n[0].count, 8);
  EXPECT_EQ(n[0].grid_boxes, 16);
  EXPECT_DOUBLE_EQ(n[0].occupied_fraction(), 0.5);
  opt.offsets = 4;
  opt.statistic = OffsetStatistic::Mean;
  n = box_count_segments_2({{{0.1, 0.25}, {0.9, 0.25}}}, sq, opt);
  EXPECT_GT(n[0].count, 4);
  EXPECT_LT(n[0].count, 8);
  // Grids with offsets cover the specimen with one more box along the shifted axes.
  EXPECT_GT(n[0].grid_boxes, 16);
}

TEST(CrackBoxCount, CentresAndDiscs) {
  CrackBoxCountOptions opt;
  opt.box_sizes_m = {0.5, 0.25};
  opt.offsets = 1;
  const AlignedBox cube{{0, 0, 0}, {1, 1, 1}};
  const std::vector<A3> pts{{0.1, 0.1, 0.1}, {0.2, 0.2, 0.2}, {0.9, 0.9, 0.9}, {1.0, 1.0, 1.0}, {0.6, 0.1, 0.1}};
  const auto n = box_count_points(pts, cube, 3, opt);
  EXPECT_EQ(n[0].count, 3);  // (0,0,0) twice, (1,1,1) twice (the last box is closed), (1,0,0)
  EXPECT_EQ(n[1].count, 3);
  const auto n2 = box_count_points(pts, cube, 2, opt);
  EXPECT_EQ(n2[0].count, 3);
  EXPECT_EQ(n2[0].grid_boxes, 4);
  // A disc in the plane z = 0.5 (a grid plane at a = 0.5 and 0.25), radius 0.3 about the centre:
  // at a = 0.5 it meets the 4 columns, in both layers of closed boxes: 8.
  const auto d = box_count_discs_3({{{0.5, 0.5, 0.5}, {0, 0, 1}, 0.3}}, cube, opt);
  EXPECT_EQ(d[0].count, 8);
  EXPECT_THROW(box_count_points({{1.5, 0.5, 0.5}}, cube, 3, opt), InputError);
  EXPECT_THROW(box_count_discs_3({{{0.5, 0.5, 0.5}, {0, 0, 2}, 0.3}}, cube, opt), InputError);
  EXPECT_THROW(box_count_segments_2({{{1.5, 0.5}, {1.7, 0.5}}}, cube, opt), InputError);
  opt.box_sizes_m = {0};
  EXPECT_THROW(box_count_points(pts, cube, 3, opt), InputError);
}

TEST(CrackBoxCount, GeometricSeries) {
  const auto s = geometric_box_sizes(5e-3, 0.46e-3, 2);
  ASSERT_EQ(s.size(), 4u);  // 5, 2.5, 1.25, 0.625 mm
  EXPECT_DOUBLE_EQ(s[3], 0.625e-3);
  EXPECT_EQ(geometric_box_sizes(1, 0.125, 2).size(), 4u);  // the end point is kept
  EXPECT_THROW(geometric_box_sizes(1e-3, 2e-3, 2), InputError);
  EXPECT_THROW(geometric_box_sizes(1e-3, 1e-4, 1), InputError);
}
