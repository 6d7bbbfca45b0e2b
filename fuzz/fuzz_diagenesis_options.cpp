// libFuzzer harness: sedrock-diagenesis's option readers (app::parse_diagenesis_command_line, which
// reads the config through app::Config as the DEM apps do). An
// input whose first byte is even is a TOML config file (written to a file, as the app reads it by
// path); an odd first byte means the rest is a command line, one argument a line (regions, numbers,
// clay options, --help). Expected outcome: options, an exit code from CLI11 (help, a usage error),
// or an error naming the field: dem::InputError or voxel::InputError (the app exits 2 on both).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "command_lines.hpp"
#include "sedrock/stages/diagenesis_options.hpp"
#include "command_line_input.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/voxel/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = "/tmp/sedrock-fuzz-diagenesis-" + std::to_string(getpid()) + ".toml";
  std::vector<std::string> args = sedrock::fuzz::command_line_from_input(data, size, "sedrock-diagenesis", path);
  std::vector<char*> argv = sedrock::fuzz::argv_of(args);
  std::ostringstream sink;  // --help prints; keep the fuzzer's output clean
  auto* old = std::cout.rdbuf(sink.rdbuf());
  try {
    (void)sedrock::app::parse_diagenesis_command_line(int(args.size()), argv.data());
  } catch (const sedrock::dem::InputError&) {  // bad values, named
  } catch (const sedrock::voxel::InputError&) {
  }
  std::cout.rdbuf(old);
  return 0;
}
