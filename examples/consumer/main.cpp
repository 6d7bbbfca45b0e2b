// Drops one sphere on a floor with sedrock::dem, voxelizes a simple cubic cell with
// sedrock::voxel, fits a line with sedrock::analysis, and reads a sedimentation config with
// sedrock::stages (the apps' own reader, unknown keys refused): proof that the installed package
// links.
#include <cmath>
#include <cstdio>

#include "sedrock/analysis/least_squares.hpp"
#include "sedrock/dem/system.hpp"
#include "sedrock/stages/config.hpp"
#include "sedrock/stages/stage_sediment.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"

int main() {
  sedrock::dem::SystemConfig c;
  c.material.kn_N_m = 100;
  c.material.gamma_n_per_s = 5e4;
  sedrock::dem::System s(c);
  s.add_grain({0, 0, 2e-4}, 1e-4, 0);
  s.add_wall({0, 0, 0}, {0, 0, 1});
  s.run(20000);
  std::vector<sedrock::voxel::Sphere> one{{{0.5e-3, 0.5e-3, 0.5e-3}, 0.5e-3}};
  const auto lattice = sedrock::voxel::make_lattice(sedrock::voxel::box_from_region({0, 1e-3, 0, 1e-3, 0, 1e-3}), 2e-5);
  const double phi = sedrock::voxel::porosity(sedrock::voxel::rasterize_spheres(one, lattice).to_volume());
  const auto fit = sedrock::analysis::fit_line({0, 1, 2}, {1, 3, 5});
  toml::table t;
  t.insert("seed", 7);
  sedrock::app::Config cfg = sedrock::app::Config::from_table(t, "(consumer)");
  const sedrock::app::SedimentPlan plan = sedrock::app::read_sediment_plan(cfg, {});
  cfg.reject_unknown();
  std::printf("sphere rests at z = %.6e m; cubic-cell porosity %.4f (exact %.4f); slope %.1f; "
              "a sedimentation plan of %ld grains, seed %llu\n",
              s.position_m(0).z(), phi, 1 - M_PI / 6, fit.slope, static_cast<long>(plan.setup.n_grains),
              static_cast<unsigned long long>(plan.setup.seed));
  return std::abs(phi - (1 - M_PI / 6)) < 0.01 && fit.slope == 2.0 && plan.setup.seed == 7 ? 0 : 1;
}
