// Unit tier: the apps reject bad input with a clear message naming the field and a nonzero exit,
// and leave what is already on disk untouched.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "golden_util.hpp"

namespace {
const std::string kSed = SEDROCK_SEDIMENT_EXE;
const std::string kCompact = SEDROCK_COMPACT_EXE;

using golden::Outcome;
using golden::run_capture;
using golden::write;
}  // namespace

TEST(AppErrors, SedimentConfigErrorsNameTheField) {
  const std::string d = golden::run_dir("errors_sed");
  const std::string out = d + "/out";
  golden::earlier_run_folder(out, "sedrock-sediment", {{"pack.csv", "precious\n"}});  // must survive every failed run
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[settle]\ncritrion = 0.01\n", "unknown config key 'settle.critrion'"},
      {"[sizes]\nr_min_m = 0.2e-3\nr_max_m = 0.1e-3\n", "r_min_m > r_max_m"},
      {"[sizes]\nr_min_m = -1.0\n", "'r_min_m'"},
      {"[pack]\ngrains = 200000\n", "more grains than fit"},
      {"[material]\nkn_N_m = 8.0e10\n", "'dt_s'"},
      {"[material]\nfriction = nan\n", "'material.friction'"},
      {"[pack]\ngrains = 3.5\n", "'pack.grains'"},
      {"[settle\n", "line 1"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string cfg = write(d, "c" + std::to_string(k) + ".toml", cases[k].first);
    const Outcome o = run_capture(kSed + " --config " + cfg + " --grains 200 --out " + out, d);
    EXPECT_NE(o.rc, 0) << cases[k].first;
    EXPECT_NE(o.err.find(cases[k].second), std::string::npos) << "expected '" << cases[k].second << "' in: " << o.err;
  }
  std::ifstream f(out + "/pack.csv");
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "precious");
}

TEST(AppErrors, CompactRejectsBadPackFiles) {
  const std::string d = golden::run_dir("errors_compact");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"x,y,z,r\n0.001,0.001,0.001,-1e-4\n", "'r'"},
      {"x,y,z,r\n0.001,0.001,0.001,1e-4\n0.002,0.002\n", "line 3"},
      {"x,y,z,r\n0.001,0.001,0.001,inf\n", "'r'"},
      {std::string("x,y,z,r\n\x7f\x45\x4c\x46\0\0", 14), "binary"},
      {"# box 0 0.001 0 0.001 0 0.001\nx,y,z,r\n0.0005,0.0005,0.0005,0.0005\n", "as large as the box"},
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string pack = write(d, "p" + std::to_string(k) + ".csv", cases[k].first);
    const Outcome o = run_capture(kCompact + " --pack " + pack + " --out " + d + "/out", d);
    EXPECT_NE(o.rc, 0);
    EXPECT_NE(o.err.find(cases[k].second), std::string::npos) << "expected '" << cases[k].second << "' in: " << o.err;
  }
  const Outcome o = run_capture(kCompact + " --pack " + d + "/p0.csv --reduction 1.5 --out " + d + "/out", d);
  EXPECT_NE(o.rc, 0);
  EXPECT_NE(o.err.find("--reduction"), std::string::npos) << o.err;
}
