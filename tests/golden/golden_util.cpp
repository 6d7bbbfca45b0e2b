// Running apps from golden tests.
#include "golden_util.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace golden {
int run(const std::string& command) {
  std::cerr << "+ " << command << std::endl;
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
nlohmann::json read_summary(const std::string& dir) {
  std::ifstream f(dir + "/summary.json");
  if (!f) throw std::runtime_error("no summary.json in " + dir);
  return nlohmann::json::parse(f);
}
std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}
Outcome run_capture(const std::string& command, const std::string& dir) {
  const std::string log = dir + "/stderr.txt";
  const int rc = run(command + " 2> " + log);
  return {rc, slurp(log)};
}
std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}
void earlier_run_folder(const std::string& dir, const std::string& writer,
                        const std::vector<std::pair<std::string, std::string>>& files) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  nlohmann::json names = nlohmann::json::array();
  for (const auto& [name, text] : files) {
    write(dir, name, text);
    names.push_back(name);
  }
  write(dir, ".sedrock-run.json",
        nlohmann::json{{"writer", writer}, {"pid", 0}, {"complete", true}, {"files", names}}.dump(2) + "\n");
}
std::string run_dir(const std::string& name) {
  const std::string d = std::string(SEDROCK_GOLDEN_DIR) + "/" + name;
  std::filesystem::create_directories(d);
  return d;
}
}  // namespace golden
