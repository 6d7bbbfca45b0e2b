// sedrock-calibrate: the paper chose kn, kt and the bond strengths by fitting a lab stress-strain
// curve (Sec. IV; it prints no target numbers). Given a target Young's modulus and peak stress, find
// the grain stiffness kn (E ∝ kn) and one strength scale s (both strength means and deviations × s)
// with kt/kn and Ss/Sc fixed and the same seed for every evaluation, on a reduced specimen. Each
// evaluation is a whole compression test (run_compression); the unknowns (log kn, log s) are solved
// with GSL's hybrid method on the residuals (log E − log E*, log σ1,peak − log σ1,peak*).
//
//   sedrock-calibrate --target-e PA --target-peak PA --out DIR [--config FILE] [--scale 0.2]
//                     [--rate 1/s] [--seed N] [--threads N] [--kn0 N/M] [--strength-scale0 S]
//                     [--tolerance 0.01] [--max-iterations 12]
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli_options.hpp"
#include "command_lines.hpp"
#include "run_app.hpp"
#include "sedrock/stages/calibration.hpp"

using namespace sedrock;

namespace {

int body(int argc, char** argv) {
  // The calibration's own options; the rest goes to the biaxial reader (config, scale, rate, ...).
  app::CalibrationTargets t;
  std::string out;
  std::vector<std::string> pass;
  CLI::App cli{"sedrock-calibrate: fit the grain stiffness and the bond strength scale to a target E and peak stress"};
  cli.allow_extras();
  cli.add_option("--target-e", t.target_e_pa, "target Young's modulus (Pa)")->required()->check(CLI::PositiveNumber);
  cli.add_option("--target-peak", t.target_peak_pa, "target peak axial stress sigma1 (Pa)")->required()->check(CLI::PositiveNumber);
  app::add_out_option(cli, out, true);  // one sub-folder per evaluation
  cli.add_option("--kn0", t.kn0_N_m, "starting grain kn (N/m; default: the config's)")->check(CLI::PositiveNumber);
  cli.add_option("--strength-scale0", t.strength_scale0, "starting strength scale (1 = the config's strengths)")->check(CLI::PositiveNumber);
  cli.add_option("--tolerance", t.tolerance, "stop when E and the peak are within this fraction of the targets")
      ->check(CLI::Range(1e-4, 0.2));
  cli.add_option("--max-iterations", t.max_iterations, "solver iterations")->check(CLI::Range(1, 50));
  if (const auto rc = app::parse_command_line(cli, argc, argv)) {
    return *rc;
  }
  pass = cli.remaining();
  // The base spec: the biaxial reader with the remaining arguments and a placeholder --out.
  std::vector<std::string> args{"sedrock-calibrate"};
  for (const auto& a : pass) args.push_back(a);
  bool has_scale = false;
  for (const auto& a : pass) has_scale |= a == "--scale";
  if (!has_scale) {
    args.push_back("--scale");
    args.push_back("0.2");
  }
  args.push_back("--out");
  args.push_back(out + "/eval");
  std::vector<char*> av;
  for (auto& a : args) av.push_back(a.data());
  app::RunSpec base;
  int code = 0;
  if (!app::read_run_spec(int(av.size()), av.data(), base, code)) return code;
  const app::Json summary = app::run_calibration(base, t, out);
  return summary.at("converged").get<bool>() ? 0 : 4;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-calibrate", argc, argv, body); }
