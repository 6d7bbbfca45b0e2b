// summary.json and other outputs: written atomically into the output folder, with the version,
// the seed and the config, so that scripts and tests read results without parsing logs.
#pragma once
#include <chrono>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace sedrock::app {

using Json = nlohmann::ordered_json;

/// Take the output folder for this run (output_folder.hpp): create it, lock it, and refuse it if
/// it holds files no sedrock run wrote; `resume` keeps whatever it holds. Throws InputError.
void make_output_dir(const std::string& dir, bool resume = false);

/// @brief Write `summary` to dir/summary.json atomically, adding "version".
void write_summary(const std::string& dir, Json summary);

/// Wall-clock seconds since construction.
class Stopwatch {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

/// One progress report: what print_progress prints (eta_s < 0: unknown).
struct ProgressReport {
  std::string stage;
  long step = 0;
  std::string figure_name;
  double figure = 0, target = 0, elapsed_s = 0, eta_s = -1;
};

/// @brief Hand every later progress report of this process to `sink` instead of printing it; an
/// empty sink prints again. The DEM protocols report between steps, outside any parallel region,
/// so the sink may throw to stop a run (the Python module's Ctrl-C and callback errors).
void set_progress_sink(std::function<void(const ProgressReport&)> sink);

/// Print a progress line to stderr: step, figure of merit vs target, elapsed and time left (or
/// hand it to the progress sink, if one is set).
void print_progress(const std::string& stage, long step, const std::string& figure_name, double figure,
                    double target, double elapsed_s, double eta_s);


}  // namespace sedrock::app
