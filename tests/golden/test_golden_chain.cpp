// Golden: the whole chain in one run of sedrock-reconstruct at the CI scale (5,000 grains, the
// paper's 6 mm height, the footprint scaled to 2.99 mm), with the paper's cementation 1 (ξ = ζ = 1,
// κ = 0.435): each stage's porosity in the golden layer against the paper, with the tolerances of
// docs/tolerances.md. Its sedimentation is the same code as sedrock-sediment's: the pack equals, byte for
// byte, the one the sedimentation suite made with the same seed and thread count. With --flow the
// chain's sixth stage computes the permeability and formation factor of a central 0.3 × 0.3 × 0.6 mm
// column of the final image along z, checked against the Fontainebleau k–φ trend.
#include <gtest/gtest.h>

#include <cmath>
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
  // The paper's chain config, plus the flow stage's sub-volume: the centre of the 2.99 mm
  // footprint, the golden layer's height.
  const std::string cfg = out + ".toml";
  {
    std::ofstream f(cfg);
    f << slurp(kCfg + "/paper/reconstruct.toml")
      << "\n[flow]\naxis = \"z\"\nregion_m = [1.345e-3, 1.645e-3, 1.345e-3, 1.645e-3, 2.2e-3, 2.8e-3]\n";
  }
  ASSERT_EQ(golden::run(kReconstruct + " --config " + cfg + " --flow --grains 5000 --threads 1 --out " + out), 0);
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
  // The flow stage: k_z of the column against Bourbié & Zinszner's Fontainebleau trend,
  // k = 0.303 φ^3.05 mD (φ in %), at the column's own porosity. A 0.3 mm column holds two or three
  // grains across, so its k scatters about the trend; the full-scale layer's central 1 mm column
  // (FLOW1, docs/transport.md) is at 1.28 times the trend. Here: within a factor of 2.
  ASSERT_TRUE(s["flow"].get<bool>());
  const auto f = golden::read_summary(out + "/6-flow");
  const double phi = f["porosity"].get<double>();
  const double k_md = f["permeability_darcy"]["z"].get<double>() * 1e3;
  const double trend_md = 0.303 * std::pow(100 * phi, 3.05);
  EXPECT_TRUE(f["converged"]["flow"]["z"].get<bool>());
  EXPECT_GT(k_md, trend_md / 2) << "phi " << phi;
  EXPECT_LT(k_md, trend_md * 2) << "phi " << phi;
  EXPECT_DOUBLE_EQ(s["permeability_m2"]["z"].get<double>(), f["permeability_m2"]["z"].get<double>());
  // Archie's m of a clean sandstone, 1.5-2.5; F above 1/φ (the pore paths are tortuous).
  const double F = f["formation_factor"]["z"].get<double>();
  EXPECT_GT(F, 1 / phi);
  EXPECT_GT(f["archie_exponent"]["z"].get<double>(), 1.3);
  EXPECT_LT(f["archie_exponent"]["z"].get<double>(), 2.5);
  // The same implementation as sedrock-sediment: seed 1, one thread, the same config.
  const std::string app_pack = golden::run_dir("poly") + "/pack.csv";
  ASSERT_TRUE(std::filesystem::exists(app_pack)) << "the sedimentation suite's pack (fixture golden_poly_pack)";
  EXPECT_EQ(slurp(out + "/1-sediment/pack.csv"), slurp(app_pack));
}
