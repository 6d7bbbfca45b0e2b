// Unit tier: sedrock-biaxial refuses bad input before any work, with a message naming the field and
// a nonzero exit, and leaves what is already in --out untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "golden_util.hpp"

namespace {
const std::string kBiaxial = SEDROCK_BIAXIAL_EXE;

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}
using golden::slurp;
}  // namespace

TEST(BiaxialErrors, BadInputNamesTheFieldAndKeepsTheOutputFolder) {
  const std::string d = golden::run_dir("errors_biaxial");
  const std::string out = d + "/out";
  golden::earlier_run_folder(out, "sedrock-biaxial", {{"summary.json", "precious\n"}});
  // A specimen pack with a grain out of its box, and one with two grains overlapping by half a radius.
  const std::string outside = write(d, "outside.csv", "# box 0 0.01 0 0.01 0 0\nid,x,y,r\n0,0.005,0.005,0.0002\n1,0.0099,0.005,0.0002\n");
  const std::string overlap = write(d, "overlap.csv", "# box 0 0.01 0 0.01 0 0\nid,x,y,r\n0,0.005,0.005,0.0002\n1,0.0053,0.005,0.0002\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--config " + write(d, "c0.toml", "[bonds]\nnormal_strength_sd_pa = -1.0\n"), "'bonds.normal_strength_sd_pa'"},
      {"--config " + write(d, "c1.toml", "[bonds]\nshear_strength_mean_pa = -5.0\n"), "'bonds.shear_strength_mean_pa'"},
      {"--config " + write(d, "c2.toml", "[test]\nconfining_stress_pa = 0.0\n"), "'test.confining_stress_pa'"},
      {"--config " + write(d, "c3.toml", "[test]\nstrain_rat = 1.0\n"), "unknown config key 'test.strain_rat'"},
      {"--config " + write(d, "c4.toml", "[specimen]\nr_min_m = 0.3e-3\n"), "'specimen.r_min_m' > 'specimen.r_max_m'"},
      {"--config " + write(d, "c5.toml", "[material]\nfriction = nan\n"), "'material.friction'"},
      {"--scale 0.05", "too small for its grains"},
      {"--specimen " + outside, "lies outside the box"},
      {"--specimen " + overlap, "overlap by"},
      {"--confining-stress -1", "--confining-stress"},
      {"--rate 5000", "far too fast"},
      {"--genesis " + outside + " --specimen " + outside, "exclude each other"},
      {"--genesis " + outside, "no genesis.json beside"},
      {"--config " + write(d, "c6.toml", "[specimen]\njam_growth = 0.0\n"), "'jam_growth'"},
      // Resource limits: a kilometre-wide 3D box (grains from the solid fraction) is refused with
      // the memory it would need; 12,130 disks in a kilometre-wide 2D box cannot fill it.
      {"--dim 3 --config " + write(d, "c7.toml", "[specimen]\nwidth_m = 1000.0\n"), "GiB of memory"},
      {"--config " + write(d, "c8.toml", "[specimen]\nwidth_m = 1000.0\n"), "fill only"},
      {"--checkpoint-every-wall-s -1", "--checkpoint-every-wall-s"},
      // The sensitivity study's keys: friction on the platens, strengths drawn again on a saved specimen.
      {"--config " + write(d, "c10.toml", "[test]\nplaten_friction = -0.1\n"), "'test.platen_friction'"},
      {"--config " + write(d, "c11.toml", "[bonds]\nredraw = true\n"), "'bonds.redraw'"},
      {"--config " + write(d, "c9.toml", "[output]\ncheckpoint_every_wall_s = -3.0\n"), "'output.checkpoint_every_wall_s'"},
  };
  for (const auto& [args, expect] : cases) {
    const std::string log = d + "/stderr.txt";
    const int rc = golden::run(kBiaxial + " " + args + " --out " + out + " 2> " + log);
    EXPECT_NE(rc, 0) << args;
    const std::string err = slurp(log);
    EXPECT_NE(err.find(expect), std::string::npos) << "expected '" << expect << "' in: " << err;
  }
  EXPECT_EQ(slurp(out + "/summary.json"), "precious\n");
}
