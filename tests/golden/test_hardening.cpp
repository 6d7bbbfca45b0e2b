// Unit tier: the classes of bad input of issue 21 ("the newer apps, hardened like the old"), one
// test a class, each with the examples the issue gives. Every case must stop with a nonzero exit
// and an error that names the flag or config key, before any work; what is in --out survives.
// Class 5 (loading curves and box ranges of sedrock-cracks) is in tests/apps/test_cracks_app.cpp.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "golden_util.hpp"

namespace {
namespace fs = std::filesystem;
const std::string kSed = SEDROCK_SEDIMENT_EXE;
const std::string kCompact = SEDROCK_COMPACT_EXE;
const std::string kDia = SEDROCK_DIAGENESIS_EXE;
const std::string kRec = SEDROCK_RECONSTRUCT_EXE;
const std::string kBiax = SEDROCK_BIAXIAL_EXE;
const std::string kCal = SEDROCK_CALIBRATE_EXE;
const std::string kCracks = SEDROCK_CRACKS_EXE;
const std::string kFlow = SEDROCK_FLOW_EXE;
const std::string kFig8 = SEDROCK_FIG8_EXE;

using golden::Outcome;
using golden::run_capture;
using golden::slurp;
using golden::write;

void expect_error(const std::string& cmd, const std::string& dir, const std::string& what) {
  const Outcome o = run_capture(cmd, dir);
  EXPECT_NE(o.rc, 0) << cmd;
  EXPECT_NE(o.err.find(what), std::string::npos) << cmd << "\nexpected '" << what << "' in: " << o.err;
}

/// An earlier run's output folder (of `writer`), holding a file that no failed run may touch.
std::string precious_out(const std::string& d, const std::string& writer = "sedrock-biaxial") {
  const std::string out = d + "/out";
  golden::earlier_run_folder(out, writer, {{"summary.json", "precious\n"}});
  return out;
}

const char* kPack = "# box 0 0.002 0 0.002 0 0.002\nid,x,y,z,r\n0,0.0005,0.0005,0.0005,0.0004\n1,0.0015,0.0015,0.0005,0.0004\n";
}  // namespace

// Class 1: NaN (and inf) on the command line passed CLI11's range validators and was then
// replaced by the config's value. Now every FLOAT option of every app refuses it, naming the flag.
TEST(Hardening, Class1NanOnTheCommandLineIsRefusedNamingTheFlag) {
  const std::string d = golden::run_dir("hardening_nan");
  const std::string out = precious_out(d);
  const std::string pack = write(d, "pack.csv", kPack);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {kBiax + " --confining-stress nan", "--confining-stress: value nan is not a finite number"},
      {kBiax + " --scale nan", "--scale: value nan is not a finite number"},
      {kBiax + " --rate inf", "--rate: value inf is not a finite number"},
      {kBiax + " --max-strain nan", "--max-strain"},
      {kCompact + " --pack " + pack + " --reduction nan", "--reduction: value nan is not a finite number"},
      {kCompact + " --pack " + pack + " --rate nan", "--rate: value nan"},
      {kCal + " --target-e 1e10 --target-peak 1e8 --kn0 nan", "--kn0: value nan is not a finite number"},
      {kCal + " --target-e nan --target-peak 1e8", "--target-e: value nan"},
      {kSed + " --checkpoint-every-wall-s nan", "--checkpoint-every-wall-s: value nan"},
      {kDia + " --pack " + pack + " --voxel nan", "--voxel: value nan"},
      {kDia + " --pack " + pack + " --zeta -inf", "--zeta: value -inf"},
      {kFlow + " --pack " + pack + " --voxel nan", "--voxel: value nan"},
      {kCracks + " --cracks " + pack + " --box-min nan", "--box-min: value nan"},
  };
  for (const auto& [cmd, want] : cases) expect_error(cmd + " --out " + out, d, want);
  EXPECT_EQ(slurp(out + "/summary.json"), "precious\n");
}

// Class 4: a value the user gave is used as given or refused, never replaced or wrapped.
TEST(Hardening, Class4SentinelsAndWrapping) {
  const std::string d = golden::run_dir("hardening_sentinels");
  const std::string out = precious_out(d);
  const std::vector<std::pair<std::string, std::string>> cases = {
      // A negative seating stress was replaced by 1% of P3.
      {kBiax + " --config " + write(d, "seat.toml", "[specimen]\nseating_stress_pa = -1.0\n"), "'specimen.seating_stress_pa'"},
      // seed = -5 became 18446744073709551611.
      {kSed + " --config " + write(d, "seed.toml", "seed = -5\n"), "'seed' must be a whole number >= 0, got -5"},
      {kBiax + " --config " + write(d, "seed2.toml", "seed = -5\n"), "'seed' must be >= 0, got -5"},
      // An integer beyond int64 was clamped to its maximum; a negative one wrapped as unsigned.
      {kCracks + " --cracks x.csv --bonds 99999999999999999999", "--bonds: value 99999999999999999999 is out of range"},
      {kSed + " --grains 99999999999999999999", "--grains: value 99999999999999999999 is out of range"},
      {kDia + " --pack x.csv --seed -5", "--seed: value -5 must not be negative"},
      // 0x10 was read as 16 and 1e3 as 1000 by the integer options.
      {kSed + " --grains 0x10", "--grains: value '0x10' is not a whole number in decimal digits"},
  };
  for (const auto& [cmd, want] : cases) expect_error(cmd + " --out " + out, d, want);
  EXPECT_EQ(slurp(out + "/summary.json"), "precious\n");
}

// Class 7: a pack that contradicts itself (a centre outside its own box on a walled axis, or
// outside [x0, x1) on a periodic one; an id twice) is refused by the one pack reader every stage
// uses, naming the file, the line and the grain.
TEST(Hardening, Class7PacksThatContradictThemselves) {
  const std::string d = golden::run_dir("hardening_packs");
  const std::string out = precious_out(d);
  const std::string h = "id,x,y,z,r\n0,0.0005,0.0005,0.0005,0.0004\n";
  const std::string outside = write(d, "outside.csv", "# box 0 0.002 0 0.002 0 0.002\n" + h + "1,0.0015,0.0015,0.0031,0.0004\n");
  const std::string per = write(d, "per.csv", "# box 0 0.002 0 0.002 0 0.002\n# periodic x y\n" + h + "1,0.0021,0.0015,0.0005,0.0004\n");
  const std::string twice = write(d, "twice.csv", "# box 0 0.002 0 0.002 0 0.002\n" + h + "0,0.0015,0.0015,0.0005,0.0004\n");
  for (const std::string& app : {kDia, kCompact, kFlow + " --voxel 2e-5"}) {
    expect_error(app + " --pack " + outside + " --out " + out, d,
                 "outside.csv line 4: grain 1: centre z = 0.0031 m lies outside the '# box' (0 .. 0.002 m along z, a walled axis)");
    expect_error(app + " --pack " + per + " --out " + out, d, "per.csv line 5: grain 1: centre x = 0.0021 m lies outside the '# box'");
    expect_error(app + " --pack " + twice + " --out " + out, d, "twice.csv line 4: column 'id': grain id 0 repeats the id of line 3");
  }
  EXPECT_EQ(slurp(out + "/summary.json"), "precious\n");
}

// Class 8: a config key given with its own flag was "unknown" (the key went unread when the flag
// won); a tool without an option parser wrote a PNG named --help.
TEST(Hardening, Class8AKeyWithItsFlagAndHelpIsHelp) {
  const std::string d = golden::run_dir("hardening_keys");
  fs::remove_all(d + "/rec");
  Outcome o = run_capture(kRec + " --dry-run --test none --flow --config " +
                              write(d, "rec.toml", "test = \"triaxial\"\n[flow]\nenabled = false\n") + " --out " + d + "/rec",
                          d);
  EXPECT_EQ(o.rc, 0) << o.err;
  EXPECT_EQ(o.err.find("unknown config key"), std::string::npos) << o.err;
  // The config's value is still checked when the flag overrides it.
  expect_error(kRec + " --dry-run --test none --config " + write(d, "rec2.toml", "test = 5\n") + " --out " + d + "/rec", d,
               "config key 'test' must be a string");
  fs::remove_all(d + "/rec");  // --dry-run writes nothing
  // Class 3: --dry-run finds an --out it could never create (under a file), creating nothing.
  write(d, "a-file", "x");
  expect_error(kRec + " --dry-run --out " + d + "/a-file/out", d, "cannot be created: '");
  EXPECT_EQ(slurp(d + "/a-file"), "x");
  o = run_capture(kFig8 + " --help", d);
  EXPECT_EQ(o.rc, 0) << o.err;
  EXPECT_FALSE(fs::exists("--help"));
  EXPECT_FALSE(fs::exists(d + "/--help"));
  expect_error(kFig8 + " --seed 3", d, "--seed");
}

// Class 2: inputs that imply unbounded work are refused before the work (the box counting's
// bound is in CracksAppErrors.LoadingCurvesThatCannotBeAndBoxRangesThatNeverEnd).
TEST(Hardening, Class2RunsThatWouldNeverEndAreRefusedFirst) {
  const std::string d = golden::run_dir("hardening_unbounded");
  const std::string out = precious_out(d);
  // A confining stress of 1e300 Pa never converged and nothing said so.
  expect_error(kBiax + " --confining-stress 1e300 --out " + out, d, "more than 5% of the contact modulus");
  // A sampling interval of 10^12 steps let the loading run past its target strain.
  expect_error(kBiax + " --config " + write(d, "sample.toml", "[test]\nsample_every = 1000000000000\n") + " --out " + out, d,
               "'test.sample_every' = 1000000000000 steps: the loading reaches axial strain 0.008");
  EXPECT_EQ(slurp(out + "/summary.json"), "precious\n");
}

// Class 6: an output folder holds one run's files. It is locked while a run writes; a folder
// holding files no sedrock run wrote is refused; a new run into a finished run's folder removes,
// once its own summary is written, the earlier files it did not write again, and says so; a
// refused command line creates no folder.
TEST(Hardening, Class6OutputFoldersHoldOneRun) {
  const std::string d = golden::run_dir("hardening_folders");
  const std::string small = "seed = 11\n[pack]\ngrains = 150\nbox_m = [0, 1.4e-3, 0, 1.4e-3, 0, 6e-3]\n"
                            "[settle]\nmax_steps = 3000\n[output]\nprogress_every = 0\ncheckpoint_every = 1000\n";
  const std::string cfg = write(d, "small.toml", small);
  const std::string snaps = write(d, "snaps.toml", small + "snapshot_every = 1000\n");
  const std::string out = d + "/out";
  fs::remove_all(out);
  // A folder of someone else's files.
  fs::create_directories(out);
  write(out, "notes.txt", "mine\n");
  expect_error(kSed + " --config " + cfg + " --out " + out, d, "is not a sedrock run's folder");
  EXPECT_EQ(slurp(out + "/notes.txt"), "mine\n");
  fs::remove(out + "/notes.txt");
  // A first run with snapshots, then one without: the snapshots go, and the run says so.
  Outcome o = run_capture(kSed + " --config " + snaps + " --out " + out, d);
  ASSERT_EQ(o.rc, 0) << o.err;
  ASSERT_TRUE(fs::exists(out + "/snapshot_1000.vtp"));
  ASSERT_TRUE(fs::exists(out + "/.sedrock-run.json"));
  const std::string manifest = slurp(out + "/.sedrock-run.json");
  EXPECT_NE(manifest.find("\"complete\": true"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"snapshot_1000.vtp\""), std::string::npos) << manifest;
  o = run_capture(kSed + " --config " + cfg + " --out " + out, d);
  ASSERT_EQ(o.rc, 0) << o.err;
  EXPECT_NE(o.err.find("note: removed"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out + "/snapshot_1000.vtp"));
  EXPECT_TRUE(fs::exists(out + "/pack.csv"));
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
  // Another app's folder is not this app's to replace: its files may be this run's inputs.
  expect_error(kCompact + " --pack " + out + "/pack.csv --out " + out, d,
               "holds the files of a sedrock-sediment run, not a sedrock-compact run's");
  EXPECT_TRUE(fs::exists(out + "/pack.csv"));
  // A file the manifest does not list stops the next run, and stays.
  write(out, "extra.png", "x");
  expect_error(kSed + " --config " + cfg + " --out " + out, d, "'extra.png' is not one of the earlier run's files");
  EXPECT_TRUE(fs::exists(out + "/extra.png"));
  fs::remove(out + "/extra.png");
  // Two runs at once: the second is refused while the first holds the folder; killed, the first
  // leaves an unfinished manifest, and a new run may take the folder.
  const std::string slow = write(d, "slow.toml", "seed = 3\n[pack]\ngrains = 3000\n[settle]\nmax_steps = 3000000\n"
                                                 "[output]\nprogress_every = 0\ncheckpoint_every = 0\n");
  const std::string pidfile = d + "/pid";
  fs::remove(pidfile);
  ASSERT_EQ(golden::run("sh -c '" + kSed + " --config " + slow + " --threads 1 --out " + out + " 2> " + d +
                        "/slow.log > /dev/null & echo $! > " + pidfile + "'"),
            0);
  // Wait until the first run has taken the folder (its manifest says it is not complete).
  bool taken = false;
  for (int k = 0; k < 200 && !taken; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    taken = slurp(out + "/.sedrock-run.json").find("\"complete\": false") != std::string::npos;
  }
  ASSERT_TRUE(taken) << slurp(d + "/slow.log");
  expect_error(kSed + " --config " + cfg + " --out " + out, d, "another sedrock run is writing into this folder (sedrock-sediment, pid");
  const pid_t pid = pid_t(std::stol(slurp(pidfile)));
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  for (int k = 0; k < 100 && kill(pid, 0) == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  o = run_capture(kSed + " --config " + cfg + " --out " + out, d);
  EXPECT_EQ(o.rc, 0) << o.err;
  // A refused command line creates nothing.
  for (const std::string& cmd : {kSed + " --grains 0", kCal + " --target-e 1e10 --target-peak 1e8 --scale nan",
                                 kBiax + " --confining-stress nan", kCracks + " --cracks x.csv --box-min nan"}) {
    fs::remove_all(d + "/never");
    expect_error(cmd + " --out " + d + "/never", d, "");
    EXPECT_FALSE(fs::exists(d + "/never")) << cmd;
  }
}

// Class 3: sedrock-reconstruct checks the later stages on the sizes the earlier ones will make
// (an estimated compacted bed) before anything is written, with or without --dry-run: each of
// these passed --dry-run and then failed two or three stages into the run.
TEST(Hardening, Class3TheChainChecksItsLaterStagesFirst) {
  const std::string d = golden::run_dir("hardening_chain");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--grains 200", "'diagenesis.region' (layer) is empty along x"},
      {"--config " + write(d, "nm.toml", "[diagenesis]\nvoxel_m = 1e-9\n"), "'diagenesis.voxel_m' = "},
      {"--config " + write(d, "inv.toml", "[diagenesis]\nregion_m = [3e-3, 1e-3, 1e-3, 3e-3, 2.2e-3, 2.8e-3]\n"),
       "diagenesis.region_m"},
      {"--test triaxial --config " + write(d, "big.toml", "[triaxial]\nsize_m = [4.5e-3, 2e-3, 2e-3]\n"),
       "'triaxial.size_m': x extent 0.004500 m does not fit in the compacted bed"},
      {"--flow --config " + write(d, "mem.toml", "[flow]\nmax_memory_bytes = 1e6\n"),
       "stage 6-flow on the region 'diagenesis.region' (layer) at 'diagenesis.voxel_m' = "},
  };
  for (const auto& [args, want] : cases)
    for (const char* mode : {" --dry-run", ""}) {
      fs::remove_all(d + "/out");
      expect_error(kRec + mode + " " + args + " --out " + d + "/out", d, want);
      EXPECT_FALSE(fs::exists(d + "/out/run.json")) << args << mode;
    }
  // The paper's case (the built-in default) passes the same checks.
  fs::remove_all(d + "/out");
  const Outcome o = run_capture(kRec + " --dry-run --test triaxial --out " + d + "/out", d);
  EXPECT_EQ(o.rc, 0) << o.err;
}

// Class 3 in sedrock-biaxial: a --specimen or --genesis file that cannot be used, and a test key
// that the compression test would refuse, stop the run before its output folder is taken; the
// folder is not created (and an earlier run's folder is untouched).
TEST(Hardening, Class3TheCompressionTestChecksBeforeItsFolder) {
  const std::string d = golden::run_dir("hardening_biaxial_first");
  const std::string out = d + "/out";
  const std::string pack2d = write(d, "pack2d.csv", "# box 0 0.002 0 0.002 0 0\nid,x,y,r\n0,0.0005,0.0005,0.0004\n1,0.0006,0.0005,0.0004\n");
  fs::create_directories(d + "/alone");
  fs::create_directories(d + "/half");
  const std::string ckpt = write(d, "alone/genesis.bin", "not a checkpoint\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      // a 3D pack for a 2D test, then two disks overlapping by most of a radius
      {"--specimen " + write(d, "pack3d.csv", kPack), "'--specimen': a 3D pack for a 2D test"},
      {"--specimen " + pack2d, "overlap"},
      // a genesis checkpoint without its genesis.json, then one beside a genesis.json with no grains
      {"--genesis " + ckpt, "'--genesis': no genesis.json beside"},
      {"--genesis " + write(d, "half/genesis.bin", "x") + " ", "'--genesis': '"},
      // keys of the compression test, checked when the test is built
      {"--config " + write(d, "servo.toml", "[test]\nservo_alpha = 0.9\n"), "'servo_alpha' must lie in (0, 0.8]"},
      {"--config " + write(d, "tol.toml", "[test]\nconfine_tolerance = -1\n"), "'confine_tolerance' must be finite and positive"},
      // a key of the genesis, checked when the specimen is made
      {"--config " + write(d, "relax.toml", "[specimen]\nrelax_max_steps = 0\n"), "'relax_max_steps' must be >= 1"},
  };
  write(d, "half/genesis.json", "{\"porosity\": 0.2}\n");
  for (const auto& [args, want] : cases) {
    fs::remove_all(out);
    expect_error(kBiax + " " + args + " --out " + out, d, want);
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  // An earlier run's folder keeps its files.
  const std::string kept = precious_out(d);
  expect_error(kBiax + " --config " + d + "/servo.toml --out " + kept, d, "'servo_alpha'");
  EXPECT_EQ(slurp(kept + "/summary.json"), "precious\n");
}

// sedrock-compact takes its input from --pack or the config's 'compact.pack' (the key the Python
// module's config dicts use); neither is an error naming both, and the key is read (and its file
// checked) even when --pack wins over it.
TEST(Hardening, CompactTakesItsPackFromTheFlagOrTheConfig) {
  const std::string d = golden::run_dir("hardening_compact_pack");
  expect_error(kCompact + " --out " + d + "/out", d, "'compact.pack' is required (--pack FILE or 'compact.pack' in the config)");
  EXPECT_FALSE(fs::exists(d + "/out"));
  const std::string missing = write(d, "missing.toml", "[compact]\npack = \"" + d + "/nowhere.csv\"\n");
  expect_error(kCompact + " --config " + missing + " --out " + d + "/out", d, "nowhere.csv");
  const std::string typed = write(d, "typed.toml", "[compact]\npack = 3\n");
  expect_error(kCompact + " --config " + typed + " --pack " + write(d, "p.csv", kPack) + " --out " + d + "/out", d,
               "'compact.pack' must be a string");
}

// A compaction that pushes a grain more than its radius into the platen would write a pack whose
// centre lies outside its own '# box', which every reader refuses (class 7): the next stage failed
// on it ("sedrock-reconstruct --grains 800"). The compaction now stops there with the cause (the
// softened contacts interpenetrate in a narrow box) and writes no pack.csv.
TEST(Hardening, CompactionThatPushesAGrainThroughTheWallStopsWithItsCause) {
  const std::string d = golden::run_dir("hardening_compact_through");
  ASSERT_EQ(golden::run(kSed + " --grains 800 --out " + d + "/settled 2> " + d + "/settled.log"), 0);
  const Outcome o = run_capture(kCompact + " --pack " + d + "/settled/pack.csv --out " + d + "/compacted", d);
  EXPECT_EQ(o.rc, 3) << o.err;
  EXPECT_NE(o.err.find("lies outside the '# box'"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("raise 'material.kn_N_m'"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(d + "/compacted/pack.csv"));
}
