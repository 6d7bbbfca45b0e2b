// Command-line options that several apps share, declared once (CLI11).
#pragma once
#include <CLI/CLI.hpp>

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

}  // namespace sedrock::app
