// Helpers for the golden tests: run an app, read its summary.json.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace golden {
/// Run a command line; returns its exit status.
int run(const std::string& command);
nlohmann::json read_summary(const std::string& dir);
/// The whole content of a file ("" if it cannot be read).
std::string slurp(const std::string& path);
/// Folder for this run under the build tree.
std::string run_dir(const std::string& name);
}  // namespace golden
