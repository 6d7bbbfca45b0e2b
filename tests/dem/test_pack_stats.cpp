// Unit tests: lens volumes, overlap statistics, the vertical shift mapping.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/compaction.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"

using namespace sedrock::dem;

TEST(PackStats, LensVolumeLimits) {
  EXPECT_DOUBLE_EQ(lens_volume(1, 1, 2.5), 0.0);
  // Closed forms of the lens and its section: 1e-12 is round-off.
  EXPECT_NEAR(lens_volume(1, 1, 0.0), 4.0 / 3.0 * M_PI, 1e-12);
  // Two unit spheres at distance 1: each cap has height 1/2, V = 2 * pi h^2 (3r - h)/3.
  EXPECT_NEAR(lens_volume(1, 1, 1.0), 2 * M_PI * 0.25 * 2.5 / 3.0, 1e-12);
  EXPECT_NEAR(lens_area(1, 1, 0.0), M_PI, 1e-12);
  EXPECT_NEAR(lens_area(1, 1, 2.0), 0.0, 1e-12);
}

TEST(PackStats, CoordinationOfAChain) {
  Pack p;
  for (int i = 0; i < 5; ++i) p.grains.push_back({i, 1.9 * i, 0, 0, 1.0});
  const auto s = overlap_stats(p);
  EXPECT_EQ(s.contacts, 4);
  // 8 contact ends over 5 grains, overlap 2 − 1.9: exact up to round-off.
  EXPECT_NEAR(s.coordination, 1.6, 1e-12);
  EXPECT_NEAR(s.max_overlap_m, 0.1, 1e-12);
}

TEST(PackStats, VerticalShiftScalesEveryCentreByOneMinusTheReduction) {
  Pack p;
  p.box.hi = {10, 10, 10};
  for (int i = 0; i < 5; ++i) p.grains.push_back({i, 5, 5, 1.0 + 2.0 * i, 1.0});
  const Pack q = vertical_shift(p, 0.2);
  // z' = z0 + (1 - 0.2)(z - z0) for every centre (z0 = 0): exact up to one multiplication's round-off.
  for (std::size_t i = 0; i < p.grains.size(); ++i) EXPECT_NEAR(q.grains[i].z, 0.8 * p.grains[i].z, 1e-12);
  EXPECT_NEAR(q.box.hi[2], 0.8 * pack_top(p), 1e-12);  // the box top scales with the heights
  EXPECT_GT(overlap_stats(q).lens_volume_m3, 0.0);
}

// The bulk surface of a pack: a simple cubic lattice of touching spheres 10 layers high, with a
// few loose grains lying on top. The highest grain sets pack_top; the half-density surface stays
// at the lattice's top (solid fraction π/6 inside, falling to zero over the last half diameter).
TEST(PackStats, HalfDensitySurfaceIgnoresTheLooseSkin) {
  Pack p;
  const double r = 1.0;
  p.box.hi = {20, 20, 40};
  long id = 0;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) p.grains.push_back({id++, r + 2 * r * i, r + 2 * r * j, r + 2 * r * k, r});
  for (int i = 0; i < 3; ++i) p.grains.push_back({id++, 3.0 + 6 * i, 7.0, 21.0 + 2 * r * i, r});  // loose, up to z = 26
  EXPECT_NEAR(pack_top(p), 26.0, 1e-12);
  const double surf = pack_top_half_density(p, 0.1);
  // The lattice's profile oscillates (π/4 at a layer's centre plane, 0 where layers touch); half
  // its median is crossed in the upper half of the top layer (z in 19..20), far below the loose
  // grains' 26 — the bound is the top layer's half thickness, not a fitted tolerance.
  EXPECT_GT(surf, 19.5);
  EXPECT_LT(surf, 20.0);
  // One slab in closed form: [0.5, 0.6) cuts the first layer (centres at z = 1), one sphere per
  // 2 x 2 cell: f = π ∫(1 - t²)dt / (4 · 0.1) over t in [-0.5, -0.4]; 1e-9 is round-off.
  auto F = [](double t) { return t - t * t * t / 3; };
  const auto prof = solid_fraction_profile_z(p, 0.1);
  EXPECT_NEAR(prof[5], M_PI * (F(-0.4) - F(-0.5)) / (4 * 0.1), 1e-9);
  EXPECT_THROW(pack_top_half_density(p, 0.0), InputError);
}

TEST(PackStats, PeriodicImagesCoverFacesAndCorners) {
  Pack p;
  p.has_box = true;
  p.box.hi = {1, 1, 1};
  p.periodic = {true, true, false};
  p.grains = {{0, 0.05, 0.05, 0.5, 0.1},   // near the x = 0 and y = 0 faces: 3 images
              {1, 0.5, 0.95, 0.5, 0.1},    // near y = 1: 1 image
              {2, 0.5, 0.5, 0.05, 0.1}};   // near z = 0, which is not periodic: none
  std::vector<int> orig;
  const Pack q = with_periodic_images(p, &orig);
  ASSERT_EQ(q.grains.size(), 3u + 3u + 1u);
  ASSERT_EQ(orig.size(), q.grains.size());
  int of0 = 0;
  for (std::size_t k = 3; k < q.grains.size(); ++k) of0 += orig[k] == 0;
  EXPECT_EQ(of0, 3);
  bool corner = false;  // the image one period across both faces
  for (const auto& g : q.grains) corner = corner || (std::abs(g.x - 1.05) < 1e-12 && std::abs(g.y - 1.05) < 1e-12);
  EXPECT_TRUE(corner);
  p.periodic = {false, false, false};
  EXPECT_EQ(with_periodic_images(p).grains.size(), 3u);
}

TEST(PackStats, APairAcrossThePeriodicFaceCountsOnce) {
  // Two grains of radius 0.1 at x = 0.02 and x = 0.9 in a period of 1: 0.12 apart through the
  // face, an overlap of 0.08, exactly as the same pair moved inside the box.
  Pack across, inside;
  for (Pack* p : {&across, &inside}) {
    p->has_box = true;
    p->box.hi = {1, 1, 1};
    p->periodic = {true, false, false};
  }
  across.grains = {{0, 0.02, 0.5, 0.5, 0.1}, {1, 0.9, 0.5, 0.5, 0.1}};
  inside.grains = {{0, 0.52, 0.5, 0.5, 0.1}, {1, 0.4, 0.5, 0.5, 0.1}};
  const auto a = overlap_stats(across), b = overlap_stats(inside);
  EXPECT_EQ(a.contacts, 1);
  EXPECT_NEAR(a.max_overlap_m, 0.08, 1e-12);  // round-off of the shifted coordinates
  EXPECT_NEAR(a.lens_volume_m3, b.lens_volume_m3, 1e-15);
  EXPECT_DOUBLE_EQ(a.grain_volume_m3, b.grain_volume_m3);  // the images add no volume
  EXPECT_DOUBLE_EQ(a.coordination, 1.0);
}
