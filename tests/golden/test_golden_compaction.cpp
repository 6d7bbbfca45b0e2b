// Golden: compaction of the CI-scale polydisperse pack (left by the sedimentation suite) by 18.8%
// bulk volume reduction, top wall only, and the proportional vertical shift from the same pack.
#include <gtest/gtest.h>

#include "golden_util.hpp"

namespace {
const std::string kCompact = SEDROCK_COMPACT_EXE;
const std::string kCfg = SEDROCK_CONFIG_DIR;
}  // namespace

TEST(GoldenCompaction, WallCompactionAndVerticalShift) {
  const std::string pack = golden::run_dir("poly") + "/pack.csv";
  const std::string wall = golden::run_dir("wall"), shift = golden::run_dir("shift");
  ASSERT_EQ(golden::run(kCompact + " --pack " + pack + " --config " + kCfg + "/paper/fig5-compaction.toml --threads 1 --out " + wall), 0);
  ASSERT_EQ(golden::run(kCompact + " --pack " + pack + " --config " + kCfg + "/paper/fig5-compaction.toml --threads 1 --method shift --out " + shift), 0);
  const auto w = golden::read_summary(wall), s = golden::read_summary(shift);
  EXPECT_NEAR(w["bulk_volume_reduction"].get<double>(), 0.188, 1e-3);
  // Paper (Fig. 5): 28.7% in the central region. Tolerance +-2.5 points.
  EXPECT_NEAR(w["porosity_layer"].get<double>(), 0.287, 0.025);
  // The paper: the vertical shift gives 30.6% against 28.7%: without rearrangement it loses more
  // volume to interpenetration, and the whole pack keeps more pore space.
  EXPECT_GT(s["overlap_volume_fraction"].get<double>(), w["overlap_volume_fraction"].get<double>());
  EXPECT_GT(s["porosity_whole"].get<double>(), w["porosity_whole"].get<double>());
  // Quasi-static: inertial number well below 1e-3.
  EXPECT_LT(w["inertial_number"].get<double>(), 1e-3);
}
