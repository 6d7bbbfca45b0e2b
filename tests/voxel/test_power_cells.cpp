// Verification of the power cells (CGAL regular triangulation, weights R²) and of Eq. 16 cement
// against a brute-force oracle (owner by least power distance over all spheres, l from every
// radical plane and the box walls).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sedrock/voxel/cement.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"

using namespace sedrock::voxel;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Brute force l(r) from every other sphere's radical plane and the box.
double oracle_l(const std::vector<Sphere>& s, const Box3& box, std::size_t i, const std::array<double, 3>& u) {
  // Ray ci + t·u inside cell i for t in [t_lo, t_hi]; l = t_hi − Ri if the surface point is in it.
  double t_hi = std::numeric_limits<double>::infinity(), t_lo = 0;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (j == i) continue;
    double ud = 0, d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double d = s[j].centre_m[a] - s[i].centre_m[a];
      ud += u[a] * d;
      d2 += d * d;
    }
    const double b = d2 + s[i].radius_m * s[i].radius_m - s[j].radius_m * s[j].radius_m;
    if (ud > 0) t_hi = std::min(t_hi, b / (2 * ud));
    if (ud < 0) t_lo = std::max(t_lo, b / (2 * ud));
  }
  if (t_lo > s[i].radius_m) return 0;
  for (int a = 0; a < 3; ++a) {
    if (u[a] > 0) t_hi = std::min(t_hi, (box.hi_m[a] - s[i].centre_m[a]) / u[a]);
    if (u[a] < 0) t_hi = std::min(t_hi, (box.lo_m[a] - s[i].centre_m[a]) / u[a]);
  }
  return std::max(0.0, t_hi - s[i].radius_m);
}

// Number of voxels where the library's cement disagrees with the oracle.
std::int64_t cement_mismatches(const std::vector<Sphere>& s, const Box3& box, const VoxelLattice& lat,
                               const CementParams& p, std::int64_t* cement_count) {
  LabelGrid grid = rasterize_spheres(s, lat);
  CementGeometry geo(s, box, lat.covered_box(), mean_radius_m(s));
  apply_cement(grid, geo, p);
  const LabelVolume vol = grid.to_volume();
  const double mean_mm = mean_radius_m(s) * 1e3;
  std::int64_t bad = 0, cement = 0;
  for (std::int64_t k = 0; k < lat.dims[2]; ++k)
    for (std::int64_t j = 0; j < lat.dims[1]; ++j)
      for (std::int64_t i = 0; i < lat.dims[0]; ++i) {
        const std::array<double, 3> x{lat.centre_m(0, i), lat.centre_m(1, j), lat.centre_m(2, k)};
        bool in_grain = false;
        std::size_t owner = 0;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t g = 0; g < s.size(); ++g) {
          double d2 = 0;
          for (int a = 0; a < 3; ++a) d2 += (x[a] - s[g].centre_m[a]) * (x[a] - s[g].centre_m[a]);
          in_grain = in_grain || d2 <= s[g].radius_m * s[g].radius_m;
          if (d2 - s[g].radius_m * s[g].radius_m < best) {
            best = d2 - s[g].radius_m * s[g].radius_m;
            owner = g;
          }
        }
        std::uint8_t expect = 1;
        if (!in_grain) {
          std::array<double, 3> u;
          double dist = 0;
          for (int a = 0; a < 3; ++a) {
            u[a] = x[a] - s[owner].centre_m[a];
            dist += u[a] * u[a];
          }
          dist = std::sqrt(dist);
          for (double& c : u) c /= dist;
          const double l_mm = oracle_l(s, box, owner, u) * 1e3;
          const double delta = cement_increment_mm(s[owner].radius_m * 1e3, mean_mm, l_mm, p);
          expect = (dist - s[owner].radius_m) * 1e3 <= delta ? 2 : 0;
        }
        bad += vol.at(i, j, k) != expect;
        cement += vol.at(i, j, k) == 2;
      }
  if (cement_count) *cement_count = cement;
  return bad;
}
}  // namespace

// Power faces of touching unequal spheres pass through the contact point: along the line of
// centres the cell of the small sphere ends exactly at its surface (l = 0), and a ray at angle θ
// meets the face at R1/cos θ — where the plain Voronoi bisector would sit at d/2 instead.
TEST(PowerCellsVerification, TouchingUnequalSpheresShareFaceThroughContact) {
  const double r1 = 0.07e-3, r2 = 0.13e-3;
  std::vector<Sphere> s{{{0.5e-3, 0.5e-3, 0.5e-3}, r1}, {{0.5e-3 + r1 + r2, 0.5e-3, 0.5e-3}, r2}};
  const Box3 box{{0, 0, 0}, {1e-3, 1e-3, 1e-3}};
  const PowerCells cells = compute_power_cells(s, box);
  ASSERT_EQ(cells.neighbours(0), std::vector<std::uint32_t>{1});
  // Exit distances of 0.07–0.5 mm from a radical plane or a box face: 1e-15 m is round-off.
  EXPECT_NEAR(cell_exit_distance_m(cells, s, 0, {1, 0, 0}), r1, 1e-15);
  EXPECT_NEAR(cell_exit_distance_m(cells, s, 1, {-1, 0, 0}), r2, 1e-15);
  EXPECT_EQ(surface_to_cell_m(cells, s, 0, {1, 0, 0}), 0.0);
  const double th = 30 * kPi / 180;
  EXPECT_NEAR(cell_exit_distance_m(cells, s, 0, {std::cos(th), std::sin(th), 0}), r1 / std::cos(th), 1e-15);
  EXPECT_GT(std::abs(0.5 * (r1 + r2) - r1), 1e-5);  // the Voronoi bisector would be elsewhere
  // Away from the other sphere the cell is clipped by the domain box.
  EXPECT_NEAR(cell_exit_distance_m(cells, s, 0, {0, 0, 1}), 0.5e-3, 1e-15);
}

TEST(PowerCellsUnit, EnclosedSmallGrainIsHiddenAndGrowsNothing) {
  // Six grains of R = 0.13 mm at ±0.1 mm on the axes around one of r = 0.07 mm: its cell is
  // |x_k| ≤ (a² + r² − R²)/(2a) < 0, empty.
  const double a = 0.1e-3, c = 0.5e-3;
  std::vector<Sphere> s{{{c, c, c}, 0.07e-3}};
  for (int k = 0; k < 3; ++k)
    for (int sg = -1; sg <= 1; sg += 2) {
      Sphere b{{c, c, c}, 0.13e-3};
      b.centre_m[k] += sg * a;
      s.push_back(b);
    }
  const PowerCells cells = compute_power_cells(s, {{0, 0, 0}, {1e-3, 1e-3, 1e-3}});
  EXPECT_TRUE(cells.is_hidden(0));
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_FALSE(cells.is_hidden(i));
  EXPECT_EQ(surface_to_cell_m(cells, s, 0, {1, 0, 0}), 0.0);
}

TEST(PowerCellsUnit, CentreOutsideOwnCellGrowsNothingThere) {
  // Two spheres only: the small one's cell is the half-space beyond the radical plane, 0.29 mm on
  // the far side of its centre; its surface is not in it, so l = 0 (no floating cement).
  std::vector<Sphere> s{{{0.5e-3, 0.5e-3, 0.5e-3}, 0.13e-3}, {{0.52e-3, 0.5e-3, 0.5e-3}, 0.07e-3}};
  const PowerCells cells = compute_power_cells(s, {{0, 0, 0}, {1e-3, 1e-3, 1e-3}});
  const auto t = cell_ray_interval_m(cells, s, 1, {1, 0, 0});
  EXPECT_NEAR(t[0], 0.29e-3, 1e-12);  // radical plane at (d² + R0² − R1²)/(2d) from grain 0, less d: round-off only
  EXPECT_EQ(surface_to_cell_m(cells, s, 1, {1, 0, 0}), 0.0);
}

// ξ = ζ = 0: Δ = min(κ, l), a uniform rim of κ capped by the cell. Two spheres 0.05 mm apart:
// along the axis l = 0.025 mm < κ = 0.04 mm, so the gap fills up to the radical plane; elsewhere the
// rim is κ thick. Checked voxel by voxel against the oracle (0 mismatches allowed but for ties).
TEST(CementVerification, ZeroExponentsGiveUniformRimCappedByCell) {
  std::vector<Sphere> s{{{0.3e-3, 0.3e-3, 0.3e-3}, 0.1e-3}, {{0.55e-3, 0.3e-3, 0.3e-3}, 0.1e-3}};
  const Box3 box{{0, 0, 0}, {0.85e-3, 0.6e-3, 0.6e-3}};
  const auto lat = make_lattice(box, 5e-6);
  std::int64_t cement = 0;
  EXPECT_LE(cement_mismatches(s, box, lat, {0, 0, 0.04}, &cement), 2);
  // Rim volume: two shells of thickness κ minus what the radical plane cuts off; bounds: less than
  // two full shells, more than two shells minus the caps beyond the plane.
  const double shell = 4.0 / 3.0 * kPi * (std::pow(0.14e-3, 3) - std::pow(0.1e-3, 3));
  const double cement_vol = static_cast<double>(cement) * 125e-18;
  EXPECT_LT(cement_vol, 2 * shell);
  EXPECT_GT(cement_vol, 1.6 * shell);
  // Along the axis, the whole gap between the spheres is cement.
  LabelGrid grid = rasterize_spheres(s, lat);
  CementGeometry geo(s, box, box, mean_radius_m(s));
  apply_cement(grid, geo, {0, 0, 0.04});
  for (std::int64_t i = 81; i < 89; ++i) EXPECT_EQ(grid.get(i, 60, 60), Label::cement) << i;
}

// A random overlapping pack in a box: library (CGAL neighbours, block candidates) == oracle.
TEST(CementVerification, MatchesBruteForceOnRandomPack) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(0.1e-3, 0.5e-3), rad(0.07e-3, 0.13e-3);
  std::vector<Sphere> s;
  for (int i = 0; i < 14; ++i) s.push_back({{pos(rng), pos(rng), pos(rng)}, rad(rng)});
  const Box3 box{{0, 0, 0}, {0.6e-3, 0.6e-3, 0.6e-3}};
  const auto lat = make_lattice(box, 10e-6);
  for (CementParams p : {CementParams{1, 1, 0.435}, CementParams{1, 0, 0.02}, CementParams{2, -1, 1e-3},
                         CementParams{-2, 0.5, 0.1}}) {
    // As above: 0 mismatches but for ties (a voxel centre exactly on a cell face or on the rim).
    EXPECT_LE(cement_mismatches(s, box, lat, p, nullptr), 2) << "xi=" << p.xi << " zeta=" << p.zeta;
  }
}

TEST(CementUnit, Eq16InMillimetres) {
  // R0 = R̄: factor 1; ζ = 1: κ·l; ζ = −1, small l: capped at l; l = 0: no growth.
  EXPECT_DOUBLE_EQ(cement_increment_mm(0.1, 0.1, 0.02, {1, 1, 0.435}), 0.435 * 0.02);
  EXPECT_DOUBLE_EQ(cement_increment_mm(0.05, 0.1, 0.02, {1, 1, 0.435}), 2 * 0.435 * 0.02);
  EXPECT_DOUBLE_EQ(cement_increment_mm(0.1, 0.1, 0.005, {1, -1, 1.46e-4}), 0.005);
  EXPECT_DOUBLE_EQ(cement_increment_mm(0.1, 0.1, 0.05, {1, -1, 1.46e-4}), 1.46e-4 / 0.05);
  EXPECT_DOUBLE_EQ(cement_increment_mm(0.1, 0.1, 0.0, {1, -1, 1.46e-4}), 0.0);
  EXPECT_THROW(validate_cement_params({std::nan(""), 1, 1}), InputError);
  EXPECT_THROW(validate_cement_params({1, 1, -1}), InputError);
}

TEST(CementUnit, SolvedKappaHitsTargetAndUnreachableTargetsAreErrors) {
  std::vector<Sphere> s{{{0.3e-3, 0.3e-3, 0.3e-3}, 0.1e-3}, {{0.5e-3, 0.3e-3, 0.3e-3}, 0.11e-3}};
  const Box3 box{{0.15e-3, 0.15e-3, 0.15e-3}, {0.65e-3, 0.45e-3, 0.45e-3}};
  const auto lat = make_lattice(box, 5e-6);
  const LabelGrid grid = rasterize_spheres(s, lat);
  CementGeometry geo(s, box, box, mean_radius_m(s));
  const double phi0 = porosity(grid.to_volume());
  const double target = phi0 - 0.1;
  const double kappa = solve_kappa_for_porosity(grid, geo, {1, 0, 0}, target);
  LabelGrid g = grid;
  const auto st = apply_cement(g, geo, {1, 0, kappa});
  // Porosity is a step function of κ (voxels at equal distance switch together): the solved κ is
  // the smallest reaching the target, so just below it the porosity is above the target.
  EXPECT_LE(st.porosity_after, target + 1e-12);
  // One step of φ(κ) is one set of equal-κc voxels: ζ = 0 gives κc = gap/f, and both centres sit on
  // voxel corners, so whole shells of lattice points share a gap. Recomputed for this geometry
  // (100×60×60 voxels, one voxel 2.8e-6): the largest such set is 266 voxels (7.4e-4); the solved
  // κ's set has 85 and overshoots the target by 49 voxels (1.4e-4). 0.002 = 720 voxels is ~2.7×
  // the largest step: a bound on one step with margin, not on the (smaller) actual overshoot.
  EXPECT_GT(st.porosity_after, target - 0.002);
  LabelGrid below = grid;
  EXPECT_GT(apply_cement(below, geo, {1, 0, kappa * (1 - 1e-12)}).porosity_after, target);
  EXPECT_THROW(solve_kappa_for_porosity(grid, geo, {1, 0, 0}, phi0 + 0.01), InputError);
  EXPECT_THROW(solve_kappa_for_porosity(grid, geo, {1, 0, 0}, 0.0), InputError);  // big grain's f < 1
  EXPECT_THROW(solve_kappa_for_porosity(grid, geo, {1, 0, 0}, std::nan("")), InputError);
}
