// Kill -9, then resume (verification tier): a real sedrock-sediment process is killed with SIGKILL
// at several moments after it has written a checkpoint, resumed each time from that checkpoint,
// and must end with the same pack.csv and final.vtp, byte for byte, as an uninterrupted run, with
// no temporary file left in its folder. The uninterrupted run and every resumed one use the same
// config and thread count; results do not depend on where the run was cut.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "process_util.hpp"

namespace fs = std::filesystem;
using namespace process_util;

namespace {

const std::string kSediment = SEDROCK_SEDIMENT_EXE;
const std::string kRunDir = SEDROCK_APPS_RUN_DIR;

}  // namespace

TEST(KillResume, SigkillAfterACheckpointResumesToTheSameOutputs) {
  const std::string base = kRunDir + "/kill_resume";
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string cfg = base + "/sediment.toml";
  // 200 grains settling (about 68,000 steps, 1 s here), a checkpoint every 2,000 steps.
  std::ofstream(cfg) << "seed = 5\n[pack]\ngrains = 200\nbox_m = [0, 1.2e-3, 0, 1.2e-3, 0, 6e-3]\n"
                        "[settle]\nmax_steps = 200000\n[output]\ncheckpoint_every = 2000\nprogress_every = 0\n";
  const std::string ref = base + "/ref";
  ASSERT_EQ(wait_exit(spawn({kSediment, "--config", cfg, "--threads", "2", "--out", ref}, base + "/ref.log")), 0)
      << slurp(base + "/ref.log");
  const std::string ref_pack = slurp(ref + "/pack.csv"), ref_vtp = slurp(ref + "/final.vtp");
  ASSERT_FALSE(ref_pack.empty());

  const std::string out = base + "/cut";
  const std::string log = base + "/cut.log";
  const std::string ckpt = out + "/checkpoint.bin";
  // Kill at three moments after a checkpoint exists (right away, and later), resuming each time.
  const int delays_ms[] = {0, 300, 900};
  int kills = 0;
  bool first = true;
  for (int d : delays_ms) {
    std::vector<std::string> args = {kSediment, "--config", cfg, "--threads", "2", "--out", out};
    if (!first) args.push_back("--resume");  // bare: the checkpoint in --out (apps/common/cli_options.hpp)
    // Wait for a checkpoint newer than the start of this process, then kill it.
    const auto t_start = fs::file_time_type::clock::now();
    const pid_t pid = spawn(args, log);
    ASSERT_GT(pid, 0);
    bool have_ckpt = false;
    for (int k = 0; k < 3000 && !have_ckpt; ++k) {
      std::error_code ec;
      have_ckpt = fs::exists(ckpt, ec) && fs::last_write_time(ckpt, ec) >= t_start;
      int st = 0;
      if (waitpid(pid, &st, WNOHANG) == pid) {  // finished before it could be killed: nothing to resume
        FAIL() << "the run ended before a checkpoint to kill after; log: " << slurp(log);
      }
      if (!have_ckpt) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(have_ckpt) << slurp(log);
    std::this_thread::sleep_for(std::chrono::milliseconds(d));
    if (kill(pid, SIGKILL) == 0) ++kills;
    wait_exit(pid);
    first = false;
  }
  EXPECT_EQ(kills, 3);
  ASSERT_EQ(wait_exit(spawn({kSediment, "--config", cfg, "--threads", "2", "--out", out, "--resume"}, log)), 0)
      << slurp(log);
  EXPECT_EQ(slurp(out + "/pack.csv"), ref_pack);
  EXPECT_EQ(slurp(out + "/final.vtp"), ref_vtp);
  EXPECT_TRUE(temporaries(out).empty()) << temporaries(out).front();
}

// The last checkpoint a finished sedimentation leaves behind resumes to the same outputs. Once a
// checkpoint was written on the step whose check converged: a run resumed from it started with
// the next step, stepped past the check and converged 200 steps later (the kill -9 test caught it
// when a kill landed after that last checkpoint).
TEST(KillResume, TheLastCheckpointOfAFinishedRunResumesToItsOutputs) {
  const std::string base = kRunDir + "/resume_last";
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string cfg = base + "/sediment.toml";
  std::ofstream(cfg) << "seed = 5\n[pack]\ngrains = 200\nbox_m = [0, 1.2e-3, 0, 1.2e-3, 0, 6e-3]\n"
                        "[settle]\nmax_steps = 200000\n[output]\ncheckpoint_every = 200\nprogress_every = 0\n";
  const std::string ref = base + "/ref", again = base + "/again";
  ASSERT_EQ(wait_exit(spawn({kSediment, "--config", cfg, "--threads", "2", "--out", ref}, base + "/ref.log")), 0)
      << slurp(base + "/ref.log");
  ASSERT_TRUE(fs::exists(ref + "/checkpoint.bin"));
  // A checkpoint every check (200 steps): the converging check's step is a checkpoint step.
  ASSERT_EQ(wait_exit(spawn({kSediment, "--config", cfg, "--threads", "2", "--out", again, "--resume", ref + "/checkpoint.bin"},
                            base + "/again.log")),
            0)
      << slurp(base + "/again.log");
  EXPECT_EQ(slurp(again + "/pack.csv"), slurp(ref + "/pack.csv"));
}
