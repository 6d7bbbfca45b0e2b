// Golden tier: the paper's Sec. IV compression test at CI scale (--scale 0.5: 3,033 disks in a
// 20 mm × 30 mm box, the paper's grains, bonds and P3 = 28 MPa), end to end through sedrock-biaxial,
// then its crack record through sedrock-cracks (boxes from half the 20 mm width down to about the
// mean crack length, 0.43 mm). Tolerances are those of the compression-test issue
// (docs/compression-test.md gives the reasons and ten realizations); the full scale is a
// documented command. At scale 0.3 (1,092 disks) the peak is not yet a property of the specimen:
// it falls anywhere on a plateau 0.59-0.78% wide, and the broken fraction there with it (4.4-7.8%).
#include <gtest/gtest.h>

#include <fstream>

#include <string>

#include "golden_util.hpp"

namespace {
const std::string kBiaxial = SEDROCK_BIAXIAL_EXE;
const std::string kCracks = SEDROCK_CRACKS_EXE;
const std::string kCalibrate = SEDROCK_CALIBRATE_EXE;

// One test: each ctest entry is its own process, and the run (about a minute) should happen once.
struct BiaxialRun : ::testing::Test {
  static nlohmann::json summary, cracks;
  static std::string dir;
  static void SetUpTestSuite() {
    dir = golden::run_dir("biaxial_ci");
    const std::string cmd = kBiaxial + " --config " + SEDROCK_CONFIG_DIR + "/paper/fig13-17-biaxial.toml --scale 0.5 --rate 2" +
                            " --threads 2 --out " + dir + " 2> " + dir + ".log";
    ASSERT_EQ(golden::run(cmd), 0) << cmd;
    summary = golden::read_summary(dir);
    const std::string cd = dir + "/cracks_analysis";
    const std::string cc = kCracks + " --cracks " + dir + "/cracks.csv --stress-strain " + dir + "/stress_strain.csv --out " +
                           cd + " --keep-saturated --box-max 0.010 --box-min 0.0004 2> " + cd + ".log";
    ASSERT_EQ(golden::run(cc), 0) << cc;
    cracks = golden::read_summary(cd);
  }
};
nlohmann::json BiaxialRun::summary, BiaxialRun::cracks;
std::string BiaxialRun::dir;
}  // namespace

TEST_F(BiaxialRun, CiScaleTestReproducesThePapersPattern) {
  // The paper's 24,084 bonds on 12,130 disks: 1.99 per disk (issue: 1.8-2.2 at CI scale).
  const double b = summary.at("bonds_per_grain").get<double>();
  EXPECT_GE(b, 1.8);
  EXPECT_LE(b, 2.2);
  // Constant lateral stress: σ3 within 1% of P3 throughout loading (the servo's job).
  EXPECT_LT(summary.at("confining_stress_max_deviation").get<double>(), 0.01);
  // A peak, and the damage pattern of Fig. 17/22: 0.5-5% of the bonds broken at the peak, most
  // breaks at or after 0.95 ε_peak, the post-peak cracks along a band inclined 25-65° to the load.
  ASSERT_TRUE(summary.at("peak_found").get<bool>());
  const double f = summary.at("broken_fraction_at_peak").get<double>();
  EXPECT_GE(f, 0.005);
  EXPECT_LE(f, 0.05);
  EXPECT_GE(summary.at("breaks_at_or_after_0.95_peak_fraction").get<double>(), 0.5);
  ASSERT_FALSE(summary.at("postpeak_crack_axis_from_load_deg").is_null());
  const double a = summary.at("postpeak_crack_axis_from_load_deg").get<double>();
  EXPECT_GE(a, 25.0);
  EXPECT_LE(a, 65.0);
  // The crack record through the fractal analysis: D rises with strain (Spearman >= 0.8 over the
  // states holding at least 20 cracks) and DP agrees with the broken_bonds column on every row.
  ASSERT_FALSE(cracks.at("spearman_D_strain").is_null()) << "too few states with a D";
  EXPECT_GE(cracks.at("spearman_D_strain").at("states").get<int>(), 3);
  EXPECT_GE(cracks.at("spearman_D_strain").at("rho").get<double>(), 0.8);
  ASSERT_FALSE(cracks.at("broken_bonds_check").is_null());
  EXPECT_GT(cracks.at("broken_bonds_check").at("rows").get<long>(), 0);
  EXPECT_EQ(cracks.at("broken_bonds_check").at("mismatches").get<long>(), 0);
  // Issue 19's readings of the same run: σ̄ at the paper's ten strains (σ1 over its largest value,
  // so none above 1), the specimen and normalized Fig. 15 pictures, and the clusters of touching
  // cracks. By the end the cracks gather in bands: their largest cluster beats the median of as
  // many random bonds (at the CI scale 10 cracks against 7, docs/compression-test.md).
  const auto& sb = summary.at("sigma_bar_at_paper_strains").at("sigma_bar");
  ASSERT_EQ(sb.size(), 10u);
  for (const auto& v : sb) {
    ASSERT_FALSE(v.is_null());  // the run reaches 0.8%, past 0.714%
    EXPECT_GT(v.get<double>(), 0.5);
    EXPECT_LE(v.get<double>(), 1.0);
  }
  for (const char* f : {"specimen.png", "stress_strain_normalized.png"})
    EXPECT_TRUE(std::ifstream(dir + "/" + f).good()) << f;
  const auto& cl = summary.at("crack_clusters");
  ASSERT_GT(cl.at("largest").size(), 10u);
  EXPECT_GT(cl.at("largest").back().get<double>(), cl.at("null_median").back().get<double>());
  // sedrock-cracks' wide count spans the 1.5 decades at this scale (20 mm / 5 down to a
  // quarter of the 0.43 mm mean crack length).
  EXPECT_GE(cracks.at("scaling").at("decades_counted").get<double>(), 1.5);
  // The bonded specimen is saved before the test (genesis.bin); tested again with --genesis under
  // the same settings (seed, threads) it gives the same record, byte for byte.
  const std::string again = dir + "_genesis";
  const std::string cmd = kBiaxial + " --config " + SEDROCK_CONFIG_DIR + "/paper/fig13-17-biaxial.toml --scale 0.5 --rate 2" +
                          " --threads 2 --genesis " + dir + "/genesis.bin --out " + again + " 2> " + again + ".log";
  ASSERT_EQ(golden::run(cmd), 0) << cmd;
  EXPECT_EQ(golden::slurp(again + "/stress_strain.csv"), golden::slurp(dir + "/stress_strain.csv"));
  EXPECT_EQ(golden::slurp(again + "/cracks.csv"), golden::slurp(dir + "/cracks.csv"));
}

// The same protocol on spheres (--dim 3): a bonded sphere specimen in a box of six walls, four
// lateral walls servoed to P3, triaxial loading. At CI scale (4 × 4 × 6 mm, about 1,150 spheres) it
// must show a peak, break bonds, and hold σ3.
TEST(TriaxialRun, CiScaleSphereSpecimenShowsAPeak) {
  const std::string dir = golden::run_dir("triaxial_ci");
  const std::string cmd = kBiaxial + " --dim 3 --rate 2 --threads 2 --out " + dir + " 2> " + dir + ".log";
  ASSERT_EQ(golden::run(cmd), 0) << cmd;
  const auto s = golden::read_summary(dir);
  EXPECT_EQ(s.at("dimension").get<int>(), 3);
  EXPECT_TRUE(s.at("peak_found").get<bool>());
  EXPECT_GT(s.at("broken_bonds_at_peak").get<long>(), 0);
  // E and the peak, pinned to what the physics allows: three realizations of this specimen
  // (--seed 1, 2, 3; this test runs seed 1) gave E = 18.78, 19.26, 19.56 GPa and a peak sigma1 of
  // 162.1, 164.9, 165.3 MPa (2026-12-23), a spread of +-2% and +-1% about their means; the bounds
  // are four and five times that, so a law that halved the modulus or the strength fails (issue 18).
  EXPECT_NEAR(s.at("youngs_modulus_pa").get<double>(), 19.2e9, 0.08 * 19.2e9);
  EXPECT_NEAR(s.at("peak_stress_pa").get<double>(), 164.1e6, 0.05 * 164.1e6);
  EXPECT_LT(s.at("confining_stress_max_deviation").get<double>(), 0.01);  // 1%, as in 2D: the servo's job
}

// sedrock-calibrate recovers, within 3%, the grain kn and the strength scale of a run made with
// known ones (kn 1.25× and strengths 1.2× the paper's), starting from the paper's values, on one
// reduced specimen (scale 0.3, 1,092 disks; at 0.2 the peak of 485 disks scatters by ±2.5% between
// runs a 0.004% change of kn apart, more than the 3% recovery allows) bonded and tested anew in
// every evaluation.
TEST(Calibrate, RecoversKnownStiffnessAndStrengthScale) {
  const std::string base = golden::run_dir("calibrate_base"), ref = golden::run_dir("calibrate_ref"),
                    cal = golden::run_dir("calibrate_run");
  // The reference and every evaluation load the same specimen at the same rate to 0.65% (the
  // peak lies near 0.52%): the test asks whether the known stiffness and strength scale are
  // recovered, which needs the peak, not the softening after it. The base run only makes the
  // specimen (its loading stops at 0.15%, enough for the metrics its summary needs).
  const std::string common = " --rate 4 --max-strain 0.0065 --seed 3 --threads 1";
  ASSERT_EQ(golden::run(kBiaxial + " --scale 0.3 --rate 4 --max-strain 0.0015 --seed 3 --threads 1 --out " + base + " 2> " +
                        base + ".log"),
            0);
  const std::string cfg = ref + ".toml";
  {
    std::ofstream f(cfg);
    f << "[material]\ngrain_kn_N_m = 1.0e11\ngrain_kt_N_m = 6.625e10\n[bonds]\nnormal_strength_mean_pa = 132e6\n"
         "normal_strength_sd_pa = 42e6\nshear_strength_mean_pa = 156e6\nshear_strength_sd_pa = 24e6\n";
  }
  const std::string specimen = " --specimen " + base + "/specimen.csv";
  ASSERT_EQ(golden::run(kBiaxial + specimen + " --config " + cfg + common + " --out " + ref + " 2> " + ref + ".log"), 0);
  const auto r = golden::read_summary(ref);
  const std::string cmd = kCalibrate + specimen + common + " --target-e " + std::to_string(r.at("youngs_modulus_pa").get<double>()) +
                          " --target-peak " + std::to_string(r.at("peak_stress_pa").get<double>()) + " --out " + cal +
                          " 2> " + cal + ".log";
  ASSERT_EQ(golden::run(cmd), 0) << cmd;
  const auto c = golden::read_summary(cal);
  EXPECT_TRUE(c.at("converged").get<bool>());
  EXPECT_NEAR(c.at("grain_kn_N_m").get<double>(), 1.0e11, 0.03 * 1.0e11);
  EXPECT_NEAR(c.at("strength_scale").get<double>(), 1.2, 0.03 * 1.2);
}
