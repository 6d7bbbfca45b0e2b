// Helpers for the golden tests: run an app, read its summary.json.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace golden {
/// Run a command line; returns its exit status.
int run(const std::string& command);
nlohmann::json read_summary(const std::string& dir);
/// The whole content of a file ("" if it cannot be read).
std::string slurp(const std::string& path);
/// Exit status and stderr of a command line (stderr goes through `dir`/stderr.txt).
struct Outcome {
  int rc;
  std::string err;
};
Outcome run_capture(const std::string& command, const std::string& dir);
/// Write `text` to `dir`/`name`; returns the path.
std::string write(const std::string& dir, const std::string& name, const std::string& text);
/// Folder for this run under the build tree.
std::string run_dir(const std::string& name);
/// Make `dir` (emptied first) look like the folder of an earlier, finished run of `writer` (an
/// app's name, e.g. "sedrock-sediment") that wrote `files` (name, content): the files and the
/// manifest (.sedrock-run.json) that lists them, so that a new run of that app may take the folder
/// and the test sees what it leaves of them.
void earlier_run_folder(const std::string& dir, const std::string& writer,
                        const std::vector<std::pair<std::string, std::string>>& files);
}  // namespace golden
