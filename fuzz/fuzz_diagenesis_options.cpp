// libFuzzer harness: sedrock-diagenesis's own option readers (diagenesis::parse_options). An
// input whose first byte is even is a TOML config file (written to a file, as the app reads it by
// path); an odd first byte means the rest is a command line, one argument a line (regions, numbers,
// clay options, --help). Expected outcome: options, or an error naming the field — the app's
// std::invalid_argument, or the shared checks' dem/voxel InputError (the app exits 2 on all three).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "options.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/voxel/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = "/tmp/sedrock-fuzz-diagenesis-" + std::to_string(getpid()) + ".toml";
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<std::string> args{"sedrock-diagenesis"};
  if (data[0] % 2 == 0) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(rest.data(), std::streamsize(rest.size()));
    f.close();
    args.insert(args.end(), {"--config", path});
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
    (void)sedrock::diagenesis::parse_options(int(args.size()), argv.data());
  } catch (const std::invalid_argument&) {  // the app's own parsers
  } catch (const sedrock::dem::InputError&) {  // the shared checks (threads, numbers); exit 2 as well
  } catch (const sedrock::voxel::InputError&) {
  }
  std::cout.rdbuf(old);
  return 0;
}
