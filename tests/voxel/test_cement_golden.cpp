// Golden: the paper's cementation figures (Sec. III.C, Figs. 9–10) on a compacted-like pack.
// Pack: 250 grains, R ~ U[0.07, 0.13] mm (the paper's distribution), over-compressed random
// packing (synthetic_pack.hpp) with nominal solid fraction 0.714 chosen so that the voxel porosity
// before cement is near the paper's 28.7% (measured 28.9%); periodic cube of side 1.17 mm (about
// 8× the paper's 0.6 mm region, to cut the ±1.5-point scatter of a 30-grain region), imaged at the
// paper's 5 µm. Tolerances (docs/tolerances.md): ±2 points on porosity, ×2 on κ.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/voxel/cement.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "synthetic_pack.hpp"

using namespace sedrock::voxel;

namespace {
struct Fixture {
  sedrock::voxel::testing::SyntheticPack pack;
  Box3 region;
  LabelGrid grid{VoxelLattice{}};
  std::unique_ptr<CementGeometry> geometry;
  double porosity_before = 0;
};

const Fixture& fixture() {
  static Fixture f = [] {
    Fixture x;
    x.pack = sedrock::voxel::testing::make_compressed_pack(250, 0.07e-3, 0.13e-3, 0.714, 7, 0.8e-3);
    x.region = Box3{{0, 0, 0}, {x.pack.side_m, x.pack.side_m, x.pack.side_m}};
    x.grid = rasterize_spheres(x.pack.spheres, make_lattice(x.region, 5e-6));
    x.geometry = std::make_unique<CementGeometry>(x.pack.spheres, x.pack.domain, x.region, x.pack.mean_radius_m);
    x.porosity_before = porosity(x.grid.to_volume());
    return x;
  }();
  return f;
}

double mean_connected_fraction(const LabelVolume& v) {
  const double phi = porosity(v);
  double sum = 0;
  for (int a = 0; a < 3; ++a) sum += connected_porosity(v, a) / phi;
  return sum / 3;
}
}  // namespace

TEST(CementGolden, PackResemblesPapersCompactedPack) {
  EXPECT_NEAR(fixture().porosity_before, 0.287, 0.01);  // ±1 point: precondition, η chosen for 28.7% (docs/voxel.md)
}

TEST(CementGolden, PapersParametersGive18Percent) {
  const Fixture& f = fixture();
  LabelGrid g = f.grid;
  const auto st = apply_cement(g, *f.geometry, {1.0, 1.0, 0.435});
  EXPECT_NEAR(st.porosity_after, 0.180, 0.02);  // ±2 points: the cement tolerance (docs/tolerances.md)
}

TEST(CementGolden, SolvedKappaForUniformGrowthNearPaper) {
  const Fixture& f = fixture();
  const double k = solve_kappa_for_porosity(f.grid, *f.geometry, {1.0, 0.0, 0}, 0.18);
  EXPECT_GT(k, 7.9e-3 / 2);  // ×2 on κ: the solver's agreement with the paper's hand-tuned κ
  EXPECT_LT(k, 7.9e-3 * 2);
}

TEST(CementGolden, SolvedKappaForThroatGrowthNearPaper) {
  const Fixture& f = fixture();
  const double k = solve_kappa_for_porosity(f.grid, *f.geometry, {1.0, -1.0, 0}, 0.18);
  EXPECT_GT(k, 1.46e-4 / 2);  // ×2 on κ: the solver's agreement with the paper's hand-tuned κ
  EXPECT_LT(k, 1.46e-4 * 2);
}

// Fig. 10c–e: at equal porosity the pore space is less connected for ζ = −1 than for ζ = 1.
TEST(CementGolden, ConnectedFractionFallsFromZetaOneToMinusOne) {
  const Fixture& f = fixture();
  double conn[2];
  const double zetas[2] = {1.0, -1.0};
  for (int c = 0; c < 2; ++c) {
    const double k = solve_kappa_for_porosity(f.grid, *f.geometry, {1.0, zetas[c], 0}, 0.18);
    LabelGrid g = f.grid;
    apply_cement(g, *f.geometry, {1.0, zetas[c], k});
    conn[c] = mean_connected_fraction(g.to_volume());
    std::printf("zeta=%g kappa=%.4g connected fraction %.4f\n", zetas[c], k, conn[c]);
  }
  EXPECT_GT(conn[0], conn[1]);
}
