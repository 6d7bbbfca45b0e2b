// Golden: periodic lateral boundaries at the CI scale (5,000 grains, footprint 2.99 mm, the
// paper's 6 mm box height). Without side walls the CI-scale pack has no wall zones, so its layer
// should match the full-scale walled pack's interior; under the platen it shows what the walls do
// to the compaction (docs/depositional-results.md, "Periodic sides").
#include <gtest/gtest.h>

#include <cmath>

#include "golden_util.hpp"

namespace {
const std::string kSed = SEDROCK_SEDIMENT_EXE;
const std::string kCompact = SEDROCK_COMPACT_EXE;
const std::string kCfg = SEDROCK_CONFIG_DIR;

// Mean porosity of the profile bins with centres in [z0, z1] (m).
double profile_mean(const nlohmann::json& s, double z0, double z1) {
  double sum = 0;
  int n = 0;
  for (const auto& b : s["porosity_profile_z"]) {
    const double z = b[0].get<double>();
    if (z >= z0 && z <= z1) {
      sum += b[1].get<double>();
      ++n;
    }
  }
  return n ? sum / n : NAN;
}
}  // namespace

TEST(GoldenPeriodic, SedimentLayerMatchesTheFullScaleWalledPackAndCompactsEvenly) {
  double sum = 0;
  for (const char* seed : {"1", "2"}) {
    const std::string out = golden::run_dir(std::string("periodic") + seed);
    ASSERT_EQ(golden::run(kSed + " --config " + kCfg + "/paper/fig4-sedimentation.toml --grains 5000 --threads 1 --seed " +
                          seed + " --periodic-sides --out " + out), 0);
    const auto s = golden::read_summary(out);
    EXPECT_TRUE(s["converged"].get<bool>());
    EXPECT_TRUE(s["periodic_sides"].get<bool>());
    // The layer spans the whole period (no wall to keep 0.5 mm from).
    EXPECT_DOUBLE_EQ(s["layer_m"][0].get<double>(), 0.0);
    sum += s["porosity_layer"].get<double>();
  }
  // The contract: within 0.5 points of the full-scale walled pack's layer, 0.406
  // (14,000 grains, seed 1, one thread; docs/depositional-results.md). The CI-scale walled packs
  // are 1-1.5 points looser than that: their 0.5 mm wall zones reach into the layer.
  EXPECT_NEAR(sum / 2, 0.406, 0.005);

  // Compaction of the periodic pack (seed 1): no side walls, so no Janssen arching: the
  // compacted porosity is even in height, where the walled pack's rises by ~8 points from the
  // platen down to the floor. Compared: the lower and upper thirds of the compacted pack.
  const std::string pack = golden::run_dir("periodic1") + "/pack.csv";
  const std::string wall = golden::run_dir("periodic_wall"), shift = golden::run_dir("periodic_shift");
  ASSERT_EQ(golden::run(kCompact + " --pack " + pack + " --config " + kCfg + "/paper/fig5-compaction.toml --threads 1 --out " + wall), 0);
  ASSERT_EQ(golden::run(kCompact + " --pack " + pack + " --config " + kCfg + "/paper/fig5-compaction.toml --threads 1 --method shift --out " + shift), 0);
  const auto w = golden::read_summary(wall), sh = golden::read_summary(shift);
  EXPECT_NEAR(w["bulk_volume_reduction"].get<double>(), 0.188, 1e-3);
  const double h = w["h0_m"].get<double>() * (1 - 0.188);
  const double lower = profile_mean(w, 0.3e-3, h / 3), upper = profile_mean(w, 2 * h / 3, h - 0.3e-3);
  // Bins of 0.2 mm over a 3 mm footprint scatter by about +-0.5 points; 2 points is 4 of those.
  EXPECT_NEAR(lower, upper, 0.02);
  // The grains of the layer see the nominal strain within a point (no wall takes up the load).
  EXPECT_NEAR(w["tracked_strain_layer"].get<double>(), 0.188, 0.01);
  // The paper's ordering holds without walls too: rearrangement packs closer than the shift.
  EXPECT_LT(w["porosity_layer"].get<double>(), sh["porosity_layer"].get<double>());
  EXPECT_LT(w["porosity_region"].get<double>(), sh["porosity_region"].get<double>());
}
