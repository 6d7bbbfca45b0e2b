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
#include <cmath>
#include <iostream>
#include <sstream>

#include "command_lines.hpp"
#include "run_app.hpp"
#include "cli_options.hpp"
#include "sedrock/stages/compression_options.hpp"
#include "sedrock/stages/compression_run.hpp"
#include "sedrock/analysis/root_solve.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/specimen.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;
using app::Json;

namespace {

int body(int argc, char** argv) {
  // The calibration's own options; the rest goes to the biaxial reader (config, scale, rate, ...).
  double target_e = -1, target_peak = -1, kn0 = -1, s0 = 1, tol = 0.01;
  int max_iter = 12;
  std::string out;
  std::vector<std::string> pass;
  CLI::App cli{"sedrock-calibrate: fit the grain stiffness and the bond strength scale to a target E and peak stress"};
  cli.allow_extras();
  cli.add_option("--target-e", target_e, "target Young's modulus (Pa)")->required()->check(CLI::PositiveNumber);
  cli.add_option("--target-peak", target_peak, "target peak axial stress sigma1 (Pa)")->required()->check(CLI::PositiveNumber);
  cli.add_option("--out", out, "output folder (one sub-folder per evaluation)")->required();
  cli.add_option("--kn0", kn0, "starting grain kn (N/m; default: the config's)")->check(CLI::PositiveNumber);
  cli.add_option("--strength-scale0", s0, "starting strength scale (1 = the config's strengths)")->check(CLI::PositiveNumber);
  cli.add_option("--tolerance", tol, "stop when E and the peak are within this fraction of the targets")
      ->check(CLI::Range(1e-4, 0.2));
  cli.add_option("--max-iterations", max_iter, "solver iterations")->check(CLI::Range(1, 50));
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
  if (base.resume) throw dem::InputError("sedrock-calibrate: --resume is not supported");
  app::make_output_dir(out);  // after every option is read: a refused command line creates nothing
  // One specimen for every evaluation: genesis depends on the stiffness (seating overlaps, the
  // path of the growth), and a different packing would move the peak by far more than the
  // calibration's tolerance. The seated, unbonded specimen is made once with the base spec and each
  // evaluation bonds and tests that same packing (`--specimen`).
  if (base.specimen_path.empty()) {
    dem::SpecimenReport rep;
    dem::System seated = dem::make_specimen(base.specimen, base.system, rep);
    dem::Box box;
    for (int a = 0; a < base.dimension; ++a) {
      box.lo[std::size_t(a)] = seated.wall_point_m(2 * a)[a];
      box.hi[std::size_t(a)] = seated.wall_point_m(2 * a + 1)[a];
    }
    dem::Pack pk = seated.to_pack(box);
    pk.seed = std::int64_t(base.seed);
    base.specimen_path = out + "/specimen_seated.csv";
    dem::write_pack_csv(base.specimen_path, pk, "sedrock-calibrate: the seated specimen every evaluation bonds and tests");
    std::cerr << "calibrate: specimen of " << pk.grains.size() << " grains written to " << base.specimen_path << "\n";
  }
  const double kn_ref = kn0 > 0 ? kn0 : base.grain_kn_N_m;
  const double kt_over_kn = base.grain_kt_N_m / base.grain_kn_N_m;
  Json evals = Json::array();
  int k = 0;
  auto evaluate = [&](const std::vector<double>& x) {
    app::RunSpec s = base;
    const double kn = kn_ref * std::exp(x[0]), scale = s0 * std::exp(x[1]);
    s.grain_kn_N_m = kn;
    s.grain_kt_N_m = kn * kt_over_kn;
    // Contact stiffnesses (two grains in series; 3D from the same contact modulus) and the time step.
    const double ratio = kn / base.grain_kn_N_m;
    s.system.material.kn_N_m = base.system.material.kn_N_m * ratio;
    s.system.material.kt_N_m = base.system.material.kt_N_m * ratio;
    s.system.dt_s = base.system.dt_s / std::sqrt(ratio);
    s.strengths.normal_mean_pa *= scale;
    s.strengths.normal_sd_pa *= scale;
    s.strengths.shear_mean_pa *= scale;
    s.strengths.shear_sd_pa *= scale;
    std::ostringstream d;
    d << out << "/eval" << k++;
    s.out = d.str();
    const Json r = app::run_compression(s);
    const double e = r.at("youngs_modulus_pa").get<double>(), peak = r.at("peak_stress_pa").get<double>();
    evals.push_back({{"grain_kn_N_m", kn}, {"strength_scale", scale}, {"youngs_modulus_pa", e}, {"peak_stress_pa", peak},
                     {"peak_found", r.at("peak_found")}, {"folder", s.out}});
    std::cerr << "calibrate: evaluation " << k << ": kn " << kn << " N/m, strength scale " << scale << " -> E " << e
              << " Pa, peak " << peak << " Pa\n";
    return std::vector<double>{std::log(e / target_e), std::log(peak / target_peak)};
  };
  // First the proportional update the physics suggests, in log space: E ∝ kn exactly (linear
  // contacts), and the peak ∝ the strength scale nearly (bonds break at S·A), so x ← x − f. It needs
  // no Jacobian: at small scale the peak is not smooth in kn (5% more kn moved it by −3% on the
  // golden specimen), and a finite-difference Jacobian then sends the hybrid solver astray. If it has
  // not converged after `max_iterations` updates, GSL's hybrid solver goes on from there.
  analysis::RootResult res;
  res.x = {0.0, 0.0};
  const double ftol = std::log1p(tol);
  for (int it = 0; it < max_iter; ++it) {
    const std::vector<double> f = evaluate(res.x);
    res.residual = f;
    res.evaluations = k;
    res.iterations = it + 1;
    if (std::abs(f[0]) < ftol && std::abs(f[1]) < ftol) {
      res.converged = true;
      break;
    }
    res.x[0] -= f[0];
    res.x[1] -= f[1];
  }
  if (!res.converged) {
    std::cerr << "calibrate: the proportional update did not converge; GSL's hybrid solver goes on\n";
    const analysis::RootResult g = analysis::solve_roots(evaluate, res.x, ftol, max_iter, 0.05);
    res = g;
    res.evaluations = k;
  }
  const double kn = kn_ref * std::exp(res.x[0]), scale = s0 * std::exp(res.x[1]);
  Json summary{{"app", "sedrock-calibrate"},
               {"target_youngs_modulus_pa", target_e},
               {"target_peak_stress_pa", target_peak},
               {"grain_kn_N_m", kn},
               {"grain_kt_N_m", kn * kt_over_kn},
               {"strength_scale", scale},
               {"normal_strength_mean_pa", base.strengths.normal_mean_pa * scale},
               {"shear_strength_mean_pa", base.strengths.shear_mean_pa * scale},
               {"converged", res.converged},
               {"residual_log", res.residual},
               {"iterations", res.iterations},
               {"evaluations", evals},
               {"specimen", base.specimen_path},
               {"seed", base.seed},
               {"scale", base.scale}};
  app::write_summary(out, summary);
  std::cerr << "calibrate: kn " << kn << " N/m, strength scale " << scale << (res.converged ? "" : " (not converged)")
            << " after " << res.evaluations << " evaluations\n";
  return res.converged ? 0 : 4;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-calibrate", argc, argv, body); }
