// libFuzzer harness: sedrock-flow's option readers (app::parse_flow_command_line with the config it
// names, the [flow] keys of docs/config-reference.md). An input whose first byte is even is a TOML
// config file (written to a file, as the app reads it by path); an odd first byte means the rest is
// a command line, one argument a line. Expected outcome: options, an exit code from CLI11 (help, a
// usage error), or an error naming the field (dem::InputError; the app exits 2).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "command_lines.hpp"
#include "sedrock/stages/flow_options.hpp"
#include "command_line_input.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/voxel/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = "/tmp/sedrock-fuzz-flow-" + std::to_string(getpid()) + ".toml";
  std::vector<std::string> args = sedrock::fuzz::command_line_from_input(data, size, "sedrock-flow", path, {"--out", "/tmp/sedrock-fuzz-flow-out"});
  std::vector<char*> argv = sedrock::fuzz::argv_of(args);
  std::ostringstream sink;  // --help prints; keep the fuzzer's output clean
  auto* old = std::cout.rdbuf(sink.rdbuf());
  try {
    const auto r = sedrock::app::parse_flow_command_line(int(args.size()), argv.data());
    if (r.options) sedrock::app::check_flow_options(*r.options);
  } catch (const sedrock::dem::InputError&) {  // bad values, named
  } catch (const sedrock::voxel::InputError&) {
  }
  std::cout.rdbuf(old);
  return 0;
}
