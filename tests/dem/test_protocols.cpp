// Verification of the protocols at a tiny scale: grains dropped one by one settle inside the box;
// compaction along several axes reaches the requested bulk volume reduction; placement errors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "sedrock/dem/compaction.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/dem/sedimentation.hpp"

using namespace sedrock::dem;

namespace {
SystemConfig soft() {
  SystemConfig c;
  c.material.kn_N_m = 100;
  c.material.kt_N_m = 66;
  c.material.gamma_n_per_s = 5.784e4;
  c.material.alpha_per_s = 10;
  c.dt_s = 1e-6;
  return c;
}

/// A small pack settled under gravity, its box top at the top grain.
Pack settled_pack(long grains, double height_m, std::uint64_t seed) {
  SedimentSetup st;
  st.n_grains = grains;
  st.box.hi = {1.2e-3, 1.2e-3, height_m};
  st.seed = seed;
  Pack placed;
  System sed = make_sediment_system(st, soft(), placed);
  settle(sed, SettleOptions{});
  Pack pack = sed.to_pack(st.box);
  pack.box.hi[2] = pack_top(pack);
  return pack;
}
}  // namespace

TEST(Protocols, DroppedGrainsSettleInTheBox) {
  SedimentSetup st;
  st.n_grains = 150;
  st.box.hi = {1e-3, 1e-3, 3e-3};
  st.seed = 4;
  System sys = drop_grains(st, soft(), DropOptions{});
  ASSERT_EQ(sys.size(), 150u);
  SettleOptions so;
  const auto res = settle(sys, so);
  EXPECT_TRUE(res.converged);
  const Pack p = sys.to_pack(st.box);
  for (const auto& g : p.grains) {
    EXPECT_GT(g.z, 0.0);
    EXPECT_LT(g.z, 1.5e-3);  // deposited: 150 grains fill ~0.7 mm of a 1 x 1 mm footprint
    EXPECT_GT(g.x, 0.0);
    EXPECT_LT(g.x, 1e-3);
  }
  EXPECT_LT(overlap_stats(p).max_overlap_m, 0.01 * 0.07e-3);  // softened Kn must keep overlaps < 1% of Rmin (docs/physics-choices.md)
}

TEST(Protocols, CompactionAlongTwoAxesReachesReduction) {
  const Pack pack = settled_pack(300, 2.5e-3, 5);
  CompactionPlan plan;
  plan.axes = {true, true, false};
  plan.target_reduction = 0.1;
  plan.strain_rate_per_s = 5;
  CompactionGeometry geom;
  System sys = make_compaction_system(pack, plan, soft(), CompactionWallFriction{}, geom);
  const auto res = compact(sys, plan, geom);
  // Stops at the first step past the target; one step is ~1e-5 (5/s × 1e-6 s on two axes): 2e-4 is loose.
  EXPECT_NEAR(res.reduction, 0.1, 2e-4);
  EXPECT_GT(res.wall_stress_pa, 0.0);
  EXPECT_LT(res.final_box.hi[0], pack.box.hi[0]);
  EXPECT_LT(res.final_box.hi[1], pack.box.hi[1]);
  EXPECT_EQ(res.final_box.hi[2], pack.box.hi[2]);
}

// The three H0 rules on one settled pack: the half-density surface and the seated height lie below
// the top grain, the platen starts at the top grain in every case, and each run reaches its
// reduction measured from its own H0.
TEST(Protocols, CompactionH0RulesMeasureFromTheirOwnHeight) {
  const Pack pack = settled_pack(400, 3e-3, 6);
  const double top = pack_top(pack);
  std::array<double, 3> h0{};
  int k = 0;
  for (H0Rule rule : {H0Rule::Top, H0Rule::HalfDensity, H0Rule::Seated}) {
    CompactionPlan plan;
    plan.target_reduction = 0.05;
    plan.strain_rate_per_s = 5;
    plan.h0_rule = rule;
    CompactionGeometry geom;
    System sys = make_compaction_system(pack, plan, soft(), CompactionWallFriction{}, geom);
    EXPECT_NEAR(geom.box.hi[2], top, 1e-15);  // the platen starts at the top grain
    const auto res = compact(sys, plan, geom);
    EXPECT_TRUE(res.reached_target);
    // The platen ends at (1 - reduction) H0, past it by at most one step's travel (rate H0 dt).
    const double one_step = plan.strain_rate_per_s * top * soft().dt_s;
    EXPECT_LE(res.final_box.hi[2], (1 - 0.05) * res.h0_m + 1e-15);
    EXPECT_GT(res.final_box.hi[2], (1 - 0.05) * res.h0_m - one_step);
    h0[std::size_t(k++)] = res.h0_m;
    if (rule == H0Rule::Seated) EXPECT_GT(res.seated_step, 0);
    else EXPECT_EQ(res.seated_step, -1);
  }
  EXPECT_NEAR(h0[0], top, 1e-15);
  EXPECT_LT(h0[1], top - 0.05e-3);  // the loose skin: at least half a small grain's radius
  EXPECT_LT(h0[2], top);
  // Seated needs gravity.
  SystemConfig weightless = soft();
  weightless.gravity_m_s2 = Vec3::Zero();
  CompactionPlan seated;
  seated.h0_rule = H0Rule::Seated;
  CompactionGeometry g;
  EXPECT_THROW(make_compaction_system(pack, seated, weightless, CompactionWallFriction{}, g), InputError);
  EXPECT_THROW(parse_h0_rule("bottom"), InputError);
}

TEST(Protocols, SedimentSetupRejectsImpossibleRequests) {
  SedimentSetup st;
  st.n_grains = 100000;
  st.box.hi = {1e-3, 1e-3, 1e-3};
  Pack placed;
  try {
    make_sediment_system(st, soft(), placed);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more grains than fit"), std::string::npos);
  }
  st.n_grains = 10;
  st.sizes.r_min_m = 0.2e-3;
  EXPECT_THROW(make_sediment_system(st, soft(), placed), InputError);
}
