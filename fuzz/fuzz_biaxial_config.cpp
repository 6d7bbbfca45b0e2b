// libFuzzer harness: sedrock-biaxial's config reader (app::read_run_spec) on a fuzzed TOML file,
// through every [specimen], [bonds], [loading], [material], [solver] and [output] check. The input
// is written to a file because the reader takes its config by path, as the app does. Expected
// outcome: a spec, or InputError naming the field.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "command_lines.hpp"
#include "sedrock/stages/compression_options.hpp"
#include "sedrock/dem/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/sedrock-fuzz-biaxial-" + std::to_string(getpid()) + ".toml";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  std::string a0 = "sedrock-biaxial", a1 = "--config", a2 = path, a3 = "--out", a4 = "/tmp/sedrock-fuzz-out";
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data(), nullptr};
  sedrock::app::RunSpec spec;
  int exit_code = 0;
  try {
    (void)sedrock::app::read_run_spec(5, argv, spec, exit_code);
    (void)sedrock::app::run_spec_json(spec);
  } catch (const sedrock::dem::InputError&) {
  }
  return 0;
}
