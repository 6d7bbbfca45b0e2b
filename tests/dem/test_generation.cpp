// Unit tests: size distributions and random placement.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/dem/placement.hpp"
#include "sedrock/dem/size_distribution.hpp"

using namespace sedrock::dem;

TEST(SizeDistribution, UniformWithinBoundsAndMean) {
  SizeDistribution d;
  Random rng(3);
  const auto r = d.sample(rng, 20000);
  double s = 0;
  for (double v : r) {
    ASSERT_GE(v, d.r_min_m);
    ASSERT_LE(v, d.r_max_m);
    s += v;
  }
  EXPECT_NEAR(s / r.size(), 0.1e-3, 0.002e-3);  // 5 sigma of the sample mean
}

TEST(SizeDistribution, ValidationNamesField) {
  SizeDistribution d;
  d.r_min_m = 0.2e-3;
  try {
    d.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r_min_m > r_max_m"), std::string::npos);
  }
  d.r_min_m = -1;
  EXPECT_THROW(d.validate(), InputError);
}

TEST(SizeDistribution, TruncatedNormalLogNormalAndTable) {
  Random rng(5);
  SizeDistribution n;
  n.law = SizeLaw::Normal;
  n.mean_m = 0.1e-3;
  n.stddev_m = 0.01e-3;
  n.validate();
  SizeDistribution ln;
  ln.law = SizeLaw::LogNormal;
  ln.median_m = 0.1e-3;
  ln.sigma_ln = 0.2;
  ln.validate();
  SizeDistribution t;
  t.law = SizeLaw::Table;
  t.table_radius_m = {0.07e-3, 0.1e-3, 0.13e-3};
  t.table_cdf = {0, 0.5, 1};
  t.validate();
  const auto qs = radius_quantiles(t.sample(rng, 20000), {0.5});
  // Table {0, 0.5, 1} is uniform on [0.07, 0.13] mm: 0.002 mm is ~9 standard errors of a 20,000-draw median.
  EXPECT_NEAR(qs[0], 0.1e-3, 0.002e-3);
  const auto qn = radius_quantiles(n.sample(rng, 20000), {0.5});
  EXPECT_NEAR(qn[0], 0.1e-3, 0.001e-3);  // truncation at ±3σ is symmetric; ~11 standard errors of the median
  const auto ql = radius_quantiles(ln.sample(rng, 20000), {0.5});
  // The asymmetric truncation moves the median to ≈0.0986 mm; the rest is ~4 standard errors (1.5e-4 mm).
  EXPECT_NEAR(ql[0], 0.1e-3, 0.002e-3);
  // Mass-basis table puts more grains at small radii than the number basis.
  t.table_basis = CurveBasis::Mass;
  const auto qm = radius_quantiles(t.sample(rng, 20000), {0.5});
  EXPECT_LT(qm[0], 0.098e-3);  // direction only: bins weighted by 1/<R³> put the median at ≈0.091 mm
}

TEST(Placement, NoOverlapsInsideBox) {
  Random rng(7);
  SizeDistribution d;
  Box b;
  b.hi = {1e-3, 1e-3, 1e-3};
  const auto r = d.sample(rng, 100);
  const Pack p = place_random(r, b, rng, PlacementOptions{});
  EXPECT_EQ(overlap_stats(p).contacts, 0);
  for (const auto& g : p.grains) {
    EXPECT_GE(g.x - g.r, 0.0);
    EXPECT_LE(g.z + g.r, p.box.hi[2]);
  }
  EXPECT_LE(solid_fraction(r, p.box, 3), 0.25 + 1e-12);  // the box grew to the default cap 0.25; 1e-12: round-off
}

TEST(Placement, MoreThanFitIsAnError) {
  Random rng(7);
  SizeDistribution d;
  Box b;
  b.hi = {1e-3, 1e-3, 1e-3};
  PlacementOptions o;
  o.grow_height = false;
  o.max_solid_fraction = 0.5;
  const auto r = d.sample(rng, 600);  // ~46% solid in 1 mm³: RSA cannot get there
  try {
    place_random(r, b, rng, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more grains than fit"), std::string::npos);
  }
}
