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

#include "flow_options.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/voxel/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = "/tmp/sedrock-fuzz-flow-" + std::to_string(getpid()) + ".toml";
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<std::string> args{"sedrock-flow"};
  if (data[0] % 2 == 0) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(rest.data(), std::streamsize(rest.size()));
    f.close();
    args.insert(args.end(), {"--config", path, "--out", "/tmp/sedrock-fuzz-flow-out"});
  } else {
    std::istringstream in(rest);
    std::string line;
    while (std::getline(in, line) && args.size() < 64) args.push_back(line);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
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
