// Command-line options that several apps share, declared once (CLI11), and the one way every app
// parses its command line.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "sedrock/stages/config.hpp"

namespace sedrock::app {

// ---- the options several apps share: each declared here once, with one meaning ----
// (docs/command-line.md lists which app takes which.)

/// `--out DIR`: the run's output folder, taken whole by the run (a lock, a manifest, an earlier
/// run's files replaced only when the new run completes: docs/file-formats.md). `required`: the app
/// has no default folder.
CLI::Option* add_out_option(CLI::App& cli, std::string& out, bool required);

/// `--config FILE`: a TOML file of the app's keys (docs/config-reference.md); an unknown key is an
/// error, and an option given on the command line wins over its key. `default_text` says what the
/// app runs without one ("the paper's case"), or is empty.
CLI::Option* add_config_option(CLI::App& cli, std::string& path, const std::string& default_text = "");

/// `--threads N`, 1..256: N threads for the run's parallel loops (results do not depend on N).
/// `default_text` says what the app uses when it is not given.
template <class T>
CLI::Option* add_threads_option(CLI::App& cli, T& threads, const std::string& default_text) {
  return cli.add_option("--threads", threads, "threads, 1..256 (not given: " + default_text + ")")
      ->check(CLI::Range(T(1), T(kMaxThreads)));
}

/// `--seed N`, a non-negative integer: the seed of every random draw of the run, written into its
/// summary.json (overrides the config's 'seed'). `draws` says what the app draws.
template <class T>
CLI::Option* add_seed_option(CLI::App& cli, T& seed, const std::string& draws) {
  return cli.add_option("--seed", seed, "random seed of " + draws + " (overrides 'seed')")->check(CLI::NonNegativeNumber);
}

/// `--force`: run although a check of the run's numerical safety fails -- a time step above the
/// contact law's stable step ('solver.allow_large_dt'), or a compression test's loading shorter
/// than 20 wave transit times. Without it such a run is refused before it starts. It never
/// overwrites anything and never skips a check of the input.
CLI::Option* add_force_option(CLI::App& cli, bool& force);

/// `--resume`: continue an interrupted run from its checkpoint instead of starting again. Whether
/// the app also takes the checkpoint's path: an app whose run is one checkpoint
/// (`CheckpointOrOwn`: `--resume [CHECKPOINT]`, bare = OUT/checkpoint.bin) or an app that resumes
/// the whole run in --out (`OwnFolder`: bare only; the chain's stage folders, the compression
/// test's checkpoint with its specimen).
enum class ResumeForm { CheckpointOrOwn, OwnFolder };
struct ResumeRequest {
  bool given = false;
  std::string checkpoint;  ///< the path given after --resume (CheckpointOrOwn), else empty
  /// The checkpoint to continue from: the one named, else `out`'s own; empty when not resuming.
  std::string path(const std::string& out) const;
};
/// Declares --resume; `given` and `checkpoint` are filled after parsing.
CLI::Option* add_resume_option(CLI::App& cli, ResumeRequest& resume, ResumeForm form);

/// `--checkpoint-every STEPS` (overrides 'output.checkpoint_every'; 0: no step interval) and
/// `--checkpoint-every-wall-s SECONDS` (overrides 'output.checkpoint_every_wall_s'; 0: none).
/// Left at -1 when not given.
inline void add_checkpoint_options(CLI::App& cli, long& every_steps, double& every_wall_s) {
  cli.add_option("--checkpoint-every", every_steps,
                 "write checkpoint.bin every STEPS steps, 0 never (overrides 'output.checkpoint_every')")
      ->check(CLI::Range(0L, 1'000'000'000'000L));
  cli.add_option("--checkpoint-every-wall-s", every_wall_s,
                 "also write checkpoint.bin every SECONDS of wall-clock time, 0 never "
                 "(overrides 'output.checkpoint_every_wall_s')")
      ->check(CLI::Range(0.0, 1e9));
}

/// Adds to every numeric option of `cli` the checks CLI11 does not make (call once, after every
/// option is declared; parse_command_line does):
/// - a FLOAT must be a finite number: `nan` passes CLI11's range validators (every comparison with
///   NaN is false) and `inf` passes the open-ended ones, so both are refused naming the flag;
/// - an INT must be written in decimal and fit its type: CLI11 reads integers with strtoll base 0
///   (`010` is 8, `0x10` is 16) and clamps an overflow (`99999999999999999999`) to the largest
///   value without a word; both are refused instead (leading zeros are read as decimal).
/// An option whose values are lists gets the check on each element.
void check_numbers(CLI::App& cli);

/// Parses the command line with check_numbers applied. Returns the exit status when the app must
/// stop now (`--help`: 0; a parse or validation error, printed by CLI11: nonzero), else nullopt.
std::optional<int> parse_command_line(CLI::App& cli, int argc, char** argv);

/// The value of an option if the user gave it, else `otherwise` (the config's): the one rule
/// for "the command line wins" that never mistakes a given value for "not given".
template <class T>
T given_or(const CLI::App& cli, const char* flag, const T& value, const T& otherwise) {
  return cli.count(flag) > 0 ? value : otherwise;
}

}  // namespace sedrock::app
