// sedrock-calibrate's fit (calibration.hpp).
#include "sedrock/stages/calibration.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "sedrock/analysis/root_solve.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/specimen.hpp"
#include "sedrock/stages/compression_run.hpp"

namespace sedrock::app {

void read_calibration_config(Config& c, CalibrationTargets& t) {
  t.target_e_pa = c.number("calibrate.target_e_pa", t.target_e_pa);
  t.target_peak_pa = c.number("calibrate.target_peak_pa", t.target_peak_pa);
  t.kn0_N_m = c.number("calibrate.kn0_N_m", t.kn0_N_m);
  t.strength_scale0 = c.number("calibrate.strength_scale0", t.strength_scale0);
  t.tolerance = c.number("calibrate.tolerance", t.tolerance);
  const long it = c.integer("calibrate.max_iterations", t.max_iterations);
  if (it < 1 || it > 50) throw dem::InputError("'calibrate.max_iterations' must lie in 1..50, got " + std::to_string(it));
  t.max_iterations = int(it);
}

void check_calibration_targets(const CalibrationTargets& t) {
  if (!(t.target_e_pa > 0) || !std::isfinite(t.target_e_pa))
    throw dem::InputError("'--target-e' (calibrate.target_e_pa) is required: a finite, positive Young's modulus (Pa)");
  if (!(t.target_peak_pa > 0) || !std::isfinite(t.target_peak_pa))
    throw dem::InputError("'--target-peak' (calibrate.target_peak_pa) is required: a finite, positive peak stress (Pa)");
  if (!std::isfinite(t.kn0_N_m)) throw dem::InputError("'--kn0' (calibrate.kn0_N_m) must be finite");
  if (!(t.strength_scale0 > 0) || !std::isfinite(t.strength_scale0))
    throw dem::InputError("'--strength-scale0' (calibrate.strength_scale0) must be finite and positive");
  if (!(t.tolerance >= 1e-4 && t.tolerance <= 0.2))
    throw dem::InputError("'--tolerance' (calibrate.tolerance) must lie in [1e-4, 0.2]");
  if (t.max_iterations < 1 || t.max_iterations > 50)
    throw dem::InputError("'--max-iterations' (calibrate.max_iterations) must lie in 1..50");
}

Json run_calibration(RunSpec base, const CalibrationTargets& t, const std::string& out) {
  check_calibration_targets(t);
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
  const double kn_ref = t.kn0_N_m > 0 ? t.kn0_N_m : base.grain_kn_N_m;
  const double kt_over_kn = base.grain_kt_N_m / base.grain_kn_N_m;
  Json evals = Json::array();
  int k = 0;
  auto evaluate = [&](const std::vector<double>& x) {
    app::RunSpec s = base;
    const double kn = kn_ref * std::exp(x[0]), scale = t.strength_scale0 * std::exp(x[1]);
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
    return std::vector<double>{std::log(e / t.target_e_pa), std::log(peak / t.target_peak_pa)};
  };
  // First the proportional update the physics suggests, in log space: E ∝ kn exactly (linear
  // contacts), and the peak ∝ the strength scale nearly (bonds break at S·A), so x ← x − f. It needs
  // no Jacobian: at small scale the peak is not smooth in kn (5% more kn moved it by −3% on the
  // golden specimen), and a finite-difference Jacobian then sends the hybrid solver astray. If it has
  // not converged after `max_iterations` updates, GSL's hybrid solver goes on from there.
  analysis::RootResult res;
  res.x = {0.0, 0.0};
  const double ftol = std::log1p(t.tolerance);
  for (int it = 0; it < t.max_iterations; ++it) {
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
    const analysis::RootResult g = analysis::solve_roots(evaluate, res.x, ftol, t.max_iterations, 0.05);
    res = g;
    res.evaluations = k;
  }
  const double kn = kn_ref * std::exp(res.x[0]), scale = t.strength_scale0 * std::exp(res.x[1]);
  Json summary{{"app", "sedrock-calibrate"},
               {"target_youngs_modulus_pa", t.target_e_pa},
               {"target_peak_stress_pa", t.target_peak_pa},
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
  return summary;
}

}  // namespace sedrock::app
