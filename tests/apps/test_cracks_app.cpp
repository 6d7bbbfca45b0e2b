// sedrock-cracks end to end. Verification: DP on a hand-made record (Eq. 20) and its check
// against the broken_bonds column; a synthetic compression test (make_synthetic_cracks: random
// cracks early, an inclined band later) through every output, with the stress-strain file, in 2D
// and 3D. Unit (CracksAppErrors): bad input gives a clear error naming the field (and the line),
// a nonzero exit, and leaves the output folder untouched.
#include <gtest/gtest.h>

#include <png.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sedrock/dem/crack_io.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sedrock;

namespace {

const std::string kApp = SEDROCK_CRACKS_EXE;
const std::string kSynth = SEDROCK_SYNTH_EXE;

struct Outcome {
  int rc;
  std::string out, err;
};

std::string slurp(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string run_dir(const std::string& name) {
  const std::string d = std::string(SEDROCK_APPS_RUN_DIR) + "/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Outcome run(const std::string& args, const std::string& dir) {
  const std::string cmd = kApp + " " + args + " > " + dir + "/stdout.txt 2> " + dir + "/stderr.txt";
  std::cerr << "+ " << cmd << std::endl;
  const int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(dir + "/stdout.txt"), slurp(dir + "/stderr.txt")};
}

json summary(const std::string& dir) { return json::parse(slurp(dir + "/summary.json")); }

bool png_ok(const std::string& path, int& w, int& h) {
  png_image im{};
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path.c_str())) return false;
  w = static_cast<int>(im.width);
  h = static_cast<int>(im.height);
  png_image_free(&im);
  return true;
}

/// A hand-made 2D record: 8 cracks at strains 0.001 .. 0.008 (steps 10 .. 80) in a 10 × 10 mm box.
dem::CrackRecord hand_record(long n_bonds) {
  dem::CrackRecord r;
  r.dimension = 2;
  r.has_box = true;
  r.box.lo = {0, 0, 0};
  r.box.hi = {0.01, 0.01, 0};
  r.n_bonds = n_bonds;
  for (int k = 0; k < 8; ++k) {
    dem::Crack c;
    c.id = k;
    c.step = 10 * (k + 1);
    c.axial_strain = 0.001 * (k + 1);
    c.x_m = dem::Vec3(0.001 + 0.001 * k, 0.002 + 0.00093 * k, 0);
    c.normal = dem::Vec3(std::cos(0.3 * k), std::sin(0.3 * k), 0);
    c.length_m = 4e-4;
    c.mode = k % 3 ? dem::CrackMode::Tension : dem::CrackMode::Shear;
    c.grain_a = 2 * k;
    c.grain_b = 2 * k + 1;
    r.cracks.push_back(c);
  }
  return r;
}

std::string stress_strain_text(const std::vector<long>& broken) {
  std::ostringstream s;
  s << "step,time_s,axial_strain,lateral_strain,volumetric_strain,sigma1_pa,sigma3_pa,q_pa,broken_bonds,"
       "broken_tension,broken_shear\n";
  for (int k = 0; k <= 8; ++k) {
    const double e = 0.001 * k;
    s << 10 * k << ',' << e / 0.025 << ',' << e << ',' << -0.3 * e << ',' << 0.7 * e << ',' << 28e6 + 2e10 * e * (1 - e / 0.012)
      << ",28e6," << 2e10 * e * (1 - e / 0.012) << ',' << broken[std::size_t(k)] << ",0,0\n";
  }
  return s.str();
}

}  // namespace

TEST(CracksApp, DamageParameterOnAHandMadeRecord) {
  const std::string d = run_dir("hand");
  dem::write_cracks_csv(d + "/cracks.csv", hand_record(40));
  // Eq. 20 by hand: 2, 5 and 8 of 40 bonds broken at 0.25%, 0.5% and 0.8%.
  Outcome o = run("--cracks " + d + "/cracks.csv --strains 0.0025,0.005,0.008 --box-max 2e-3 --box-min 0.25e-3 --out " +
                      d + "/out",
                  d);
  ASSERT_EQ(o.rc, 0) << o.err;
  json s = summary(d + "/out");
  ASSERT_EQ(s["table"].size(), 3u);
  EXPECT_EQ(s["table"][0]["broken_bonds"], 2);
  EXPECT_EQ(s["table"][1]["broken_bonds"], 5);
  EXPECT_EQ(s["table"][2]["broken_bonds"], 8);
  EXPECT_DOUBLE_EQ(s["table"][0]["DP"].get<double>(), 2.0 / 40);
  EXPECT_DOUBLE_EQ(s["table"][1]["DP"].get<double>(), 5.0 / 40);
  EXPECT_DOUBLE_EQ(s["table"][2]["DP"].get<double>(), 8.0 / 40);
  EXPECT_EQ(s["n_bonds_from"], "# n_bonds");
  EXPECT_TRUE(s["table"][0]["stress_pa"].is_null());  // no stress-strain file: no stress axis
  EXPECT_TRUE(s["fits"]["eq18"]["a"].is_null());
  // --bonds overrides '# n_bonds' (with a warning).
  o = run("--cracks " + d + "/cracks.csv --strains 0.005 --bonds 80 --box-max 2e-3 --box-min 0.25e-3 --out " + d + "/out2", d);
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_NE(o.err.find("overrides"), std::string::npos) << o.err;
  EXPECT_DOUBLE_EQ(summary(d + "/out2")["table"][0]["DP"].get<double>(), 5.0 / 80);
  // With the stress-strain file: the broken_bonds column agrees with the record on every row.
  std::ofstream(d + "/ss.csv") << stress_strain_text({0, 1, 2, 3, 4, 5, 6, 7, 8});
  o = run("--cracks " + d + "/cracks.csv --stress-strain " + d + "/ss.csv --strains 0.005 --box-max 2e-3 --box-min 0.25e-3 --out " +
              d + "/out3",
          d);
  ASSERT_EQ(o.rc, 0) << o.err;
  s = summary(d + "/out3");
  EXPECT_EQ(s["broken_bonds_check"]["rows"], 9);
  EXPECT_EQ(s["broken_bonds_check"]["mismatches"], 0);
  EXPECT_FALSE(s["table"][0]["stress_pa"].is_null());
  // A wrong row is found and named.
  std::ofstream(d + "/ss_bad.csv") << stress_strain_text({0, 1, 2, 3, 5, 5, 6, 7, 8});
  o = run("--cracks " + d + "/cracks.csv --stress-strain " + d + "/ss_bad.csv --strains 0.005 --box-max 2e-3 --box-min 0.25e-3 --out " +
              d + "/out4",
          d);
  ASSERT_EQ(o.rc, 0) << o.err;
  s = summary(d + "/out4");
  EXPECT_EQ(s["broken_bonds_check"]["mismatches"], 1);
  EXPECT_EQ(s["broken_bonds_check"]["first_mismatch_step"], 40);
  EXPECT_NE(o.err.find("disagrees"), std::string::npos);
  // No bond count at all: DP is null, with a warning.
  dem::write_cracks_csv(d + "/cracks_nb.csv", hand_record(-1));
  o = run("--cracks " + d + "/cracks_nb.csv --strains 0.005 --box-max 2e-3 --box-min 0.25e-3 --out " + d + "/out5", d);
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_TRUE(summary(d + "/out5")["table"][0]["DP"].is_null());
  EXPECT_NE(o.err.find("DP is not computed"), std::string::npos);
}

TEST(CracksApp, SyntheticCompressionTestEndToEnd) {
  const std::string d = run_dir("synthetic");
  ASSERT_EQ(std::system((kSynth + " " + d + " 1 > " + d + "/synth.txt").c_str()), 0);
  // Defaults: the paper's ten strains and the same fractions of this record's peak (here both at
  // 0.614%), box sizes 5 mm (width/8) down to the mean crack length, saturated sizes not fitted.
  Outcome o = run("--cracks " + d + "/cracks.csv --stress-strain " + d + "/stress_strain.csv --out " + d + "/out", d);
  ASSERT_EQ(o.rc, 0) << o.err;
  std::cerr << o.out;
  json s = summary(d + "/out");
  EXPECT_EQ(s["app"], "sedrock-cracks");
  EXPECT_EQ(s["dimension"], 2);
  EXPECT_EQ(s["count"], "segments");
  EXPECT_EQ(s["offset_grids"], 16);
  EXPECT_TRUE(s["seed"].is_null());
  EXPECT_TRUE(s.contains("version"));
  ASSERT_EQ(s["box_sizes_m"].size(), 4u);  // 5, 2.5, 1.25, 0.625 mm: the mean length is ~0.46 mm
  EXPECT_NEAR(s["box_sizes_m"][0].get<double>(), 5e-3, 1e-12);  // width/8 = 40 mm/8: round-off only
  // 20 states of equal strain, then 9 of equal damage: 0.5 ... 6% of the bonds broken (7.5% of
  // 24,084 needs 1,807 cracks, one more than the record holds: skipped with a warning).
  ASSERT_EQ(s["table"].size(), 29u);
  EXPECT_NE(o.err.find("never breaks 7.5% of its bonds"), std::string::npos) << o.err;
  for (std::size_t i = 20; i < 29; ++i) {
    const auto& r = s["table"][i];
    EXPECT_EQ(r["set"], "broken");
    const double f = r["broken_fraction_target"].get<double>();
    // The state is the strain of the crack that brings DP to f: DP >= f, and by less than one
    // bond's worth more (no two synthetic cracks share a strain).
    EXPECT_GE(r["DP"].get<double>(), f - 1e-12) << r.dump();
    EXPECT_LT(r["DP"].get<double>(), f + 1.0 / 24084 + 1e-12) << r.dump();
  }
  // The wide count: a quarter of the mean crack length (~0.115 mm) to a fifth of the width (8 mm)
  // by √2, 1.8 decades; each state's range, if any, lies inside it and spans >= 0.6 decades.
  EXPECT_GE(s["scaling"]["decades_counted"].get<double>(), 1.5);
  EXPECT_NEAR(s["scaling"]["box_sizes_m"][0].get<double>(), 8e-3, 1e-12);
  int ranges = 0;
  for (const auto& r : s["table"]) {
    const auto& sc = r["scaling"];
    ASSERT_EQ(sc["counts"].size(), s["scaling"]["box_sizes_m"].size());
    if (sc["D"].is_null()) continue;
    ++ranges;
    EXPECT_GE(sc["decades"].get<double>(), 0.6 - 1e-12);
    EXPECT_LE(sc["max_local_slope_deviation"].get<double>(), 0.1);
  }
  EXPECT_GE(ranges, 10);
  EXPECT_NEAR(s["peak"]["strain"].get<double>(), 0.00614, 1e-9);  // a sampled row (step 61,400): round-off only
  EXPECT_EQ(s["broken_bonds_check"]["mismatches"], 0);
  EXPECT_GT(s["broken_bonds_check"]["rows"].get<int>(), 300);
  // Early states have a D; late ones fill more than half of the large boxes and are left without
  // one, with the reason.
  EXPECT_FALSE(s["table"][0]["D"].is_null());
  EXPECT_TRUE(s["table"][9]["D"].is_null());
  EXPECT_NE(s["table"][9]["note"].get<std::string>().find("half of the boxes"), std::string::npos);
  EXPECT_DOUBLE_EQ(s["DP_at_0.714pct"]["DP"].get<double>(), 1806.0 / 24084);
  for (const auto& f : {"table.csv", "local_slopes.csv", "fits.csv", "D_vs_strain.png", "D_vs_stress.png",
                        "DP_vs_strain.png", "crack_maps.png", "stress_strain.png", "boxcount_paper_pre_peak.png",
                        "boxcount_paper_post_peak.png", "scaling.csv", "scaling_slopes_paper_pre_peak.png",
                        "scaling_counts_broken.png"})
    EXPECT_TRUE(fs::exists(d + "/out/" + f)) << f;
  for (const auto& f : s["figures"]) {
    int w = 0, h = 0;
    EXPECT_TRUE(png_ok(d + "/out/" + f.get<std::string>(), w, h)) << f;
    EXPECT_GT(w, 100);
    EXPECT_GT(h, 100);
  }
  // table.csv: a comment, a header, one row per state.
  std::istringstream t(slurp(d + "/out/table.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(t, line)) rows += !line.empty() && line[0] != '#';
  EXPECT_EQ(rows, 30);

  // Keeping the saturated sizes, every state has a D; D rises with strain (the check on a
  // record from sedrock-biaxial, here on the synthetic one) and the three fits exist.
  o = run("--cracks " + d + "/cracks.csv --stress-strain " + d + "/stress_strain.csv --keep-saturated --out " + d + "/sat", d);
  ASSERT_EQ(o.rc, 0) << o.err;
  std::cerr << o.out;
  s = summary(d + "/sat");
  for (const auto& r : s["table"]) EXPECT_FALSE(r["D"].is_null()) << r.dump();
  EXPECT_GE(s["spearman_D_strain"]["rho"].get<double>(), 0.8);
  for (const auto& e : {"eq17", "eq18", "eq19"}) {
    EXPECT_FALSE(s["fits"][e]["a"].is_null()) << e;
    EXPECT_FALSE(s["fits"][e]["c"].is_null()) << e;
  }
  EXPECT_FALSE(s["D_crosses_1"].is_null());
  // D at the paper's strain 0.407% from the table equals the one in the comparison block.
  EXPECT_DOUBLE_EQ(s["paper_comparison"][0]["D_at_paper_strain"].get<double>(), s["table"][0]["D"].get<double>());

  // Counting centres, and one state for the whole record.
  o = run("--cracks " + d + "/cracks.csv --count centres --all --keep-saturated --out " + d + "/centres", d);
  ASSERT_EQ(o.rc, 0) << o.err;
  s = summary(d + "/centres");
  EXPECT_EQ(s["count"], "centres");
  ASSERT_EQ(s["table"].size(), 1u);
  EXPECT_EQ(s["table"][0]["broken_bonds"], 1806);
  EXPECT_FALSE(s["fits"]["eq17"]["note"].get<std::string>().empty());  // one state: no fit, and why
}

TEST(CracksApp, CiScaleSyntheticRecordDRisesWithStrain) {
  // Half the specimen's size (20 × 30 mm, 6021 bonds, 452 cracks): the scale of the CI run of
  // sedrock-biaxial. Spearman ρ(D, ε) >= 0.8 over the states with >= 20 cracks (the check).
  const std::string d = run_dir("synthetic_ci");
  ASSERT_EQ(std::system((kSynth + " " + d + " 2 0.5 > " + d + "/synth.txt").c_str()), 0);
  const Outcome o = run("--cracks " + d + "/cracks.csv --stress-strain " + d + "/stress_strain.csv --keep-saturated --out " +
                            d + "/out",
                        d);
  ASSERT_EQ(o.rc, 0) << o.err;
  const json s = summary(d + "/out");
  EXPECT_GE(s["spearman_D_strain"]["states"].get<int>(), 5);
  EXPECT_GE(s["spearman_D_strain"]["rho"].get<double>(), 0.8);
}

TEST(CracksApp, ThreeDimensionalRecordOfDiscs) {
  // Discs in a 10 mm cube: the reader decides 3D from nz, the app counts discs, draws no map.
  const std::string d = run_dir("discs");
  dem::CrackRecord r;
  r.dimension = 3;
  r.has_box = true;
  r.box.lo = {0, 0, 0};
  r.box.hi = {0.01, 0.01, 0.01};
  r.n_bonds = 1000;
  for (int k = 0; k < 200; ++k) {
    dem::Crack c;
    c.id = k;
    c.step = k + 1;
    c.axial_strain = 1e-5 * (k + 1);
    c.x_m = dem::Vec3(0.0005 + 0.009 * std::fmod(0.618 * k, 1.0), 0.0005 + 0.009 * std::fmod(0.414 * k, 1.0),
                      0.0005 + 0.009 * std::fmod(0.732 * k, 1.0));
    c.normal = dem::Vec3(std::cos(k), std::sin(k) * 0.6, std::sin(k) * 0.8).normalized();
    c.length_m = 4e-4;
    r.cracks.push_back(c);
  }
  dem::write_cracks_csv(d + "/cracks.csv", r);
  const Outcome o = run("--cracks " + d + "/cracks.csv --strains 0.001,0.0015,0.002 --box-max 2e-3 --box-min 0.25e-3 "
                        "--keep-saturated --offsets 2 --out " + d + "/out",
                        d);
  ASSERT_EQ(o.rc, 0) << o.err;
  const json s = summary(d + "/out");
  EXPECT_EQ(s["dimension"], 3);
  EXPECT_EQ(s["count"], "discs");
  EXPECT_EQ(s["offset_grids"], 8);
  EXPECT_FALSE(fs::exists(d + "/out/crack_maps.png"));
  EXPECT_FALSE(s["table"][2]["D"].is_null());
}

TEST(CracksAppErrors, BadInputNamesTheFieldAndTheLine) {
  const std::string d = run_dir("errors");
  const std::string out = d + "/out";
  fs::create_directories(out);
  std::ofstream(out + "/summary.json") << "precious\n";  // must survive every failed run
  dem::write_cracks_csv(d + "/good.csv", hand_record(40));
  const std::string good = "--cracks " + d + "/good.csv --box-max 2e-3 --box-min 0.25e-3";  // 4 sizes
  const std::string h = "id,step,axial_strain,x_m,y_m,z_m,nx,ny,nz,length_m,mode,grain_a,grain_b\n";
  const std::string row = "1,1,0.001,0.005,0.005,0,0,1,0,4e-4,tension,1,2\n";
  auto file = [&](const std::string& name, const std::string& text) {
    std::ofstream(d + "/" + name, std::ios::binary) << text;
    return d + "/" + name;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--cracks " + file("empty.csv", ""), "no header line"},
      {"--cracks " + file("nums.csv", "# box 0 0.01 0 0.01 0 0\n" + h + row + "2,1,0.001,0.005x,0.005,0,0,1,0,4e-4,tension,1,2\n"),
       "line 4: column 'x_m': '0.005x'"},
      {"--cracks " + file("cols.csv", "id,step,axial_strain,x_m,y_m,nx,ny,mode,grain_a,grain_b\n"),
       "lacks the column 'length_m'"},
      {"--cracks " + file("none.csv", "# box 0 0.01 0 0.01 0 0\n" + h), "holds no cracks"},
      {"--cracks " + file("outside.csv", "# box 0 0.01 0 0.01 0 0\n" + h + row + "\n2,1,0.001,0.012,0.005,0,0,1,0,4e-4,shear,1,2\n"),
       "line 5: crack id 2 at (0.012, 0.005) m lies outside the specimen"},
      {"--cracks " + d + "/good.csv --box-min 2e-3 --box-max 3e-3", "holds 1 size(s); at least three are needed"},
      {"--cracks " + d + "/good.csv --box-min 1e-2 --box-max 1e-3", "'--box-min' = 0.01 m is larger than '--box-max'"},
      {"--cracks " + d + "/good.csv --box-factor 1", "'--box-factor' must be a number > 1"},
      {"--cracks " + d + "/good.csv --box-min -1", "'--box-min' must be a finite positive length"},
      {good + " --strains 0.5", "'--strains': 0.5 lies beyond the record"},
      {good + " --strains 0.001,abc", "'--strains': 'abc' is not a finite number"},
      {good + " --strains -0.001", "'--strains': -0.001 is negative"},
      {good + " --count pixels", "'--count' must be segments or centres"},
      {good + " --bonds 3", "'--bonds' 3 is smaller than the record's 8 broken bonds"},
      {good + " --stress-strain " + file("ss.csv", "step,axial_strain\n0,0\n"),
       "lacks the column 'sigma1_pa'"},
      {"--cracks " + d + "/nonexistent.csv", "cannot open crack file"},
      // The keys of issue 19's wide count and equal-damage states.
      {good + " --config " + file("c1.toml", "broken_fractions = [0.01, 1.5]\n"), "'broken_fractions' holds 1.5, not a fraction"},
      {good + " --config " + file("c2.toml", "scaling_box_factor = 1.0\n"), "'scaling_box_factor' must lie in (1, 4]"},
      {good + " --config " + file("c3.toml", "scaling_tolerance = -0.1\n"), "'scaling_tolerance' must lie in (0, 1]"},
      {good + " --config " + file("c4.toml", "scaling_box_min_m = 5e-3\nscaling_box_max_m = 1e-3\n"),
       "is not below its largest ('scaling_box_max_m'"},
  };
  for (const auto& [args, want] : cases) {
    const Outcome o = run(args + " --out " + out, d);
    EXPECT_NE(o.rc, 0) << args;
    EXPECT_NE(o.err.find(want), std::string::npos) << "expected '" << want << "' in: " << o.err;
  }
  EXPECT_EQ(slurp(out + "/summary.json"), "precious\n");
}

// Issue 21, class 5 (loading curves that cannot be) and class 2 (a box range that never ends):
// each refused naming the file or the flag that is wrong, before any counting; a state past the
// curve's last row has no stress (it is not held flat).
TEST(CracksAppErrors, LoadingCurvesThatCannotBeAndBoxRangesThatNeverEnd) {
  const std::string d = run_dir("errors_class5");
  const std::string out = d + "/out";
  fs::create_directories(out);
  std::ofstream(out + "/summary.json") << "precious\n";
  dem::write_cracks_csv(d + "/good.csv", hand_record(40));
  const std::string good = "--cracks " + d + "/good.csv --box-max 2e-3 --box-min 0.25e-3";
  auto file = [&](const std::string& name, const std::string& text) {
    std::ofstream(d + "/" + name, std::ios::binary) << text;
    return d + "/" + name;
  };
  const std::string hs = "step,axial_strain,sigma1_pa\n";
  const std::string h = "id,step,axial_strain,x_m,y_m,z_m,nx,ny,nz,length_m,mode,grain_a,grain_b\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {good + " --stress-strain " + file("back.csv", hs + "0,0,0\n10,0.004,3e7\n20,0.002,4e7\n"),
       "column 'axial_strain' runs backwards (0.004 then 0.002 at data row 3)"},
      {good + " --stress-strain " + file("one.csv", hs + "10,0.004,3e7\n"), "needs at least two rows, the file has 1"},
      {good + " --stress-strain " + file("zeros.csv", hs + "0,0,0\n0,0,0\n0,0,0\n"), "'axial_strain' never increases"},
      {"--box-max 2e-3 --box-min 0.25e-3 --cracks " +
           file("neg.csv", "# box 0 0.01 0 0.01 0 0\n" + h + "1,1,-0.001,0.005,0.005,0,0,1,0,4e-4,tension,1,2\n"),
       "neg.csv line 3: crack 1 has axial_strain -0.001, before the loading began"},
      {"--cracks " + d + "/good.csv --box-max inf", "--box-max: value inf is not a finite number"},
      {"--cracks " + d + "/good.csv --box-max nan", "--box-max: value nan is not a finite number"},
      {"--cracks " + d + "/good.csv --box-min 1e-12", "is too small for these cracks"},
      {"--cracks " + d + "/good.csv --box-min 1e-9 --box-factor 1.01", "box sizes, more than 60"},
      {good + " --strains ''", "'--strains' is empty"},
      {good + " --bonds 99999999999999999999", "--bonds"},
      {good + " --offsets 010x", "--offsets"},
  };
  for (const auto& [args, want] : cases) {
    const Outcome o = run(args + " --out " + out, d);
    EXPECT_NE(o.rc, 0) << args;
    EXPECT_NE(o.err.find(want), std::string::npos) << args << "\nexpected '" << want << "' in: " << o.err;
  }
  EXPECT_EQ(slurp(out + "/summary.json"), "precious\n");
  // The curve ends at 0.004; a crack (and a state) at 0.008 lies past it: no stress there.
  const Outcome o = run(good + " --strains 0.002,0.008 --stress-strain " +
                            file("short.csv", hs + "0,0,0\n10,0.002,3e7\n20,0.004,4e7\n") + " --out " + d + "/short",
                        d);
  ASSERT_EQ(o.rc, 0) << o.err;
  const auto t = summary(d + "/short")["table"];
  ASSERT_EQ(t.size(), 2u);
  EXPECT_NEAR(t[0]["stress_pa"].get<double>(), 3e7, 1);
  EXPECT_TRUE(t[1]["stress_pa"].is_null()) << t[1];
  EXPECT_TRUE(t[1]["sigma_bar"].is_null()) << t[1];
}
