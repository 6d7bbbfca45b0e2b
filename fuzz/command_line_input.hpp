// The input convention of the harnesses that fuzz an app's option reader: a first byte that is
// even makes the rest a TOML config file (written to `config_path`, as the app reads it by path;
// `config_args` are added after "--config PATH"); an odd first byte makes the rest a command line,
// one argument a line (at most 63). Returns the arguments, the app's name first.
#pragma once
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sedrock::fuzz {

inline std::vector<std::string> command_line_from_input(const std::uint8_t* data, std::size_t size, const std::string& app,
                                                        const std::string& config_path,
                                                        const std::vector<std::string>& config_args = {}) {
  std::vector<std::string> args{app};
  if (size == 0) return args;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) {
    std::ofstream f(config_path, std::ios::binary | std::ios::trunc);
    f.write(rest.data(), std::streamsize(rest.size()));
    f.close();
    args.insert(args.end(), {"--config", config_path});
    args.insert(args.end(), config_args.begin(), config_args.end());
  } else {
    std::istringstream in(rest);
    std::string line;
    while (std::getline(in, line) && args.size() < 64) args.push_back(line);
  }
  return args;
}

/// argv for `args` (pointers into it, null-terminated).
inline std::vector<char*> argv_of(std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return argv;
}

}  // namespace sedrock::fuzz
