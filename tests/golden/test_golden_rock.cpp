// Golden: the reconstructed rock's own compression test (sedrock-reconstruct --test triaxial) at the
// CI scale — 3,000 grains through the whole chain (2 threads from the config's solver.threads) (the footprint scaled to 2.3 mm, the paper's
// cementation placement ξ = ζ = 1 and κ = 0.435), then the triaxial test of a central sub-volume of
// about 500 grains bonded by their cement at P3 = 28 MPa. The issue asks for a peak, broken bonds,
// and E and the peak stress reported; the rock has no number in the paper to hold it to, so E and
// the peak are held to this chain's own realizations.
#include <gtest/gtest.h>

#include <filesystem>

#include "golden_util.hpp"

namespace {
const std::string kReconstruct = SEDROCK_RECONSTRUCT_EXE;
const std::string kCfg = SEDROCK_CONFIG_DIR;
}  // namespace

TEST(GoldenRock, TheCementedRockPeaksBreaksBondsAndReportsItsModulus) {
  const std::string out = golden::run_dir("rock");
  std::filesystem::remove_all(out);
  ASSERT_EQ(golden::run(kReconstruct + " --config " + kCfg + "/paper/reconstruct.toml --grains 3000" +
                        " --test triaxial --out " + out),
            0);
  const auto s = golden::read_summary(out);
  ASSERT_EQ(s["test"].get<std::string>(), "triaxial");
  const auto t = golden::read_summary(out + "/5-triaxial");
  const auto& g = t["specimen"];
  // A bond at nearly every contact of the compacted pack (coordination ~6: ~3 bonds per grain),
  // most of them at overlaps, some across gaps the cement closes.
  EXPECT_GE(g["bonds_per_grain"].get<double>(), 2.0);
  EXPECT_LE(g["bonds_per_grain"].get<double>(), 4.5);
  EXPECT_GT(g["bonded_across_gap"].get<long>(), 0);
  EXPECT_GE(g["n_grains"].get<long>(), 300);  // the sub-volume holds a few hundred grains at this scale
  // Cemented once P3 held: the confinement breaks nothing, every bond is intact at the start.
  EXPECT_EQ(t["bonds_broken_confining"].get<long>(), 0);
  EXPECT_EQ(t["n_bonds_at_loading"].get<long>(), g["n_bonds"].get<long>());
  // The servo holds P3 within 1% (the compression-test issue's contract).
  EXPECT_LE(t["confining_stress_max_deviation"].get<double>(), 0.01);
  // A peak, above the confining stress, bonds broken before it and more after it.
  EXPECT_TRUE(t["peak_found"].get<bool>());
  EXPECT_GT(t["peak_stress_pa"].get<double>(), 28e6);
  EXPECT_GT(t["broken_bonds_at_peak"].get<long>(), 0);
  EXPECT_GT(t["broken_fraction_final"].get<double>(), t["broken_fraction_at_peak"].get<double>());
  EXPECT_GT(t["youngs_modulus_pa"].get<double>(), 0.0);
  // E and the peak, pinned to what the realizations allow: the chain with --seed 1 (this test),
  // 2 and 3 gave E = 13.00, 13.68, 12.32 GPa and a peak sigma1 of 72.1, 71.4, 65.9 MPa
  // (2026-12-23), +-5.2% and +-4.5% about their means; the bounds are four times that, so a law
  // that halved the cemented rock's modulus or strength fails (issue 18).
  EXPECT_NEAR(t["youngs_modulus_pa"].get<double>(), 13.0e9, 0.20 * 13.0e9);
  EXPECT_NEAR(t["peak_stress_pa"].get<double>(), 69.8e6, 0.18 * 69.8e6);
  EXPECT_GT(t["youngs_fit_r2"].get<double>(), 0.99);  // the pre-peak curve is straight where E is fitted
  // Quasi-static at the default rate (halving it moved E and the peak by < 0.01% on this specimen).
  EXPECT_GT(t["loading_to_wave_time_ratio"].get<double>(), 100.0);
  // The chain's summary carries the test's figures as they are in the stage's own summary.
  EXPECT_EQ(s["triaxial"]["youngs_modulus_pa"], t["youngs_modulus_pa"]);
  EXPECT_EQ(s["triaxial"]["peak_stress_pa"], t["peak_stress_pa"]);
  for (const char* f : {"stress_strain.csv", "cracks.csv", "bonds_geometry.csv", "specimen_labels.tif",
                        "stress_strain.png", "genesis.json"})
    EXPECT_TRUE(std::filesystem::exists(out + "/5-triaxial/" + f)) << f;
}
