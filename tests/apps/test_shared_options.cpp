// Unit tier: the options several apps share are declared once (apps/common/cli_options.hpp) and
// mean one thing everywhere. The declarations are parsed directly (--resume's two forms and the
// checkpoint they name), and every app's --help is read: each shared option an app takes must
// print the same words in every app (a second, local declaration would print its own).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "process_util.hpp"
#include "sedrock/dem/errors.hpp"

namespace {

namespace fs = std::filesystem;
using namespace process_util;
using sedrock::app::ResumeForm;
using sedrock::app::ResumeRequest;

const std::string kRunDir = SEDROCK_APPS_RUN_DIR;

std::optional<int> parse(CLI::App& cli, std::vector<std::string> args) {
  args.insert(args.begin(), "test");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  auto rc = sedrock::app::parse_command_line(cli, int(argv.size()), argv.data());
  testing::internal::GetCapturedStdout();
  testing::internal::GetCapturedStderr();
  return rc;
}

struct Resume {
  std::optional<int> rc;
  ResumeRequest r;
  std::string out;
};

Resume parse_resume(ResumeForm form, const std::vector<std::string>& args) {
  Resume p;
  CLI::App cli{"test"};
  sedrock::app::add_out_option(cli, p.out, false);
  sedrock::app::add_resume_option(cli, p.r, form);
  p.rc = parse(cli, args);
  return p;
}

TEST(SharedOptions, ResumeNamesACheckpointOrTakesTheOutFoldersOwn) {
  const std::string dir = kRunDir + "/shared_resume";
  fs::remove_all(dir);
  fs::create_directories(dir + "/run");
  std::ofstream(dir + "/run/checkpoint.bin") << "x";
  std::ofstream(dir + "/other.bin") << "x";

  const Resume none = parse_resume(ResumeForm::CheckpointOrOwn, {"--out", dir + "/run"});
  ASSERT_FALSE(none.rc);
  EXPECT_FALSE(none.r.given);
  EXPECT_EQ(none.r.path(none.out), "");  // not resuming

  const Resume bare = parse_resume(ResumeForm::CheckpointOrOwn, {"--resume", "--out", dir + "/run"});
  ASSERT_FALSE(bare.rc);
  EXPECT_TRUE(bare.r.given);
  EXPECT_EQ(bare.r.path(bare.out), dir + "/run/checkpoint.bin");

  const Resume named = parse_resume(ResumeForm::CheckpointOrOwn, {"--out", dir + "/run", "--resume", dir + "/other.bin"});
  ASSERT_FALSE(named.rc);
  EXPECT_EQ(named.r.path(named.out), dir + "/other.bin");

  // A named checkpoint that does not exist is a usage error (CLI11's, exit code nonzero).
  const Resume missing = parse_resume(ResumeForm::CheckpointOrOwn, {"--resume", dir + "/nothere.bin"});
  ASSERT_TRUE(missing.rc);
  EXPECT_NE(*missing.rc, 0);

  // Bare --resume into a folder without a checkpoint names the option and the file it looked for.
  const Resume empty = parse_resume(ResumeForm::CheckpointOrOwn, {"--resume", "--out", dir});
  ASSERT_FALSE(empty.rc);
  try {
    (void)empty.r.path(empty.out);
    FAIL() << "no error";
  } catch (const sedrock::dem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'--resume'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir + "/checkpoint.bin"), std::string::npos) << e.what();
  }
}

TEST(SharedOptions, ResumeOfAWholeRunTakesNoPath) {
  const Resume bare = parse_resume(ResumeForm::OwnFolder, {"--out", "x", "--resume"});
  ASSERT_FALSE(bare.rc);
  EXPECT_TRUE(bare.r.given);
  const Resume with_path = parse_resume(ResumeForm::OwnFolder, {"--out", "x", "--resume", "x/checkpoint.bin"});
  ASSERT_TRUE(with_path.rc);  // the path is an unexpected argument
  EXPECT_NE(*with_path.rc, 0);
}

TEST(SharedOptions, ThreadsAndSeedAreCheckedAlike) {
  for (const std::string bad : {"0", "257", "-1"}) {
    int threads = 0;
    CLI::App cli{"test"};
    sedrock::app::add_threads_option(cli, threads, "1");
    const auto rc = parse(cli, {"--threads", bad});
    ASSERT_TRUE(rc) << bad;
    EXPECT_NE(*rc, 0) << bad;
  }
  long seed = -1;
  CLI::App cli{"test"};
  sedrock::app::add_seed_option(cli, seed, "nothing");
  const auto rc = parse(cli, {"--seed", "-3"});
  ASSERT_TRUE(rc);
  EXPECT_NE(*rc, 0);
}

/// The description of `flag` in CLI11's `help` (the words after the option's name and type, which
/// CLI11 prints from column 30, or on the next lines when the name is longer), blanks collapsed.
std::string help_of(const std::string& help, const std::string& flag) {
  std::istringstream in(help);
  std::string line, words;
  bool inside = false;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos || first == 0) {  // a blank line or a heading ends an option's text
      inside = false;
      continue;
    }
    const bool option_line = line.compare(first, 2, "--") == 0;
    if (option_line) {
      inside = line.compare(first, flag.size() + 1, flag + " ") == 0 || line.substr(first) == flag;
      if (inside && line.size() > 30) words += line.substr(30);
    } else if (inside) {
      words += " " + line.substr(first);
    }
  }
  std::string out;
  for (char c : words)
    if (!(c == ' ' && (out.empty() || out.back() == ' '))) out += c;
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

TEST(SharedOptions, EveryAppPrintsTheSameWordsForAnOptionItShares) {
  const std::map<std::string, std::vector<std::string>> apps = {
      {"sedrock-sediment", {SEDROCK_SEDIMENT_EXE}},   {"sedrock-compact", {SEDROCK_COMPACT_EXE}},
      {"sedrock-biaxial", {SEDROCK_BIAXIAL_EXE}},     {"sedrock-reconstruct", {SEDROCK_RECONSTRUCT_EXE}},
      {"sedrock-diagenesis", {SEDROCK_DIAGENESIS_EXE}}, {"sedrock-flow", {SEDROCK_FLOW_EXE}},
      {"sedrock-cracks", {SEDROCK_CRACKS_EXE}},       {"sedrock-lammps export", {SEDROCK_LAMMPS_EXE, "export"}}};
  const std::string dir = kRunDir + "/shared_help";
  fs::create_directories(dir);
  // The words each option prints, first seen in some app; the parts an app fills in (what it
  // draws, its default) are in parentheses or after "without it:", and are cut before comparing.
  auto core = [](std::string t, const std::string& flag) {
    if (flag == "--threads") t = t.substr(0, t.find('('));
    if (flag == "--seed") t = t.substr(0, t.find(" of ")) + t.substr(t.find(" (overrides"));
    if (flag == "--config") t = t.substr(0, t.find("; without it:"));
    return t;
  };
  std::map<std::string, std::pair<std::string, std::string>> seen;  // flag -> (app, words)
  std::map<std::string, int> takers;
  for (const auto& [name, cmd] : apps) {
    std::vector<std::string> args = cmd;
    args.push_back("--help");
    const std::string log = dir + "/" + fs::path(cmd[0]).filename().string() + ".log";
    fs::remove(log);
    ASSERT_EQ(wait_exit(spawn(args, log, "", true)), 0) << name << ": " << slurp(log);
    const std::string help = slurp(log);
    for (const std::string flag : {"--out", "--config", "--threads", "--seed", "--force", "--resume"}) {
      const std::string t = help_of(help, flag);
      if (t.empty()) continue;
      ++takers[flag];
      const std::string c = core(t, flag);
      auto it = seen.find(flag);
      if (it == seen.end()) {
        seen[flag] = {name, c};
      } else if (flag != "--resume") {  // --resume has two declared forms (checked above)
        EXPECT_EQ(c, it->second.second) << flag << " in " << name << " against " << it->second.first;
      }
    }
  }
  // Each shared option is taken by the apps that should take it (a renamed flag would vanish).
  EXPECT_EQ(takers["--out"], 8);
  EXPECT_EQ(takers["--config"], 8);
  EXPECT_EQ(takers["--threads"], 6);
  EXPECT_EQ(takers["--force"], 4);
  EXPECT_EQ(takers["--resume"], 4);
  EXPECT_EQ(takers["--seed"], 5);
}

}  // namespace
