// Golden: compaction of the CI-scale polydisperse pack (left by the sedimentation suite) by 18.8%
// bulk volume reduction (top wall only) and the proportional vertical shift from the same pack,
// then Eq. 16 cement on the result (the chain of Figs. 4, 5, 9, 10).
#include <gtest/gtest.h>

#include "golden_util.hpp"

namespace {
const std::string kCompact = SEDROCK_COMPACT_EXE;
const std::string kDiagenesis = SEDROCK_DIAGENESIS_EXE;
const std::string kCfg = SEDROCK_CONFIG_DIR;
}  // namespace

TEST(GoldenCompaction, WallCompactionAndVerticalShift) {
  const std::string pack = golden::run_dir("poly") + "/pack.csv";
  const std::string wall = golden::run_dir("wall"), shift = golden::run_dir("shift");
  ASSERT_EQ(golden::run(kCompact + " --pack " + pack + " --config " + kCfg + "/paper/fig5-compaction.toml --threads 1 --out " + wall), 0);
  ASSERT_EQ(golden::run(kCompact + " --pack " + pack + " --config " + kCfg + "/paper/fig5-compaction.toml --threads 1 --method shift --out " + shift), 0);
  const auto w = golden::read_summary(wall), s = golden::read_summary(shift);
  // Stops at the first step past 0.188 (~2e-6 a step at 2/s, dt 1e-6): 1e-3 is loose.
  EXPECT_NEAR(w["bulk_volume_reduction"].get<double>(), 0.188, 1e-3);
  // Paper (Fig. 5): 28.7% in the central region. Tolerance +-2.5 points.
  EXPECT_NEAR(w["porosity_layer"].get<double>(), 0.287, 0.025);
  // The paper: the vertical shift gives 30.6% against 28.7%: without rearrangement it loses more
  // volume to interpenetration, and the whole pack keeps more pore space.
  EXPECT_GT(s["overlap_volume_fraction"].get<double>(), w["overlap_volume_fraction"].get<double>());
  EXPECT_GT(s["porosity_whole"].get<double>(), w["porosity_whole"].get<double>());
  // Quasi-static: inertial number well below 1e-3.
  EXPECT_LT(w["inertial_number"].get<double>(), 1e-3);

  // The chain goes on: Eq. 16 cement on this DEM-compacted pack, in the same layer.
  std::string layer;
  for (const auto& v : w["layer_m"]) layer += (layer.empty() ? "" : ",") + std::to_string(v.get<double>());
  const std::string cem = golden::run_dir("cement"), cem0 = golden::run_dir("cement_zeta0");
  ASSERT_EQ(golden::run(kDiagenesis + " --pack " + wall + "/pack.csv --region " + layer +
                        " --voxel 5e-6 --xi 1 --zeta 1 --kappa 0.435 --threads 1 --out " + cem), 0);
  ASSERT_EQ(golden::run(kDiagenesis + " --pack " + wall + "/pack.csv --region " + layer +
                        " --voxel 5e-6 --xi 1 --zeta 0 --target-porosity 0.18 --threads 1 --out " + cem0), 0);
  const auto c = golden::read_summary(cem), c0 = golden::read_summary(cem0);
  // Paper (Fig. 9): xi = 1, zeta = 1, kappa = 0.435 takes 28.7% to 18.0%. Tolerance +-2 points.
  EXPECT_NEAR(c["porosity_after"].get<double>(), 0.18, 0.02);
  // Paper (Fig. 10d): kappa = 7.9e-3 mm for 18% at zeta = 0. Tolerance: a factor of 2.
  const double k0 = c0["kappa"].get<double>();
  EXPECT_GT(k0, 7.9e-3 / 2);
  EXPECT_LT(k0, 7.9e-3 * 2);
}
