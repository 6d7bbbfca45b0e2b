// Unit tests of stages/src/pack_measures: the voxel porosity of a periodic pack sees the grains
// across its faces, and the golden layer spans a periodic axis.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/dem/random.hpp"

using namespace sedrock;

namespace {
// Grains scattered over a 1 x 1 x 0.5 mm box, periodic in x and y (centres anywhere in it).
dem::Pack scattered(double shift_x_m) {
  dem::Pack p;
  p.has_box = true;
  p.box.hi = {1e-3, 1e-3, 0.5e-3};
  p.periodic = {true, true, false};
  dem::Random rng(7);
  for (int i = 0; i < 300; ++i) {
    double x = rng.uniform(0, 1e-3) + shift_x_m;
    x -= 1e-3 * std::floor(x / 1e-3);  // wrapped back into the period
    p.grains.push_back({i, x, rng.uniform(0, 1e-3), rng.uniform(0.1e-3, 0.4e-3), rng.uniform(40e-6, 70e-6)});
  }
  return p;
}
}  // namespace

TEST(PackMeasures, PeriodicPorosityIsTheSameAfterAWrappedShift) {
  // The whole period's porosity does not depend on where the period starts. Without the images a
  // shift moves grains across the faces and loses their overhang: the difference below would be
  // of the order of the straddling grains' share (a few percent).
  const app::Region whole{0, 1e-3, 0, 1e-3, 0.1e-3, 0.4e-3};
  const double a = app::voxel_porosity(scattered(0), whole, 10e-6);
  const double b = app::voxel_porosity(scattered(0.37e-3), whole, 10e-6);
  // Voxel centres sample the shifted grains at other offsets: about 1/sqrt(voxels) of noise.
  EXPECT_NEAR(a, b, 2e-3);
  dem::Pack cut = scattered(0.37e-3);
  cut.periodic = {false, false, false};
  EXPECT_GT(app::voxel_porosity(cut, whole, 10e-6) - b, 0.01);  // the overhangs lost
}

TEST(PackMeasures, TheLayerSpansAPeriodicAxis) {
  dem::Box b;
  b.hi = {3e-3, 3e-3, 6e-3};
  const auto walled = app::paper_layer(b), periodic = app::paper_layer(b, {true, true, false});
  EXPECT_DOUBLE_EQ(walled[0], 0.5e-3);
  EXPECT_DOUBLE_EQ(periodic[0], 0.0);
  EXPECT_DOUBLE_EQ(periodic[3], 3e-3);
  EXPECT_DOUBLE_EQ(periodic[4], walled[4]);
}
