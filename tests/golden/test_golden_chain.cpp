// Golden: the whole chain in one run of sedrock-reconstruct at the CI scale (5,000 grains, the
// paper's 6 mm height, the footprint scaled to 2.99 mm), with the paper's cementation 1 (ξ = ζ = 1,
// κ = 0.435): each stage's porosity in the golden layer against the paper, with the tolerances of
// DESIGN.md. Its sedimentation is the same code as sedrock-sediment's: the pack equals, byte for
// byte, the one the sedimentation suite made with the same seed and thread count.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "golden_util.hpp"

namespace {
const std::string kReconstruct = SEDROCK_RECONSTRUCT_EXE;
const std::string kCfg = SEDROCK_CONFIG_DIR;

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST(GoldenChain, ReconstructAtCiScaleMatchesThePaperStageByStage) {
  const std::string out = golden::run_dir("chain");
  std::filesystem::remove_all(out);
  ASSERT_EQ(golden::run(kReconstruct + " --config " + kCfg + "/paper/reconstruct.toml --grains 5000 --threads 1 --out " + out), 0);
  const auto s = golden::read_summary(out);
  // Paper (Fig. 4): 40% after sedimentation. +-2.5 points (one CI-scale layer scatters by ~1).
  EXPECT_NEAR(s["porosity_sediment"].get<double>(), 0.40, 0.025);
  // Paper (Fig. 5): 28.7% after 18.8% wall compaction. +-2.5 points.
  EXPECT_NEAR(s["porosity_compact"].get<double>(), 0.287, 0.025);
  // Paper (Fig. 9): cementation 1 ends at 18.0%. +-2 points.
  EXPECT_NEAR(s["porosity_final"].get<double>(), 0.18, 0.02);
  EXPECT_FALSE(s["kappa_solved"].get<bool>());
  EXPECT_DOUBLE_EQ(s["kappa"].get<double>(), 0.435);
  // Each stage removes pore space; the final image still percolates in every direction.
  EXPECT_GT(s["porosity_sediment"].get<double>(), s["porosity_compact"].get<double>());
  EXPECT_GT(s["porosity_compact"].get<double>(), s["porosity_final"].get<double>());
  for (const char* axis : {"x", "y", "z"}) EXPECT_GT(s["connected_porosity"][axis].get<double>(), 0.0) << axis;
  // The same implementation as sedrock-sediment: seed 1, one thread, the same config.
  const std::string app_pack = golden::run_dir("poly") + "/pack.csv";
  ASSERT_TRUE(std::filesystem::exists(app_pack)) << "the sedimentation suite's pack (fixture golden_poly_pack)";
  EXPECT_EQ(slurp(out + "/1-sediment/pack.csv"), slurp(app_pack));
}
