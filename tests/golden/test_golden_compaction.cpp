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
  // Paper (Fig. 5 and Sec. III.B): in its central region the vertical shift ends at 30.6% against
  // the wall's 28.7% — "grain rearrangement in uniaxial compaction leads to a closer grain packing".
  // With H0 at the bulk's surface (the default h0_rule) sedrock gives the same ordering in the
  // paper's region and in the layer; with H0 at the top grain it reversed in the layer at full
  // scale (docs/depositional-results.md). The shift's layer porosity: paper 30.6%, +-2.5 points.
  EXPECT_LT(w["porosity_layer"].get<double>(), s["porosity_layer"].get<double>());
  EXPECT_LT(w["porosity_region"].get<double>(), s["porosity_region"].get<double>());
  EXPECT_NEAR(s["porosity_layer"].get<double>(), 0.306, 0.025);
  // The shift scales every height by exactly 1 - 0.188: the tracked grains see that strain
  // (round-off of a least-squares slope).
  EXPECT_NEAR(s["tracked_strain_layer"].get<double>(), 0.188, 1e-9);
  // Without rearrangement the shift loses more volume to interpenetration, and the whole pack
  // keeps more pore space.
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
  // Paper (Fig. 10e): kappa = 1.46e-4 mm^2 for 18% at zeta = -1 (cement favouring small pores), on
  // this DEM-compacted pack as on the synthetic one (voxel tests). Tolerance: a factor of 2
  // (the factor of two on kappa of the golden tests).
  const std::string cem_m1 = golden::run_dir("cement_zeta_m1");
  ASSERT_EQ(golden::run(kDiagenesis + " --pack " + wall + "/pack.csv --region " + layer +
                        " --voxel 5e-6 --xi 1 --zeta -1 --target-porosity 0.18 --threads 1 --out " + cem_m1), 0);
  const double km1 = golden::read_summary(cem_m1)["kappa"].get<double>();
  EXPECT_GT(km1, 1.46e-4 / 2);
  EXPECT_LT(km1, 1.46e-4 * 2);
}
