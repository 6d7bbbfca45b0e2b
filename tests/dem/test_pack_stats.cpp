// Unit tests: lens volumes, overlap statistics, the vertical shift mapping.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/compaction.hpp"
#include "sedrock/dem/pack_stats.hpp"

using namespace sedrock::dem;

TEST(PackStats, LensVolumeLimits) {
  EXPECT_DOUBLE_EQ(lens_volume(1, 1, 2.5), 0.0);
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
  EXPECT_NEAR(s.coordination, 1.6, 1e-12);
  EXPECT_NEAR(s.max_overlap_m, 0.1, 1e-12);
}

TEST(PackStats, VerticalShiftHitsTargetHeight) {
  Pack p;
  p.box.hi = {10, 10, 10};
  for (int i = 0; i < 5; ++i) p.grains.push_back({i, 5, 5, 1.0 + 2.0 * i, 1.0});
  const Pack q = vertical_shift(p, 0.2);
  EXPECT_NEAR(pack_top(q), 0.8 * 10.0, 1e-9);
  EXPECT_GT(overlap_stats(q).lens_volume_m3, 0.0);
}
