// The closed-form transport study of docs/transport.md: permeability and formation factor of the
// slit, the square duct and the simple cubic sphere arrays (Zick & Homsy 1982, Maxwell) against
// resolution, printed as CSV. scripts/transport-closed-forms.sh runs it.
//   transport_study slit H...            (h = H/2; k and F)
//   transport_study duct A...
//   transport_study spheres C N...       (solid fraction C, cells of N voxels)
//   transport_study tau C N TAU...       (one sphere cell, k for each τ+)
// Options after the case: --threads T, --tolerance TOL.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sedrock/voxel/conduction.hpp"
#include "sedrock/voxel/stokes_lbm.hpp"
#include "transport_cases.hpp"

using namespace sedrock::voxel;
namespace tc = sedrock::voxel::testing;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: transport_study slit|duct|spheres|tau ARGS... [--threads T] [--tolerance TOL]\n");
    return 2;
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  StokesOptions so;
  ConductionOptions co;
  std::vector<double> nums;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--threads" && i + 1 < args.size()) so.threads = co.threads = std::atoi(args[++i].c_str());
    else if (args[i] == "--tolerance" && i + 1 < args.size()) so.tolerance = std::atof(args[++i].c_str());
    else if (args[i] == "--tau" && i + 1 < args.size()) so.tau = std::atof(args[++i].c_str());
    else if (args[i] == "--no-flow") so.max_steps = 1;
    else if (args[i] == "--magic" && i + 1 < args.size()) so.magic = std::atof(args[++i].c_str());
    else nums.push_back(std::atof(args[i].c_str()));
  }
  TransportBoundaries periodic;
  periodic.periodic = true;
  const std::string kind = args[0];
  std::printf("case,resolution,parameter,k_voxel2,k_exact_voxel2,k_error,F,F_exact,F_error,steps,cg_iterations\n");
  if (kind == "slit" || kind == "duct") {
    for (double res : nums) {
      const auto n = static_cast<std::int64_t>(res);
      const LabelVolume v = kind == "slit" ? tc::slit(n / 2, n) : tc::square_duct(n);
      const StokesResult s = solve_stokes(v, 0, periodic, so);
      const ConductionResult c = solve_conduction(v, 0, periodic, co);
      const double phi = kind == "slit" ? 0.5 : double(n * n) / double((n + 2) * (n + 2));
      const double k_exact = kind == "slit" ? tc::slit_permeability(n / 2, n) : phi * tc::square_duct_permeability(n);
      const double f_exact = 1.0 / phi;
      std::printf("%s,%ld,-,%.8g,%.8g,%.3e,%.8g,%.8g,%.3e,%ld,%ld\n", kind.c_str(), long(n), s.permeability_voxel2, k_exact,
                  s.permeability_voxel2 / k_exact - 1, c.formation_factor, f_exact, c.formation_factor / f_exact - 1,
                  s.steps, c.iterations);
      std::fflush(stdout);
    }
    return 0;
  }
  if (kind == "spheres" || kind == "tau") {
    const double c = nums.at(0);
    double K = 0;
    for (const auto& z : tc::zick_homsy())
      if (std::abs(z.c - c) < 1e-9) K = z.K;
    if (K == 0) {
      std::fprintf(stderr, "solid fraction %g is not in the Zick & Homsy table\n", c);
      return 2;
    }
    const std::size_t first = kind == "spheres" ? 1 : 2;
    for (std::size_t i = first; i < nums.size(); ++i) {
      const auto n = static_cast<std::int64_t>(kind == "spheres" ? nums[i] : nums.at(1));
      if (kind == "tau") so.tau = nums[i];
      double a = 0;
      const LabelVolume v = tc::sphere_cell(n, c, &a);
      const StokesResult s = solve_stokes(v, 0, periodic, so);
      const double k_exact = tc::sphere_array_permeability(a, c, K);
      double f = 0, f_exact = 0;
      long cg = 0;
      if (kind == "spheres" && c < 0.1) {
        const ConductionResult cr = solve_conduction(v, 0, periodic, co);
        f = cr.formation_factor;
        f_exact = tc::maxwell_formation_factor(c);
        cg = cr.iterations;
      }
      std::printf("sphere c=%g,%ld,a=%.3f tau=%.3f,%.8g,%.8g,%.3e,%.8g,%.8g,%.3e,%ld,%ld\n", c, long(n), a, s.tau,
                  s.permeability_voxel2, k_exact, s.permeability_voxel2 / k_exact - 1, f, f_exact,
                  f_exact > 0 ? f / f_exact - 1 : 0.0, s.steps, cg);
      std::fflush(stdout);
    }
    return 0;
  }
  if (kind == "column") {  // column C N CELLS: CELLS sphere cells along z between reservoirs vs the cell
    const double c = nums.at(0);
    const auto n = static_cast<std::int64_t>(nums.at(1));
    const auto cells = static_cast<std::int64_t>(nums.at(2));
    const LabelVolume cell = tc::sphere_cell(n, c);
    LabelVolume column = tc::empty_volume(n, n, n * cells);
    for (std::int64_t k = 0; k < n * cells; ++k)
      for (std::int64_t j = 0; j < n; ++j)
        for (std::int64_t i = 0; i < n; ++i) column.labels[column.index(i, j, k)] = cell.at(i, j, k % n);
    TransportBoundaries b;
    b.lateral_periodic = {true, true, false};
    if (nums.size() > 3) b.reservoir_layers = static_cast<int>(nums[3]);
    so.progress = [](long step, double k, double res) {
      if (step % 2000 == 0) std::fprintf(stderr, "step %ld k %.8g residual %.3e\n", step, k, res);
      return true;
    };
    const StokesResult p = solve_stokes(cell, 2, periodic, so);
    const StokesResult r = solve_stokes(column, 2, b, so);
    const ConductionResult fp = solve_conduction(cell, 2, periodic, co);
    const ConductionResult fr = solve_conduction(column, 2, b, co);
    std::printf("column c=%g,%ld,cells=%ld layers=%d,%.8g,%.8g,%.3e,%.8g,%.8g,%.3e,%ld,%ld\n", c, long(n), long(cells),
                b.reservoir_layers, r.permeability_voxel2, p.permeability_voxel2, r.permeability_voxel2 / p.permeability_voxel2 - 1,
                fr.formation_factor, fp.formation_factor, fr.formation_factor / fp.formation_factor - 1, r.steps, fr.iterations);
    return 0;
  }
  std::fprintf(stderr, "unknown case '%s'\n", kind.c_str());
  return 2;
}
