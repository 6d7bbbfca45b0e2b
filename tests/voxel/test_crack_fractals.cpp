// Verification: box counting of crack geometry on sets whose dimension is known exactly — a
// straight segment (1), a Koch curve (log 4 / log 3), a dense hatch filling a square (2), a
// planar set of discs in 3D (2), isolated short cracks (0) — and D unchanged when a set is
// translated or turned by 90°. Counts from sedrock::voxel, the slope from sedrock::analysis.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "sedrock/analysis/fractal.hpp"
#include "sedrock/voxel/crack_box_count.hpp"

using namespace sedrock;
using voxel::AlignedBox;
using voxel::Segment2;

namespace {

analysis::BoxCountingFit fit(const std::vector<voxel::BoxCountAt>& n) {
  std::vector<double> a, c;
  for (const auto& r : n) {
    a.push_back(r.box_size_m);
    c.push_back(r.count);
  }
  return analysis::fit_box_counting(a, c);
}

void report(const std::string& what, const std::vector<voxel::BoxCountAt>& n, const analysis::BoxCountingFit& f) {
  std::cout << what << ": D = " << f.dimension << " ± " << f.dimension_stderr << " (R² " << f.r_squared << ") over a = "
            << n.front().box_size_m << " .. " << n.back().box_size_m << "; N =";
  for (const auto& r : n) std::cout << ' ' << r.count;
  std::cout << std::endl;
}

voxel::CrackBoxCountOptions sizes(std::vector<double> a, int offsets = 4) {
  voxel::CrackBoxCountOptions o;
  o.box_sizes_m = std::move(a);
  o.offsets = offsets;
  return o;
}

/// The Koch curve of `level` generations on the unit segment from (0, 0) to (1, 0), bulging up.
std::vector<Segment2> koch(int level) {
  std::vector<Segment2> s{{{0, 0}, {1, 0}}};
  for (int l = 0; l < level; ++l) {
    std::vector<Segment2> next;
    for (const auto& g : s) {
      const double dx = (g.b[0] - g.a[0]) / 3, dy = (g.b[1] - g.a[1]) / 3;
      const std::array<double, 2> p1{g.a[0] + dx, g.a[1] + dy}, p3{g.a[0] + 2 * dx, g.a[1] + 2 * dy};
      // The apex: p1 plus the middle third turned by +60°.
      const double c = 0.5, sn = std::sqrt(3.0) / 2;
      const std::array<double, 2> p2{p1[0] + c * dx - sn * dy, p1[1] + sn * dx + c * dy};
      next.push_back({g.a, p1});
      next.push_back({p1, p2});
      next.push_back({p2, p3});
      next.push_back({p3, g.b});
    }
    s = std::move(next);
  }
  return s;
}

/// Segments of the lines y = x tan(angle) + k·spacing clipped to the square [x0, x1]², kept a
/// hair (1e-9) inside it so that they do not touch its edges.
std::vector<Segment2> hatch(double x0, double x1, double spacing, double angle) {
  std::vector<Segment2> out;
  const double e = 1e-9, lo = x0 + e, hi = x1 - e;
  const double ux = std::cos(angle), uy = std::sin(angle);  // line direction
  const double nx = -uy, ny = ux;                           // normal
  const double cx = 0.5 * (x0 + x1), cy = cx, half = (x1 - x0) * std::sqrt(2.0);
  for (double d = -half; d <= half; d += spacing) {
    // Points p = c + d n + t u with lo <= p <= hi on both axes.
    double t0 = -1e9, t1 = 1e9;
    const double px = cx + d * nx, py = cy + d * ny;
    for (auto [p, u] : {std::pair{px, ux}, std::pair{py, uy}}) {
      if (std::abs(u) < 1e-15) {
        if (p < lo || p > hi) t0 = 1, t1 = 0;
        continue;
      }
      double a = (lo - p) / u, b = (hi - p) / u;
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    if (t1 - t0 > 1e-12) out.push_back({{px + t0 * ux, py + t0 * uy}, {px + t1 * ux, py + t1 * uy}});
  }
  return out;
}

std::vector<Segment2> random_cracks(int n, double w, double h, double length, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(length, w - length), uy(length, h - length), ua(0, M_PI);
  std::vector<Segment2> out;
  for (int i = 0; i < n; ++i) {
    const double x = ux(rng), y = uy(rng), a = ua(rng), c = 0.5 * length * std::cos(a), s = 0.5 * length * std::sin(a);
    out.push_back({{x - c, y - s}, {x + c, y + s}});
  }
  return out;
}

}  // namespace

TEST(CrackFractals, StraightSegmentHasDimensionOne) {
  // A segment at an angle (not along a grid line) across the unit square, sizes 1/8 .. 1/256.
  // N(a) ≈ (|Δx| + |Δy|)/a + 1: the +1 end effect biases D low by about 1/(N at 1/8) ≈ 0.03 over
  // this range, so the tolerance is 0.03.
  const AlignedBox sq{{0, 0, 0}, {1, 1, 0}};
  const std::vector<Segment2> s{{{0.013, 0.021}, {0.987, 0.779}}};
  const auto n = voxel::box_count_segments_2(s, sq, sizes(voxel::geometric_box_sizes(1.0 / 8, 1.0 / 256, 2)));
  const auto f = fit(n);
  report("straight segment", n, f);
  EXPECT_NEAR(f.dimension, 1.0, 0.03);
}

TEST(CrackFractals, KochCurve) {
  // Level 8: 65536 segments of 1/6561. Sizes between the curve's extent and its smallest segment:
  // the triadic series 1/3 .. 1/6561 (the curve's own scale factor) and the dyadic 1/2 .. 1/4096
  // (which rides the log-periodic oscillation of N). Issue tolerance 0.05. Coarse boxes read
  // high (local slopes 1.30-1.32 at a > 1/100, a finite-size effect: at level 6, 1/3 .. 1/729,
  // the triadic fit gives 1.317), so the curve is taken deep enough for the fine end to weigh in.
  const auto k = koch(8);
  ASSERT_EQ(k.size(), 65536u);
  const AlignedBox box{{0, 0, 0}, {1, std::sqrt(3.0) / 6, 0}};
  const double expected = std::log(4.0) / std::log(3.0);
  const auto n3 = voxel::box_count_segments_2(k, box, sizes(voxel::geometric_box_sizes(1.0 / 3, 1.0 / 6561, 3)));
  const auto f3 = fit(n3);
  report("Koch curve, factor 3", n3, f3);
  EXPECT_NEAR(f3.dimension, expected, 0.05);
  const auto n2 = voxel::box_count_segments_2(k, box, sizes(voxel::geometric_box_sizes(1.0 / 2, 1.0 / 4096, 2)));
  const auto f2 = fit(n2);
  report("Koch curve, factor 2", n2, f2);
  EXPECT_NEAR(f2.dimension, expected, 0.05);
  // Below the smallest segment the curve is a set of straight pieces: the local slope falls to ~1.
  const auto fine = voxel::box_count_segments_2(k, box, sizes({1.0 / 19683, 1.0 / 59049}));
  const double tail = std::log(fine[1].count / fine[0].count) / std::log(3.0);
  std::cout << "Koch curve below its smallest segment: local slope " << tail << std::endl;
  // Two sizes, no fit. At a = L/3 and L/9 (L = 1/6561) a piece crosses only c ≈ 3.7 and 11 boxes
  // (|cos|+|sin| averages 1.24: a third of the pieces horizontal, the rest at ±60° or ±120°), so an
  // end/joint term of e boxes per piece gives the slope log((3c + e)/(c + e))/log 3. ±0.1 admits
  // e ≈ −0.55..+0.69 box per piece (−15%..+18% of the coarse count); docs/cracks.md measures 1.03,
  // i.e. e ≈ −0.18 (boxes shared at the joints).
  EXPECT_NEAR(tail, 1.0, 0.1);
}

// The scaling range the local slopes show (sedrock-cracks' wide count, issue 19) on a set whose
// answer is known: the Koch curve of level 8 counted by √2 from 1/4 down to 1/59049, nine times
// below its smallest segment (1/6561), where it is straight pieces (slope 1). The range found must
// hold the Koch slope (D within the 0.05 of the test above) over at least the 1.5 decades the issue
// asks a count to span, and stop before the straight pieces. Measured: 1/91 .. 1/5793 (1.81
// decades), D 1.267; the local slopes' log-periodic swing (the curve's lacunarity, larger at
// coarse sizes) exceeds ±0.1 beyond that.
TEST(CrackFractals, KochCurveScalingRangeFromTheLocalSlopes) {
  const auto k = koch(8);
  const AlignedBox box{{0, 0, 0}, {1, std::sqrt(3.0) / 6, 0}};
  const auto n = voxel::box_count_segments_2(k, box, sizes(voxel::geometric_box_sizes(1.0 / 4, 1.0 / 59049, std::sqrt(2.0))));
  std::vector<double> a, c;
  for (const auto& b : n) {
    a.push_back(b.box_size_m);
    c.push_back(b.count);
  }
  const auto r = sedrock::analysis::find_scaling_range(a, c, std::vector<bool>(a.size(), true), 0.1, 0.6);
  ASSERT_TRUE(r.has_value());
  std::cout << "Koch scaling range " << r->a_large << " .. " << r->a_small << " (" << r->decades << " decades): D "
            << r->fit.dimension << ", largest deviation " << r->max_deviation << std::endl;
  EXPECT_NEAR(r->fit.dimension, std::log(4.0) / std::log(3.0), 0.05);
  EXPECT_GE(r->decades, 1.5);
  EXPECT_GE(r->a_small, 1.0 / 6561 / 3);  // not deep into the straight pieces
}

TEST(CrackFractals, DenseHatchFillsASquare) {
  // Lines 1/1024 apart at 30° fill the square [0.25, 0.75]² inside the unit specimen; every box of
  // 1/8 .. 1/128 over the square holds a line. Boxes straddling the square's edge make N a little
  // larger than (0.5/a)² at some offsets; the minimum over offsets removes most of it: tolerance 0.05.
  const auto h = hatch(0.25, 0.75, 1.0 / 1024, M_PI / 6);
  const AlignedBox sq{{0, 0, 0}, {1, 1, 0}};
  const auto n = voxel::box_count_segments_2(h, sq, sizes(voxel::geometric_box_sizes(1.0 / 8, 1.0 / 128, 2)));
  const auto f = fit(n);
  report("hatch filling a square", n, f);
  EXPECT_NEAR(f.dimension, 2.0, 0.05);
  EXPECT_EQ(n.back().count, 64 * 64);  // aligned grid, segments kept off the edges: exact
}

TEST(CrackFractals, PlanarDiscsIn3DHaveDimensionTwo) {
  // Discs of radius 1/96 centred on a 1/128 lattice of the tilted plane z = 0.5 + 0.25 (x - 0.5)
  // cover it; sizes 1/8 .. 1/64 (at least twice the lattice step). The tilted plane crosses a
  // second layer of boxes in a quarter of the columns plus a line of boxes where it crosses a
  // layer boundary: N ≈ 1.25/a² + 1/a (1312 at a = 1/32, 5184 expected at 1/64), which biases D
  // low by about 0.04 over this range: tolerance 0.05 (the issue's).
  std::vector<voxel::Disc3> d;
  const double tilt = 0.25, nl = std::sqrt(1 + tilt * tilt);
  for (int i = 0; i < 128; ++i)
    for (int j = 0; j < 128; ++j) {
      const double x = (i + 0.5) / 128, y = (j + 0.5) / 128;
      d.push_back({{x, y, 0.5 + tilt * (x - 0.5)}, {-tilt / nl, 0, 1 / nl}, 1.0 / 96});
    }
  const AlignedBox cube{{0, 0, 0}, {1, 1, 1}};
  const auto n = voxel::box_count_discs_3(d, cube, sizes(voxel::geometric_box_sizes(1.0 / 8, 1.0 / 64, 2)));
  const auto f = fit(n);
  report("planar discs in 3D", n, f);
  EXPECT_NEAR(f.dimension, 2.0, 0.05);
  // A level plane off the grid planes meets exactly one layer of (1/a)² boxes at the best offset.
  std::vector<voxel::Disc3> flat;
  for (const auto& disc : d) flat.push_back({{disc.centre[0], disc.centre[1], 0.5 + 1.0 / 300}, {0, 0, 1}, disc.radius});
  const auto nf = voxel::box_count_discs_3(flat, cube, sizes({1.0 / 8, 1.0 / 16}));
  EXPECT_EQ(nf[0].count, 64);
  EXPECT_EQ(nf[1].count, 256);
}

TEST(CrackFractals, IsolatedShortCracksHaveDimensionZero) {
  // 16 cracks of 1 mm on a 0.25 m lattice, sizes from half the spacing down to 4 mm: every box
  // that holds a crack holds one crack, N = 16 at the best offset. Exact; 0.05 as in the issue.
  std::vector<Segment2> s;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ua(0, M_PI);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = 0.125 + 0.25 * i + 0.01 * j, y = 0.125 + 0.25 * j - 0.007 * i, a = ua(rng);
      s.push_back({{x - 5e-4 * std::cos(a), y - 5e-4 * std::sin(a)}, {x + 5e-4 * std::cos(a), y + 5e-4 * std::sin(a)}});
    }
  const AlignedBox sq{{0, 0, 0}, {1, 1, 0}};
  const auto n = voxel::box_count_segments_2(s, sq, sizes(voxel::geometric_box_sizes(1.0 / 8, 4e-3, 2)));
  const auto f = fit(n);
  report("isolated cracks", n, f);
  EXPECT_NEAR(f.dimension, 0.0, 0.05);
  // Counting centres gives the same here.
  std::vector<std::array<double, 3>> c;
  for (const auto& g : s) c.push_back({0.5 * (g.a[0] + g.b[0]), 0.5 * (g.a[1] + g.b[1]), 0});
  const auto nc = voxel::box_count_points(c, sq, 2, sizes(voxel::geometric_box_sizes(1.0 / 8, 4e-3, 2)));
  for (const auto& r : nc) EXPECT_EQ(r.count, 16);
}

TEST(CrackFractals, InvariantUnderTranslationAndQuarterTurn) {
  // 400 random cracks of 0.46 mm in a 40 × 60 mm patch of a fixed 70 × 70 mm specimen, sizes
  // 5 mm .. 0.625 mm. Moving the set by (13.3, -2.9) mm, or turning it by 90° (and moving it),
  // puts its cracks in other boxes of the same grid; the minimum over 4 × 4 offsets keeps D
  // within 0.05 (the tolerance).
  const double w = 0.040, h = 0.060, o = 0.005;
  auto s = random_cracks(400, w, h, 0.46e-3, 5);
  for (auto& g : s) {
    g.a = {g.a[0] + o, g.a[1] + o};
    g.b = {g.b[0] + o, g.b[1] + o};
  }
  const AlignedBox specimen{{0, 0, 0}, {0.070, 0.070, 0}};
  const auto opt = sizes(voxel::geometric_box_sizes(5e-3, 0.625e-3, 2));
  const auto f0 = fit(voxel::box_count_segments_2(s, specimen, opt));
  std::vector<Segment2> moved, turned;
  const double tx = 0.0133, ty = -0.0029;
  for (const auto& g : s) {
    moved.push_back({{g.a[0] + tx, g.a[1] + ty}, {g.b[0] + tx, g.b[1] + ty}});
    // 90° about a point off the specimen's centre (about it, the square grid would map onto itself).
    turned.push_back({{0.0651 - g.a[1], g.a[0] + 0.0017}, {0.0651 - g.b[1], g.b[0] + 0.0017}});
  }
  const auto f1 = fit(voxel::box_count_segments_2(moved, specimen, opt));
  const auto f2 = fit(voxel::box_count_segments_2(turned, specimen, opt));
  std::cout << "random cracks: D = " << f0.dimension << ", translated " << f1.dimension << ", turned " << f2.dimension
            << std::endl;
  EXPECT_NEAR(f1.dimension, f0.dimension, 0.05);
  EXPECT_NEAR(f2.dimension, f0.dimension, 0.05);
}

TEST(CrackFractals, DimensionDependsOnTheRange) {
  // The warning: 100 random cracks in a 40 mm specimen give D ≈ 1.1 over boxes from the
  // specimen's width down, and ≈ 0.5 from 5 mm down (to the crack length). Both ranges here
  // end at 0.625 mm; the large-box range is dominated by the specimen filling up.
  const double w = 0.040, h = 0.060;
  const auto s = random_cracks(100, w, h, 0.46e-3, 9);
  const AlignedBox box{{0, 0, 0}, {w, h, 0}};
  const auto nw = voxel::box_count_segments_2(s, box, sizes(voxel::geometric_box_sizes(0.040, 0.625e-3, 2)));
  const auto n5 = voxel::box_count_segments_2(s, box, sizes(voxel::geometric_box_sizes(5e-3, 0.625e-3, 2)));
  const auto fw = fit(nw), f5 = fit(n5);
  report("100 random cracks from 40 mm", nw, fw);
  report("100 random cracks from 5 mm", n5, f5);
  EXPECT_NEAR(fw.dimension, 1.1, 0.15);  // "about": one random set, ±0.15
  EXPECT_NEAR(f5.dimension, 0.5, 0.15);  // the same: one random set, ±0.15
}
