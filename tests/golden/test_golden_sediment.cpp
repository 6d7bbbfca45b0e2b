// Golden: sedimentation porosity at a CI scale (5,000 polydisperse / 3,000 monodisperse grains, the paper's 6 mm box height, the
// footprint scaled (2.99 / 2.31 mm) so the layer z in [2.2, 2.8] mm exists). Tolerances from docs/tolerances.md:
// packs are stochastic; the paper's own region scatters by +-1.5 points between packs.
#include <gtest/gtest.h>

#include "golden_util.hpp"

namespace {
const std::string kSed = SEDROCK_SEDIMENT_EXE;
const std::string kCfg = SEDROCK_CONFIG_DIR;
}  // namespace

TEST(GoldenSediment, PolydisperseLayerPorosity) {
  // Two packs (seeds 1 and 2): the golden figure is their mean, so that it measures the model
  // rather than one realization (one 2 x 2 x 0.6 mm layer scatters by about +-1 point).
  double sum = 0, height = 0;
  for (const char* seed : {"1", "2"}) {
    const std::string out = golden::run_dir(std::string(seed) == "1" ? "poly" : "poly2");
    ASSERT_EQ(golden::run(kSed + " --config " + kCfg + "/paper/fig4-sedimentation.toml --grains 5000 --threads 1 --seed " +
                          seed + " --out " + out), 0);
    const auto s = golden::read_summary(out);
    EXPECT_TRUE(s["converged"].get<bool>());
    // Settled under gravity with a softened stiffness: overlaps must stay far below 1% of Rmin.
    EXPECT_LT(s["max_overlap_over_rmin"].get<double>(), 0.01);
    EXPECT_LT(s["unbalanced_force_ratio"].get<double>(), 0.01);  // the paper's equilibrium criterion (config: 0.01)
    sum += s["porosity_layer"].get<double>();
    height += s["pack_surface_height_m"].get<double>();
  }
  // Paper (Fig. 4): 40% voxel porosity at 5 um. Tolerance +-2.5 points.
  EXPECT_NEAR(sum / 2, 0.40, 0.025);
  // Paper (Fig. 4): a 5 x 5 x 4.63 mm packing. Read as the bulk's surface (where the solid
  // fraction falls to half its bulk value, the H0 of the compaction; docs/depositional-results.md),
  // not the single highest grain top, which a loose skin lifts by ~0.2 mm. Tolerance +-3% (the
  // issue's; the CI footprint's looser wall zones lift the surface by about 1%).
  EXPECT_NEAR(height / 2, 4.63e-3, 0.03 * 4.63e-3);
}

TEST(GoldenSediment, MonodisperseLayerPorosity) {
  const std::string out = golden::run_dir("mono");
  ASSERT_EQ(golden::run(kSed + " --config " + kCfg + "/paper/monodisperse-sedimentation.toml --grains 3000 --threads 1 --out " + out), 0);
  const auto s = golden::read_summary(out);
  // Paper: 41.9% (experiment 40.2%, simulations 40 +- 2%). Tolerance +-2 points.
  EXPECT_NEAR(s["porosity_layer"].get<double>(), 0.419, 0.02);
}
