// Unit: clay amounts are exact bulk fractions, only pore voxels change, seeded runs repeat, lining
// avoids grain contacts and touches grain surfaces.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/voxel/clay.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "../voxel/synthetic_pack.hpp"

using namespace sedrock::voxel;

namespace {
std::vector<Sphere> two_touching() {
  return {{{0.2e-3, 0.25e-3, 0.25e-3}, 0.1e-3}, {{0.4e-3, 0.25e-3, 0.25e-3}, 0.1e-3}};
}
LabelGrid base_grid() {
  return rasterize_spheres(two_touching(), make_lattice(box_from_region({0, 0.6e-3, 0, 0.5e-3, 0, 0.5e-3}), 5e-6));
}
}  // namespace

TEST(ClayUnit, ExactAmountsOnlyInPoreAndSeeded) {
  const LabelGrid g0 = base_grid();
  const auto before = g0.to_volume();
  for (FlakeOrientation o : {FlakeOrientation::normal, FlakeOrientation::parallel}) {
    ClayParams p;
    p.lining_fraction = 0.005;
    p.filling_fraction = 0.01;
    p.flakes_per_aggregate = 4;
    p.lining_orientation = o;
    p.seed = 5;
    LabelGrid g = g0;
    const auto st = apply_clay(g, two_touching(), p);
    const auto after = g.to_volume();
    const double n = static_cast<double>(after.labels.size());
    EXPECT_EQ(st.lining_voxels, std::llround(0.005 * n));
    EXPECT_EQ(st.filling_voxels, std::llround(0.01 * n));
    EXPECT_NEAR(label_fraction(after, Label::clay), 0.015, 1.0 / n);  // two amounts, each rounded to a whole voxel
    for (std::size_t i = 0; i < after.labels.size(); ++i) {
      if (after.labels[i] != before.labels[i]) {
        ASSERT_EQ(before.labels[i], 0);
      }
    }
    LabelGrid again = g0;
    apply_clay(again, two_touching(), p);
    EXPECT_EQ(again.to_volume().labels, after.labels);
  }
}

TEST(ClayUnit, LiningAvoidsTheContact) {
  LabelGrid g = base_grid();
  ClayParams p;
  p.lining_fraction = 0.005;
  p.seed = 2;
  apply_clay(g, two_touching(), p);
  // Contact at x = 0.3 mm on the axis: no clay within 30 µm of it.
  const auto v = g.to_volume();
  const auto& lat = v.lattice;
  for (std::int64_t k = 0; k < lat.dims[2]; ++k)
    for (std::int64_t j = 0; j < lat.dims[1]; ++j)
      for (std::int64_t i = 0; i < lat.dims[0]; ++i) {
        if (v.at(i, j, k) != 3) continue;
        const double dx = lat.centre_m(0, i) - 0.3e-3, dy = lat.centre_m(1, j) - 0.25e-3, dz = lat.centre_m(2, k) - 0.25e-3;
        ASSERT_GT(dx * dx + dy * dy + dz * dz, 30e-6 * 30e-6);
      }
}

TEST(ClayUnit, BadParametersAndTooMuchClayRejected) {
  LabelGrid g = base_grid();
  ClayParams p;
  p.lining_fraction = std::nan("");
  EXPECT_THROW(apply_clay(g, two_touching(), p), InputError);
  p.lining_fraction = 0.96;  // more than the pore fraction (0.944)
  EXPECT_THROW(apply_clay(g, two_touching(), p), InputError);
  p.lining_fraction = 0.01;
  p.flake_length_m = -1;
  EXPECT_THROW(apply_clay(g, two_touching(), p), InputError);
}

// Orientation: flakes normal to the surface stand out into the pore (mean distance from the grain
// surface about half the 20 µm length); parallel flakes lie flat (about half their thickness plus
// half a voxel). We ask normal > 2 × parallel, a loose bound on a stochastic mean.
TEST(ClayUnit, NormalFlakesStandOutParallelFlakesLieFlat) {
  const auto spheres = two_touching();
  double mean_gap[2];
  int c = 0;
  for (FlakeOrientation o : {FlakeOrientation::normal, FlakeOrientation::parallel}) {
    LabelGrid g = base_grid();
    ClayParams p;
    p.lining_fraction = 0.003;
    p.lining_orientation = o;
    p.seed = 9;
    apply_clay(g, spheres, p);
    const auto v = g.to_volume();
    const auto& lat = v.lattice;
    double sum = 0;
    std::int64_t n = 0;
    for (std::int64_t k = 0; k < lat.dims[2]; ++k)
      for (std::int64_t j = 0; j < lat.dims[1]; ++j)
        for (std::int64_t i = 0; i < lat.dims[0]; ++i) {
          if (v.at(i, j, k) != 3) continue;
          double gap = 1;
          for (const auto& s : spheres) {
            const double dx = lat.centre_m(0, i) - s.centre_m[0], dy = lat.centre_m(1, j) - s.centre_m[1],
                         dz = lat.centre_m(2, k) - s.centre_m[2];
            gap = std::min(gap, std::sqrt(dx * dx + dy * dy + dz * dz) - s.radius_m);
          }
          sum += gap;
          ++n;
        }
    mean_gap[c++] = sum / static_cast<double>(n);
  }
  std::printf("mean distance from the surface: normal %.2f um, parallel %.2f um\n", mean_gap[0] * 1e6,
              mean_gap[1] * 1e6);
  EXPECT_GT(mean_gap[0], 2 * mean_gap[1]);
  // About half the 20 µm flake (11.4 µm measured, docs/voxel.md). 10 µm is the continuum mean of
  // s0 over [0, 20 µm]; the lattice (h = 5 µm) adds offsets of order h/2: the base is the first
  // pore voxel outward (0 to ~h past the surface) and ~4 voxel rows sample the flake's length. This
  // puts the mean 1.4 µm high; ±4 µm ≈ 0.8 h allows for such offsets. Scatter is negligible: 3,600
  // clay voxels in ~330 flakes give an SE ≈ 0.1 µm. The lower edge, 6 µm, stays above the parallel
  // flakes' 3.6 µm.
  EXPECT_NEAR(mean_gap[0], 10e-6, 4e-6);
}

// Tiles (issue 22): the clay of an image computed tile by tile, each tile's window rebuilt for
// every pass, equals the clay of the whole image to the voxel, with the same counts. The tiles cut
// through grains and pores, and the interior tiles' windows are cut on every side, so a halo too
// small, a stream that depended on the order of the tiles, or a cut chosen per tile would differ.
TEST(ClayUnit, TilesGiveTheWholeImagesClay) {
  const auto pack = sedrock::voxel::testing::make_compressed_pack(500, 20e-6, 30e-6, 0.714, 4, 0.05e-3);
  const double side = pack.side_m;
  const VoxelLattice whole = make_lattice(box_from_region({0, side, 0, side, 0, side}), 4e-6);
  for (FlakeOrientation o : {FlakeOrientation::normal, FlakeOrientation::parallel}) {
    ClayParams p;
    p.lining_fraction = 0.02;
    p.filling_fraction = 0.01;
    p.flake_length_m = 10e-6;
    p.flake_width_m = 5e-6;
    p.flake_thickness_m = 1e-6;
    p.flakes_per_aggregate = 3;
    p.aggregate_radius_m = 6e-6;
    p.lining_orientation = o;
    p.seed = 17;
    LabelGrid g = rasterize_spheres(pack.spheres, whole);
    const ClayStats ref_stats = apply_clay(g, pack.spheres, p);
    const LabelVolume ref = g.to_volume();

    const ClayModel model(whole, pack.spheres, p);
    TilePlan plan;
    plan.tile_dims = {32, 32, 48};
    for (int a = 0; a < 3; ++a) plan.counts[a] = (whole.dims[a] + plan.tile_dims[a] - 1) / plan.tile_dims[a];
    ASSERT_GE(plan.tiles(), 18);
    ASSERT_LT(2 * model.halo_voxels() + 32, whole.dims[0]) << "the windows must not all be the whole image";
    LabelVolume got;
    got.lattice = whole;
    got.labels.assign(ref.labels.size(), 255);
    std::int64_t windows = 0;
    const ClayStats st = apply_clay_by_tiles(
        model, plan,
        [&](std::int64_t, const IndexBox& box, bool) {
          ++windows;
          return rasterize_spheres(pack.spheres, box_lattice(whole, box)).to_volume();
        },
        [&](std::int64_t, const LabelVolume& tile) {
          const IndexBox b = index_box(tile.lattice);
          for (std::int64_t k = b.lo[2]; k < b.hi[2]; ++k)
            for (std::int64_t j = b.lo[1]; j < b.hi[1]; ++j)
              for (std::int64_t i = b.lo[0]; i < b.hi[0]; ++i) got.labels[ref.index(i, j, k)] = tile.labels[b.local(i, j, k)];
        },
        [](const char*, std::int64_t) {});
    EXPECT_GE(windows, 5 * plan.tiles());  // two passes for each cut, and the last
    std::int64_t differ = 0, clay = 0;
    for (std::size_t i = 0; i < ref.labels.size(); ++i) {
      differ += got.labels[i] != ref.labels[i];
      clay += ref.labels[i] == 3;
    }
    EXPECT_EQ(differ, 0) << "voxels whose label differs";
    EXPECT_EQ(clay, st.lining_voxels + st.filling_voxels);
    EXPECT_EQ(st.lining_voxels, ref_stats.lining_voxels);
    EXPECT_EQ(st.filling_voxels, ref_stats.filling_voxels);
    EXPECT_EQ(st.flakes, ref_stats.flakes);
    EXPECT_EQ(st.lining_voxels, std::llround(0.02 * static_cast<double>(whole.count())));
  }
}

// The search for the cut: flakes that can never add the amount are an InputError, not an endless
// search. One grain of R = 50 µm in a 0.3 mm cube: its 20 µm flakes reach a shell of about
// 4πR²·25 µm ≈ 0.03 of the cube, and 20% lining is asked (the pore space has room for it).
TEST(ClayUnit, LiningBeyondTheFlakesReachIsAnError) {
  const std::vector<Sphere> one{{{0.15e-3, 0.15e-3, 0.15e-3}, 0.05e-3}};
  LabelGrid g = rasterize_spheres(one, make_lattice(box_from_region({0, 0.3e-3, 0, 0.3e-3, 0, 0.3e-3}), 5e-6));
  ClayParams p;
  p.lining_fraction = 0.2;
  try {
    apply_clay(g, one, p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("could not place the pore lining"), std::string::npos) << e.what();
  }
}
