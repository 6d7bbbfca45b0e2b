// Command-line options that several apps share, declared once (CLI11), and the one way every app
// parses its command line.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>

namespace sedrock::app {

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
