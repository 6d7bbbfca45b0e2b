// Verification: voxel porosity of a single sphere and of a simple cubic lattice converges to the
// exact value as the voxel shrinks; unit: lattice errors, block storage round trips.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"

using namespace sedrock::voxel;

namespace {
constexpr double kPi = 3.14159265358979323846;

double solid_fraction_single_sphere(double h) {
  // Unit-radius sphere (1 mm) centred off-grid in a 2.2 mm box.
  std::vector<Sphere> s{{{1.1e-3 + 0.123 * h, 1.1e-3 + 0.377 * h, 1.1e-3 + 0.251 * h}, 1e-3}};
  const auto lat = make_lattice(box_from_region({0, 2.2e-3, 0, 2.2e-3, 0, 2.2e-3}), h);
  const auto vol = rasterize_spheres(s, lat).to_volume();
  return (1.0 - porosity(vol)) * lat.covered_box().extent_m(0) * lat.covered_box().extent_m(1) *
         lat.covered_box().extent_m(2);
}
}  // namespace

// Tolerance: the centre-in-solid volume error of a sphere of radius R at voxel h is O(h/R)^2 on
// average and bounded by a few surface-voxel layers; we ask the relative error to fall below
// 2·(h/R)² + 1e-3 and to shrink as h halves (allowing noise of one surface shell of voxels).
TEST(RasterizeVerification, SingleSphereVolumeConverges) {
  const double exact = 4.0 / 3.0 * kPi * 1e-9;
  double previous = 1;
  for (double h : {0.1e-3, 0.05e-3, 0.025e-3}) {
    const double err = std::abs(solid_fraction_single_sphere(h) - exact) / exact;
    EXPECT_LT(err, 2 * (h / 1e-3) * (h / 1e-3) + 1e-3) << "h=" << h;
    EXPECT_LT(err, previous + 1e-3);
    previous = err;
  }
  EXPECT_LT(previous, 2e-3);
}

// Simple cubic lattice of touching spheres: porosity 1 − π/6 exactly. The sphere centres sit on a
// symmetric position of the voxel lattice (the worst case of lattice-point counting), so the error
// is first order: we ask it below a tenth of one surface layer of voxels (π·h/a·0.1) and shrinking.
TEST(RasterizeVerification, SimpleCubicPorosityConverges) {
  const double a = 0.2e-3, r = 0.1e-3;
  std::vector<Sphere> s;
  for (int i = -1; i <= 4; ++i)
    for (int j = -1; j <= 4; ++j)
      for (int k = -1; k <= 4; ++k) s.push_back({{i * a + 0.5 * a, j * a + 0.5 * a, k * a + 0.5 * a}, r});
  const double exact = 1 - kPi / 6;
  double previous = 1;
  for (int per_cell : {10, 20, 40}) {
    const double h = a / per_cell;
    const auto lat = make_lattice(box_from_region({0, 4 * a, 0, 4 * a, 0, 4 * a}), h);
    const double phi = porosity(rasterize_spheres(s, lat).to_volume());
    const double err = std::abs(phi - exact);
    EXPECT_LT(err, 0.1 * kPi / per_cell) << "voxels per cell " << per_cell;
    EXPECT_LE(err, previous);
    previous = err;
  }
}

TEST(RasterizeUnit, OverlapsCountedOnce) {
  std::vector<Sphere> s{{{0.5e-3, 0.5e-3, 0.5e-3}, 0.3e-3}, {{0.5e-3, 0.5e-3, 0.5e-3}, 0.3e-3}};
  const auto lat = make_lattice(box_from_region({0, 1e-3, 0, 1e-3, 0, 1e-3}), 0.02e-3);
  const auto one = rasterize_spheres({s[0]}, lat).to_volume();
  const auto two = rasterize_spheres(s, lat).to_volume();
  EXPECT_EQ(one.labels, two.labels);
}

TEST(RasterizeUnit, TooManyVoxelsIsAClearErrorBeforeAllocation) {
  try {
    make_lattice(box_from_region({0, 5e-3, 0, 5e-3, 0, 5e-3}), 1e-6);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2^31"), std::string::npos);
  }
}

TEST(RasterizeUnit, BadRegionsAndVoxelsRejected) {
  EXPECT_THROW(make_lattice(box_from_region({0, 0, 0, 1, 0, 1}), 0.1), InputError);
  EXPECT_THROW(make_lattice(box_from_region({0, 1, 1, 0, 0, 1}), 0.1), InputError);
  EXPECT_THROW(make_lattice(box_from_region({0, 1, 0, 1, 0, 1}), std::nan("")), InputError);
  EXPECT_THROW(make_lattice(box_from_region({0, std::nan(""), 0, 1, 0, 1}), 0.1), InputError);
  EXPECT_THROW(make_lattice(box_from_region({0, 1, 0, 1, 0, 1}), -0.1), InputError);
  std::vector<Sphere> bad{{{0, 0, 0}, std::nan("")}};
  EXPECT_THROW(rasterize_spheres(bad, make_lattice(box_from_region({0, 1, 0, 1, 0, 1}), 0.1)), InputError);
}

TEST(LabelGridUnit, BlocksRoundTripThroughDenseVolume) {
  const auto lat = make_lattice(box_from_region({0, 21e-3, 0, 13e-3, 0, 9e-3}), 1e-3);  // 21x13x9: partial blocks
  LabelVolume v;
  v.lattice = lat;
  v.labels.resize(static_cast<std::size_t>(lat.count()));
  for (std::size_t i = 0; i < v.labels.size(); ++i) v.labels[i] = static_cast<std::uint8_t>((i * 7 + i / 5) % 4);
  const auto g = grid_from_volume(v);
  EXPECT_EQ(g.to_volume().labels, v.labels);
  EXPECT_EQ(g.get(20, 12, 8), static_cast<Label>(v.at(20, 12, 8)));
  const auto c = g.label_counts();
  EXPECT_EQ(c[0] + c[1] + c[2] + c[3], lat.count());
}

TEST(MeasuresUnit, ProfilesAndSpecificSurfaceOfASphere) {
  // Specific-surface estimator: 2/3 of the face count recovers 4πR² for a sphere within 3%.
  const double R = 1e-3;
  std::vector<Sphere> s{{{1.5e-3, 1.5e-3, 1.5e-3}, R}};
  const auto lat = make_lattice(box_from_region({0, 3e-3, 0, 3e-3, 0, 3e-3}), 0.02e-3);
  const auto vol = rasterize_spheres(s, lat).to_volume();
  const double bulk = 27e-9;
  EXPECT_NEAR(specific_surface_per_m(vol) * bulk / (4 * kPi * R * R), 1.0, 0.03);
  const auto prof = porosity_profile(vol, 2);
  ASSERT_EQ(prof.size(), 150u);
  EXPECT_DOUBLE_EQ(prof.front(), 1.0);
  // Central slice: π R² / (3 mm)². Its voxel centres (0.5 h off the sphere's centre, h = 20 µm)
  // inside a 50-voxel circle number 7860 against π·50² = 7854: porosity 0.65067, 2.7e-4 below the
  // continuum 0.65093. Even all 2π·50 ≈ 314 voxels of the rim band wrong would move it 0.014, so
  // 0.01 is ~0.7 of that bound and ~37× the actual lattice error: loose, a one-sided guard against
  // a central slice left (partly) unfilled, not an accuracy check.
  EXPECT_LT(prof[75], 1.0 - kPi / 9 + 0.01);
  EXPECT_EQ(connected_porosity(vol, 0), porosity(vol));
}

// Connectivity is per axis: a straight pore tunnel along x connects the x faces only; a dead-end
// branch off it counts (it is connected to both faces through the tunnel); an isolated pore does not.
TEST(MeasuresUnit, ConnectedPorosityIsDirectional) {
  LabelVolume v;
  v.lattice = make_lattice(box_from_region({0, 10, 0, 10, 0, 10}), 1.0);
  v.labels.assign(1000, 1);
  for (int i = 0; i < 10; ++i) v.labels[v.index(i, 5, 5)] = 0;  // tunnel along x
  v.labels[v.index(3, 6, 5)] = 0;                               // dead-end branch
  v.labels[v.index(3, 7, 5)] = 0;
  v.labels[v.index(8, 1, 1)] = 0;                               // isolated voxel
  EXPECT_DOUBLE_EQ(connected_porosity(v, 0), 12.0 / 1000);
  EXPECT_DOUBLE_EQ(connected_porosity(v, 1), 0.0);
  EXPECT_DOUBLE_EQ(connected_porosity(v, 2), 0.0);
  EXPECT_DOUBLE_EQ(porosity(v), 13.0 / 1000);
  // Diagonal neighbours do not connect (6-connectivity).
  v.labels.assign(1000, 1);
  for (int i = 0; i < 10; ++i) v.labels[v.index(i, i % 2, 0)] = 0;
  EXPECT_DOUBLE_EQ(connected_porosity(v, 0), 0.0);
}
