// The command lines of the apps whose options are also config keys: each parses its flags (CLI11),
// loads the --config it names and merges the two with the stage's own config reader (the flags
// win), so that the app is its command line around the stage layer (sedrock/stages/).
#pragma once
#include <optional>

#include "sedrock/stages/compression_options.hpp"
#include "sedrock/stages/diagenesis_options.hpp"
#include "sedrock/stages/flow_options.hpp"

namespace sedrock::app {

/// @brief sedrock-diagenesis's command line (and the --config it names; the options override the
/// file). Returns the options, or an exit code when CLI11 printed help (0) or a usage error.
/// Throws dem::InputError for bad values.
struct DiagenesisCommandLine {
  std::optional<DiagenesisOptions> options;
  int exit_code = 0;
};
DiagenesisCommandLine parse_diagenesis_command_line(int argc, char** argv);

/// @brief sedrock-flow's command line and the --config it names (the flags win).
struct FlowCommandLine {
  std::optional<FlowOptions> options;
  int exit_code = 0;
};
/// @brief sedrock-flow's command line (and the --config it names). Returns the options, or the exit
/// code of CLI11's help or usage error. Throws dem::InputError for bad values.
FlowCommandLine parse_flow_command_line(int argc, char** argv);

/// @brief Parse the command line and the config; throws InputError naming the field. Returns
/// false if CLI11 handled --help (exit code in `exit_code`).
bool read_run_spec(int argc, char** argv, RunSpec& spec, int& exit_code);

}  // namespace sedrock::app
