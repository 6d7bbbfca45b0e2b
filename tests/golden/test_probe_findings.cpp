// Unit tier: the findings of a new user's probe of the depositional apps (issue "Hardening and
// speed", items 2-9), each a regression test: a clear error naming the field and a nonzero exit
// before any work, or a warning and a flag where a run ends short, and checkpoints that say which
// app wrote them and carry their own box and seed. Verification tier (tests/golden/CMakeLists.txt):
// CheckpointsCarryTheirProducerBoxAndSeed and WallClockCheckpointInterval, which compare packs of
// real runs byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "golden_util.hpp"

namespace {
const std::string kSed = SEDROCK_SEDIMENT_EXE;
const std::string kCompact = SEDROCK_COMPACT_EXE;
const std::string kDia = SEDROCK_DIAGENESIS_EXE;

using golden::Outcome;
using golden::run_capture;
using golden::write;

void expect_error(const std::string& cmd, const std::string& dir, const std::string& what) {
  const Outcome o = run_capture(cmd, dir);
  EXPECT_NE(o.rc, 0) << cmd;
  EXPECT_NE(o.err.find(what), std::string::npos) << cmd << "\nexpected '" << what << "' in: " << o.err;
}

// A small sedimentation stopped early (a checkpoint and a pack in a few hundred milliseconds).
const char* kSmall =
    "seed = 11\n[pack]\ngrains = 150\nbox_m = [0, 1.4e-3, 0, 1.4e-3, 0, 6e-3]\n"
    "[settle]\nmax_steps = 3000\n[output]\ncheckpoint_every = 1000\nprogress_every = 0\n";
}  // namespace

// Item 7: CLI values that were silently ignored; a directory as --config; an empty --out.
TEST(ProbeFindings, CommandLineValuesAreCheckedNotIgnored) {
  const std::string d = golden::run_dir("probe_cli");
  const std::string out = d + "/out";
  std::filesystem::create_directories(out);
  const std::string pack = write(d, "pack.csv", "# box 0 0.002 0 0.002 0 0.002\nid,x,y,z,r\n0,0.001,0.001,0.0003,0.0002\n");
  for (const char* a : {"--grains 0", "--grains -5"}) expect_error(kSed + " " + a + " --out " + out, d, "--grains");
  expect_error(kSed + " --seed -3 --out " + out, d, "--seed");
  for (const char* a : {"--threads 0", "--threads -1", "--threads 1000"}) {
    expect_error(kSed + " " + a + " --out " + out, d, "--threads");
    expect_error(kCompact + " --pack " + pack + " " + a + " --out " + out, d, "--threads");
    expect_error(kDia + " --pack " + pack + " " + a + " --out " + out, d, "--threads");
  }
  expect_error(kCompact + " --pack " + pack + " --reduction -0.5 --out " + out, d, "--reduction");
  for (const char* a : {"--rate 0", "--rate -2"}) expect_error(kCompact + " --pack " + pack + " " + a + " --out " + out, d, "--rate");
  expect_error(kSed + " --config " + d + " --out " + out, d, "--config");
  expect_error(kCompact + " --pack " + pack + " --config " + d + " --out " + out, d, "--config");
  expect_error(kDia + " --pack " + pack + " --config " + d + " --out " + out, d, "--config");
  expect_error(kSed + " --out ''", d, "'--out' must not be empty");
  expect_error(kDia + " --pack " + pack + " --out ''", d, "--out");
  const std::string cfg = write(d, "threads.toml", "[solver]\nthreads = 0\n");
  expect_error(kSed + " --config " + cfg + " --out " + out, d, "'solver.threads'");
}

// Items 8 and 9 (configs): nonsense values are errors naming the key.
TEST(ProbeFindings, ConfigValuesThatMadeNonsenseAreErrors) {
  const std::string d = golden::run_dir("probe_cfg");
  const std::string out = d + "/out";
  std::filesystem::create_directories(out);
  const std::vector<std::pair<std::string, std::string>> sed = {
      {"[settle]\nmax_steps = -5\n", "'settle.max_steps'"},
      {"[pack]\nmax_placement_solid_fraction = 0.0\n", "'pack.max_placement_solid_fraction'"},
      {"[settle]\ncriterion = 0.0\n", "'settle.criterion'"},
      {"[output]\nvoxel_m = 1.0\n", "larger than the region"},
      {"[output]\nvoxel_m = 1e-300\n", "GiB"},
  };
  for (std::size_t k = 0; k < sed.size(); ++k)
    expect_error(kSed + " --config " + write(d, "s" + std::to_string(k) + ".toml", sed[k].first) + " --grains 200 --out " + out,
                 d, sed[k].second);
  // A reduction larger than the pore volume allows (the pack's bulk porosity is about 0.4).
  const std::string pack =
      write(d, "pack.csv", "# box 0 0.002 0 0.002 0 0.002\nid,x,y,z,r\n0,0.0005,0.0005,0.0005,0.0004\n1,0.0015,0.0015,0.0005,0.0004\n");
  expect_error(kCompact + " --pack " + pack + " --config " + write(d, "c0.toml", "[compact]\nreduction = 0.99\n") + " --out " + out,
               d, "unreachable");
  expect_error(kCompact + " --pack " + pack + " --config " + write(d, "c1.toml", "[compact]\nmax_steps = -5\n") + " --out " + out,
               d, "'compact.max_steps'");
  expect_error(kCompact + " --pack " + pack + " --config " + write(d, "c2.toml", "[output]\nvoxel_m = 1.0\n") + " --out " + out, d,
               "'output.voxel_m'");
  expect_error(kDia + " --pack " + pack + " --clay-flakes-per-aggregate 1000000 --out " + out, d, "--clay-flakes-per-aggregate");
}

// Item 9 (pack files): ids beyond int64, two box lines, a directory; 1e-320 is a number.
TEST(ProbeFindings, PackFileEdgeCases) {
  const std::string d = golden::run_dir("probe_pack");
  const std::string out = d + "/out";
  std::filesystem::create_directories(out);
  auto compact = [&](const std::string& name, const std::string& text) {
    return kCompact + " --pack " + write(d, name, text) + " --out " + out;
  };
  expect_error(compact("id.csv", "# box 0 0.002 0 0.002 0 0.002\nid,x,y,z,r\n1e19,0.001,0.001,0.001,0.0002\n"), d, "column 'id'");
  expect_error(compact("id2.csv", "# box 0 0.002 0 0.002 0 0.002\nid,x,y,z,r\n9223372036854775808,0.001,0.001,0.001,0.0002\n"), d,
               "column 'id'");
  expect_error(compact("box2.csv", "# box 0 0.002 0 0.002 0 0.002\n# box 0 0.003 0 0.003 0 0.003\nid,x,y,z,r\n0,0.001,0.001,0.001,0.0002\n"),
               d, "a second '# box' line");
  expect_error(kCompact + " --pack " + d + " --out " + out, d, "--pack");
  // 1e-320 (a denormal) is a number: the file gets past parsing to the next check.
  const Outcome o = run_capture(compact("tiny.csv", "# box 0 0.002 0 0.002 0 0.002\nid,x,y,z,r\n0,0.001,0.001,1e-320,0.0002\n"), d);
  EXPECT_EQ(o.err.find("not a finite number"), std::string::npos) << o.err;
}

// Items 2 and 3: a checkpoint says which app wrote it; a resumed sedimentation takes the box and
// seed from its checkpoint, not from the command line.
TEST(ProbeFindings, CheckpointsCarryTheirProducerBoxAndSeed) {
  const std::string d = golden::run_dir("probe_ckpt");
  const std::string cfg = write(d, "small.toml", kSmall);
  const std::string sed = d + "/sed";
  std::filesystem::remove_all(sed);
  const Outcome first = run_capture(kSed + " --config " + cfg + " --threads 1 --out " + sed, d);
  ASSERT_EQ(first.rc, 0) << first.err;
  ASSERT_TRUE(std::filesystem::exists(sed + "/checkpoint.bin"));
  expect_error(kCompact + " --pack " + sed + "/pack.csv --resume " + sed + "/checkpoint.bin --out " + d + "/cmp", d,
               "was written by 'sedrock-sediment', not by 'sedrock-compact'");
  // Resumed with another grain count and seed on the command line: the checkpoint's win.
  const std::string again = d + "/again";
  std::filesystem::remove_all(again);
  const Outcome r = run_capture(kSed + " --config " + cfg + " --grains 400 --seed 9 --threads 1 --out " + again + " --resume " + sed +
                                    "/checkpoint.bin", d);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("the checkpoint's seed 11 is used"), std::string::npos) << r.err;
  const auto s1 = golden::read_summary(sed), s2 = golden::read_summary(again);
  EXPECT_EQ(s2.at("seed"), s1.at("seed"));
  auto box_line = [](const std::string& path) {
    std::istringstream in(golden::slurp(path));
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("# box", 0) == 0) return line;
    return std::string();
  };
  EXPECT_EQ(box_line(again + "/pack.csv"), box_line(sed + "/pack.csv"));
  EXPECT_EQ(golden::slurp(again + "/pack.csv"), golden::slurp(sed + "/pack.csv"));
}

// Item 4: a diverging run (--force, a time step far above the limit) stops within a few steps
// with an error (non-finite state, or grains that jumped through a wall), and the pack already on
// disk is kept.
TEST(ProbeFindings, DivergenceStopsTheRunAndKeepsTheLastGoodOutput) {
  const std::string d = golden::run_dir("probe_nan");
  const std::string out = d + "/out";
  golden::earlier_run_folder(out, "sedrock-sediment", {{"pack.csv", "precious\n"}});
  const std::string base = "seed = 11\n[pack]\ngrains = 150\nbox_m = [0, 1.4e-3, 0, 1.4e-3, 0, 6e-3]\n"
                           "[settle]\nmax_steps = 200000\n[output]\ncheckpoint_every = 0\nprogress_every = 0\n";
  // 5x and 160x the stability limit sqrt(m_min/Kn) = 6.2e-6 s.
  const Outcome o = run_capture(kSed + " --config " + write(d, "nan.toml", base + "[solver]\ndt_s = 3e-5\n") +
                                    " --force --threads 1 --out " + out, d);
  EXPECT_NE(o.rc, 0);
  auto stopped = [](const std::string& err) {
    return err.find("no longer finite") != std::string::npos || err.find("passed through a wall") != std::string::npos;
  };
  EXPECT_TRUE(stopped(o.err)) << o.err;
  EXPECT_EQ(golden::slurp(out + "/pack.csv"), "precious\n");
  const Outcome t = run_capture(kSed + " --config " + write(d, "jump.toml", base + "[solver]\ndt_s = 1e-3\n") +
                                    " --force --threads 1 --out " + out, d);
  EXPECT_NE(t.rc, 0);
  EXPECT_TRUE(stopped(t.err)) << t.err;
  EXPECT_EQ(golden::slurp(out + "/pack.csv"), "precious\n");
}

// Resource limits: a run that would need more memory than the machine has is refused before it
// allocates, with the estimate; a box no number of these grains could cover is an error.
TEST(ProbeFindings, RunsTooLargeForTheMachineAreRefusedBeforeAllocating) {
  const std::string d = golden::run_dir("probe_resources");
  const std::string out = d + "/out";
  const std::string huge = write(d, "huge.toml", "[pack]\ngrains = 1000000000\n");
  const Outcome o = run_capture(kSed + " --config " + huge + " --out " + out, d);
  EXPECT_NE(o.rc, 0);
  EXPECT_NE(o.err.find("'pack.grains' = 1e+09 grains would need about"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("GiB"), std::string::npos) << o.err;
  const std::string km = write(d, "km.toml", "[pack]\nbox_m = [0, 1000, 0, 1000, 0, 6e-3]\n");
  expect_error(kSed + " --config " + km + " --out " + out, d, "do not cover the floor");
  EXPECT_FALSE(std::filesystem::exists(out + "/summary.json"));
}

// A wall-clock checkpoint interval beside the step interval (config key and flag).
TEST(ProbeFindings, WallClockCheckpointInterval) {
  const std::string d = golden::run_dir("probe_wall_checkpoint");
  const std::string cfg = write(d, "long.toml",
                                "seed = 11\n[pack]\ngrains = 150\nbox_m = [0, 1.4e-3, 0, 1.4e-3, 0, 6e-3]\n"
                                "[settle]\ncriterion = 1e-12\nmax_steps = 60000\n[output]\nprogress_every = 0\n");
  // The step interval is switched off, so that only the wall clock can write a checkpoint.
  const std::string off = d + "/off", wall = d + "/wall";
  ASSERT_EQ(run_capture(kSed + " --config " + cfg + " --threads 1 --checkpoint-every 0 --out " + off, d).rc, 0);
  EXPECT_FALSE(std::filesystem::exists(off + "/checkpoint.bin"));
  ASSERT_EQ(run_capture(kSed + " --config " + cfg + " --threads 1 --checkpoint-every 0 --checkpoint-every-wall-s 0.05 --out " + wall, d).rc, 0);
  EXPECT_TRUE(std::filesystem::exists(wall + "/checkpoint.bin"));
  // A checkpoint never changes the state: the packs are the same byte for byte.
  EXPECT_EQ(golden::slurp(off + "/pack.csv"), golden::slurp(wall + "/pack.csv"));
  expect_error(kSed + " --checkpoint-every-wall-s -2 --out " + d + "/x", d, "--checkpoint-every-wall-s");
  const std::string bad = write(d, "bad.toml", "[output]\ncheckpoint_every_wall_s = nan\n");
  expect_error(kSed + " --config " + bad + " --out " + d + "/x", d, "'output.checkpoint_every_wall_s'");
  expect_error(kCompact + " --pack " + off + "/pack.csv --checkpoint-every-wall-s -2 --out " + d + "/x", d,
               "--checkpoint-every-wall-s");
}
