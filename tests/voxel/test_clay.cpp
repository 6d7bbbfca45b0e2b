// Unit: clay amounts are exact bulk fractions, only pore voxels change, seeded runs repeat, lining
// avoids grain contacts and touches grain surfaces.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/voxel/clay.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"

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
