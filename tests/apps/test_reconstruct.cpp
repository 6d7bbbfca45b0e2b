// sedrock-reconstruct, the whole chain in one process, at a small scale (500 grains with
// periodic sides, the diagenesis layer at 10 µm): killed with SIGKILL during compaction and
// resumed, it ends with the same final image, byte for byte, as an uninterrupted run; stages that
// disagree, unknown keys and bad --resume folders are clear errors that keep what is on disk.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "process_util.hpp"

namespace fs = std::filesystem;
using namespace process_util;

namespace {

const std::string kReconstruct = SEDROCK_RECONSTRUCT_EXE;
const std::string kRunDir = SEDROCK_APPS_RUN_DIR;

// 500 grains in a periodic 0.95 mm footprint (about 60,000 settling steps and 120,000 compaction
// steps), cement solved for 18% after 2% lining clay, images at 10 µm; checkpoints every 20,000 steps.
const char* const kSmallChain =
    "seed = 3\n[pack]\nperiodic_sides = true\n[output]\nprogress_every = 0\ncheckpoint_every = 20000\n"
    "[diagenesis]\nvoxel_m = 10e-6\ntarget_porosity = 0.18\n[diagenesis.clay]\nlining_fraction = 0.02\n";

std::string write_config(const std::string& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

nlohmann::json summary(const std::string& dir) { return nlohmann::json::parse(slurp(dir + "/summary.json")); }

}  // namespace

TEST(Reconstruct, KilledDuringCompactionResumesToTheSameFinalImage) {
  const std::string base = kRunDir + "/reconstruct_kill";
  fs::remove_all(base);
  const std::string cfg = write_config(base, "chain.toml", kSmallChain);
  const std::string ref = base + "/ref", cut = base + "/cut";
  const std::vector<std::string> run = {kReconstruct, "--config", cfg, "--grains", "500", "--threads", "2"};
  auto with_out = [&](const std::string& out) {
    auto a = run;
    a.insert(a.end(), {"--out", out});
    return a;
  };
  ASSERT_EQ(wait_exit(spawn(with_out(ref), base + "/ref.log")), 0) << slurp(base + "/ref.log");
  const auto s = summary(ref);
  // Every stage reports its porosity in the one region, the last as porosity_final.
  EXPECT_GT(s["porosity_sediment"].get<double>(), s["porosity_compact"].get<double>());
  EXPECT_GT(s["porosity_compact"].get<double>(), s["porosity_cement"].get<double>());
  EXPECT_GT(s["porosity_cement"].get<double>(), s["porosity_clay"].get<double>());
  EXPECT_EQ(s["porosity_final"], s["porosity_clay"]);
  // κ solved so that cement then clay end at 18%: the clay is exact to a voxel, the cement to
  // the solver's tolerance (CementUnit.SolvedKappaHitsTargetAndUnreachableTargetsAreErrors: 0.002).
  EXPECT_NEAR(s["porosity_final"].get<double>(), 0.18, 0.002);
  EXPECT_TRUE(s["kappa_solved"].get<bool>());
  EXPECT_EQ(s["stages"].size(), 4u);
  for (const char* k : {"connected_porosity", "specific_surface_per_m", "s2", "seed", "version", "wall_seconds_stages"})
    EXPECT_TRUE(s.contains(k)) << k;
  for (const char* f : {"1-sediment/section_xz.png", "2-compact/section_xz.png", "3-cement/labels.vdb",
                        "4-clay/labels.tif", "4-clay/section_xy.png"})
    EXPECT_TRUE(fs::is_regular_file(ref + "/" + f)) << f;

  // The same run, killed once the compaction has written a checkpoint, then resumed.
  const auto t0 = fs::file_time_type::clock::now();
  const pid_t pid = spawn(with_out(cut), base + "/cut.log");
  ASSERT_GT(pid, 0);
  const std::string ckpt = cut + "/2-compact/checkpoint.bin";
  bool have = false;
  for (int k = 0; k < 30000 && !have; ++k) {
    std::error_code ec;
    have = fs::exists(ckpt, ec) && fs::last_write_time(ckpt, ec) >= t0;
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) FAIL() << "the chain ended before its compaction checkpoint: " << slurp(base + "/cut.log");
    if (!have) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(have) << slurp(base + "/cut.log");
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  wait_exit(pid);
  ASSERT_FALSE(fs::exists(cut + "/2-compact/summary.json"));  // killed during compaction
  ASSERT_TRUE(fs::exists(cut + "/1-sediment/summary.json"));
  ASSERT_EQ(wait_exit(spawn({kReconstruct, "--out", cut, "--resume"}, base + "/resume.log")), 0) << slurp(base + "/resume.log");
  EXPECT_NE(slurp(base + "/resume.log").find("complete, skipped"), std::string::npos);
  EXPECT_EQ(slurp(cut + "/2-compact/pack.csv"), slurp(ref + "/2-compact/pack.csv"));
  EXPECT_EQ(slurp(cut + "/4-clay/labels.tif"), slurp(ref + "/4-clay/labels.tif"));
  EXPECT_EQ(summary(cut)["porosity_final"], s["porosity_final"]);
  EXPECT_EQ(summary(cut)["kappa"], s["kappa"]);

  // A finished run resumed again does nothing but rebuild its summary from the stages.
  const std::string image = slurp(cut + "/4-clay/labels.tif");
  ASSERT_EQ(wait_exit(spawn({kReconstruct, "--out", cut, "--resume"}, base + "/again.log")), 0) << slurp(base + "/again.log");
  EXPECT_EQ(slurp(cut + "/4-clay/labels.tif"), image);

  // A missing stage input on --resume is named, and nothing is rewritten.
  fs::remove(cut + "/3-cement/labels.vdb");
  fs::remove(cut + "/4-clay/summary.json");
  EXPECT_EQ(wait_exit(spawn({kReconstruct, "--out", cut, "--resume"}, base + "/missing.log")), 2);
  EXPECT_NE(slurp(base + "/missing.log").find("labels.vdb"), std::string::npos) << slurp(base + "/missing.log");
  EXPECT_EQ(slurp(cut + "/4-clay/labels.tif"), image);
  EXPECT_TRUE(temporaries(cut + "/2-compact").empty());
}

TEST(Reconstruct, StagesThatDisagreeStopTheChainAndKeepTheEarlierStages) {
  // A target porosity above what the compaction leaves: found once the compaction has run; the
  // sediment and compaction outputs stay, the error names the key.
  const std::string base = kRunDir + "/reconstruct_disagree";
  fs::remove_all(base);
  const std::string cfg = write_config(base, "chain.toml",
                                       "seed = 3\n[pack]\nperiodic_sides = true\n[output]\nprogress_every = 0\n"
                                       "[diagenesis]\nvoxel_m = 10e-6\ntarget_porosity = 0.35\n");
  const std::string out = base + "/out";
  EXPECT_EQ(wait_exit(spawn({kReconstruct, "--config", cfg, "--grains", "500", "--threads", "2", "--out", out},
                            base + "/log")),
            2);
  const std::string log = slurp(base + "/log");
  EXPECT_NE(log.find("'diagenesis.target_porosity'"), std::string::npos) << log;
  EXPECT_TRUE(fs::is_regular_file(out + "/1-sediment/pack.csv"));
  EXPECT_TRUE(fs::is_regular_file(out + "/2-compact/summary.json"));
  EXPECT_FALSE(fs::exists(out + "/3-cement/summary.json"));
}

TEST(ReconstructErrors, BadConfigsAndFoldersAreRefusedBeforeAnythingRuns) {
  const std::string base = kRunDir + "/reconstruct_errors";
  fs::remove_all(base);
  auto expect_refused = [&](const std::string& name, const std::string& text, const std::vector<std::string>& extra,
                            const std::string& what) {
    const std::string cfg = write_config(base, name + ".toml", text);
    std::vector<std::string> args = {kReconstruct, "--config", cfg, "--out", base + "/" + name};
    args.insert(args.end(), extra.begin(), extra.end());
    const int rc = wait_exit(spawn(args, base + "/" + name + ".log"));
    const std::string log = slurp(base + "/" + name + ".log");
    EXPECT_NE(rc, 0) << name;
    EXPECT_NE(log.find(what), std::string::npos) << name << ": " << log;
    EXPECT_FALSE(fs::exists(base + "/" + name + "/run.json")) << name;  // nothing started
  };
  expect_refused("unknown_stage_key", "[compact]\nreducton = 0.2\n", {}, "'compact.reducton'");
  expect_refused("unknown_diagenesis_key", "[diagenesis]\nkapa = 0.4\n", {}, "'diagenesis.kapa'");
  expect_refused("old_unit_free_key", "[diagenesis]\nvoxel = 5e-6\n", {}, "'diagenesis.voxel_m'");
  expect_refused("clay_fills_all", "[diagenesis.clay]\nlining_fraction = 0.6\nfilling_fraction = 0.5\n", {}, "clay");
  expect_refused("bad_region", "[diagenesis]\nregion = \"middle\"\n", {}, "must be layer, paper_region or pack");
  expect_refused("negative_radius", "[sizes]\nr_min_m = -1e-4\n", {}, "r_min");
  expect_refused("two_seeds", "[diagenesis]\nseed = 4\n", {}, "'diagenesis.seed'");
  // The rock's own test: its keys are checked with the others, whether or not it runs.
  expect_refused("triaxial_size", "[triaxial]\nsize_m = [1e-3, 2e-3]\n", {}, "'triaxial.size_m'");
  expect_refused("triaxial_cement_at", "[triaxial]\ncement_at = \"later\"\n", {"--test", "triaxial"}, "'triaxial.cement_at'");
  expect_refused("triaxial_unknown", "[triaxial]\nconfining_pa = 1e6\n", {}, "'triaxial.confining_pa'");
  expect_refused("triaxial_p3", "[triaxial]\nconfining_stress_pa = -1\n", {}, "'triaxial.confining_stress_pa'");
  expect_refused("test_value", "test = \"uniaxial\"\n", {}, "'test'");
  expect_refused("test_flag", "", {"--test", "uniaxial"}, "--test");

  // The built-in default (the paper's case at full scale) is a valid config; a dry run writes nothing.
  const std::string dry = base + "/dry";
  EXPECT_EQ(wait_exit(spawn({kReconstruct, "--out", dry, "--dry-run"}, base + "/dry.log")), 0) << slurp(base + "/dry.log");
  EXPECT_FALSE(fs::exists(dry));

  // --resume needs a run, and takes no new options.
  const std::string empty = base + "/empty";
  fs::create_directories(empty);
  EXPECT_EQ(wait_exit(spawn({kReconstruct, "--out", empty, "--resume"}, base + "/r1.log")), 2);
  EXPECT_NE(slurp(base + "/r1.log").find("run.json"), std::string::npos);
  const std::string held = base + "/held";
  fs::create_directories(held);
  std::ofstream(held + "/run.json") << "{}";
  EXPECT_EQ(wait_exit(spawn({kReconstruct, "--out", held, "--resume", "--seed", "4"}, base + "/r2.log")), 2);
  EXPECT_NE(slurp(base + "/r2.log").find("'--seed'"), std::string::npos);
  EXPECT_EQ(wait_exit(spawn({kReconstruct, "--out", held, "--resume", "--test", "triaxial"}, base + "/r2t.log")), 2);
  EXPECT_NE(slurp(base + "/r2t.log").find("'--test'"), std::string::npos);
  EXPECT_EQ(wait_exit(spawn({kReconstruct, "--out", held, "--resume"}, base + "/r3.log")), 2);
  EXPECT_NE(slurp(base + "/r3.log").find("not a sedrock-reconstruct run record"), std::string::npos);
  // A fresh run into a folder that holds one is refused; the folder is untouched.
  EXPECT_EQ(wait_exit(spawn({kReconstruct, "--out", held}, base + "/r4.log")), 2);
  EXPECT_NE(slurp(base + "/r4.log").find("already holds a run"), std::string::npos);
  EXPECT_EQ(slurp(held + "/run.json"), "{}");
}
