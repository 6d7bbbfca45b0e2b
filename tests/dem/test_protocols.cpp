// Verification of the protocols at a tiny scale: grains dropped one by one settle inside the box;
// compaction along several axes reaches the requested bulk volume reduction; placement errors.
#include <gtest/gtest.h>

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
  EXPECT_LT(overlap_stats(p).max_overlap_m, 0.01 * 0.07e-3);
}

TEST(Protocols, CompactionAlongTwoAxesReachesReduction) {
  SedimentSetup st;
  st.n_grains = 300;
  st.box.hi = {1.2e-3, 1.2e-3, 2.5e-3};
  st.seed = 5;
  Pack placed;
  System sed = make_sediment_system(st, soft(), placed);
  settle(sed, SettleOptions{});
  Pack pack = sed.to_pack(st.box);
  pack.box.hi[2] = pack_top(pack);
  CompactionPlan plan;
  plan.axes = {true, true, false};
  plan.target_reduction = 0.1;
  plan.strain_rate_per_s = 5;
  CompactionGeometry geom;
  System sys = make_compaction_system(pack, plan, soft(), -1, geom);
  const auto res = compact(sys, plan, geom);
  EXPECT_NEAR(res.reduction, 0.1, 2e-4);
  EXPECT_GT(res.wall_stress_pa, 0.0);
  EXPECT_LT(res.final_box.hi[0], pack.box.hi[0]);
  EXPECT_LT(res.final_box.hi[1], pack.box.hi[1]);
  EXPECT_EQ(res.final_box.hi[2], pack.box.hi[2]);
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
