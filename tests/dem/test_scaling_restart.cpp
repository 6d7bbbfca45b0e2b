// Verification: the dimensionless solver (Eq. 12-15) and the SI solver give the same trajectory;
// a run resumed from a checkpoint is bitwise identical to the uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/sedimentation.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

namespace {
SystemConfig settle_config(bool dimensionless, int threads) {
  SystemConfig c;
  c.material.density_kg_m3 = 2650;
  c.material.kn_N_m = 100;
  c.material.kt_N_m = 66;
  c.material.gamma_n_per_s = 5.784e4;
  c.material.alpha_per_s = 50;
  c.dt_s = 1e-6;
  c.dimensionless = dimensionless;
  c.threads = threads;
  return c;
}

System small_sediment(bool dimensionless, int threads) {
  SedimentSetup st;
  st.n_grains = 300;
  st.box.hi = {1.2e-3, 1.2e-3, 1.5e-3};
  st.seed = 9;
  Pack placed;
  return make_sediment_system(st, settle_config(dimensionless, threads), placed);
}
}  // namespace

// Tolerance 1e-9 relative to R: the two runs differ only by rounding in the unit conversions,
// which chaotic collisions amplify; 3000 steps keep that far below any physical difference.
TEST(Verification, DimensionlessEqualsSI) {
  System a = small_sediment(true, 1), b = small_sediment(false, 1);
  EXPECT_GT(a.gravity_number(), 0.0);
  EXPECT_NEAR(b.scales().length_m, 1.0, 0.0);  // exact: the SI solver's length unit is 1 m
  a.run(3000);
  b.run(3000);
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int j = b.index_of_id(a.id(int(i)));
    worst = std::max(worst, (a.position_m(int(i)) - b.position_m(j)).norm());
  }
  EXPECT_LT(worst, 1e-9 * 1.3e-4);
  EXPECT_GT(a.stats().contacts + a.stats().wall_contacts, 0);
}

TEST(Verification, RestartIsBitwiseIdentical) {
  for (int threads : {1, 2}) {
    System a = small_sediment(true, threads);
    a.run(4000);
    System b = small_sediment(true, threads);
    b.run(2000);
    const std::string path = ::testing::TempDir() + "/ck" + std::to_string(threads) + ".bin";
    b.save_checkpoint(path);
    System c = System::load_checkpoint(path);
    c.run(2000);
    ASSERT_EQ(a.size(), c.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.position_m(int(i)), c.position_m(int(i))) << "threads " << threads << " grain " << i;
      ASSERT_EQ(a.velocity_m_s(int(i)), c.velocity_m_s(int(i)));
    }
    EXPECT_EQ(c.step_count(), 4000);
  }
}

TEST(Verification, CheckpointCarriesTheSpinDragSwitch) {
  // Format 5: a run without the drag on the spin resumes without it (the LAMMPS comparison job).
  SedimentSetup st;
  st.n_grains = 100;
  st.box.hi = {1.2e-3, 1.2e-3, 1.5e-3};
  Pack placed;
  SystemConfig cfg = settle_config(true, 1);
  cfg.material.spin_drag = false;
  System a = make_sediment_system(st, cfg, placed);
  a.run(500);
  const std::string path = ::testing::TempDir() + "/ck_spin.bin";
  a.save_checkpoint(path);
  EXPECT_FALSE(System::load_checkpoint(path).config().material.spin_drag);
  cfg.material.spin_drag = true;
  System b = make_sediment_system(st, cfg, placed);
  b.run(1);
  b.save_checkpoint(path);
  EXPECT_TRUE(System::load_checkpoint(path).config().material.spin_drag);
}

TEST(Verification, CheckpointRejectsGarbage) {
  const std::string path = ::testing::TempDir() + "/garbage.bin";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fputs("SDRKCKP1\x01\x00\x00\x00 short", f);
    std::fclose(f);
  }
  EXPECT_THROW(System::load_checkpoint(path), std::runtime_error);
}
