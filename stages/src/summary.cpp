// Output folder, summary.json, progress lines and the app error boundary.
#include "sedrock/stages/summary.hpp"

#include "sedrock/stages/output_folder.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/version.hpp"

namespace sedrock::app {

void make_output_dir(const std::string& dir, bool resume) { take_output_folder(dir, resume); }

void write_summary(const std::string& dir, Json summary) {
  summary["version"] = kVersion;
  dem::write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  finish_output_folder(dir);
}

namespace {
std::function<void(const ProgressReport&)>& progress_sink() {
  static std::function<void(const ProgressReport&)> sink;
  return sink;
}
}  // namespace

void set_progress_sink(std::function<void(const ProgressReport&)> sink) { progress_sink() = std::move(sink); }

void print_progress(const std::string& stage, long step, const std::string& figure_name, double figure,
                    double target, double elapsed_s, double eta_s) {
  if (const auto& sink = progress_sink()) {
    sink(ProgressReport{stage, step, figure_name, figure, target, elapsed_s, eta_s});
    return;
  }
  char buf[256];
  if (eta_s >= 0)
    std::snprintf(buf, sizeof buf, "[%s] step %ld  %s %.4g (target %.4g)  elapsed %.0f s  left ~%.0f s",
                  stage.c_str(), step, figure_name.c_str(), figure, target, elapsed_s, eta_s);
  else
    std::snprintf(buf, sizeof buf, "[%s] step %ld  %s %.4g (target %.4g)  elapsed %.0f s", stage.c_str(),
                  step, figure_name.c_str(), figure, target, elapsed_s);
  std::cerr << buf << std::endl;
}


}  // namespace sedrock::app
