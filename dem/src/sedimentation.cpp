// Settling loop with the paper's equilibrium criterion, and the sedimentation set-up.
#include "sedrock/dem/sedimentation.hpp"

#include <chrono>
#include <cmath>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/placement.hpp"

namespace sedrock::dem {

SettleResult settle(System& sys, const SettleOptions& opt, const RunHooks& hooks) {
  if (!(opt.criterion > 0) || !std::isfinite(opt.criterion))
    throw InputError("'criterion' must be finite and positive");
  if (opt.check_every < 1) throw InputError("'check_every' must be >= 1");
  const auto t0 = std::chrono::steady_clock::now();
  const long start = sys.step_count();
  SettleResult res;
  double first_log = 0, first_step = -1;
  sys.initialize();
  while (sys.step_count() < opt.max_steps) {
    sys.step();
    const long s = sys.step_count();
    if (hooks.periodic && hooks.periodic_every > 0 && s % hooks.periodic_every == 0) hooks.periodic(sys);
    const bool check = s % opt.check_every == 0;
    const bool report = hooks.progress && hooks.progress_every > 0 && s % hooks.progress_every == 0;
    if (!check && !report) continue;
    const auto& st = sys.stats();
    const double ratio = opt.measure == EquilibriumMeasure::MeanRatio ? st.mean_ratio() : st.max_ratio();
    res.ratio = ratio;
    if (report) {
      Progress p;
      p.step = s;
      p.figure = ratio;
      p.target = opt.criterion;
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      // Time left: extrapolate the log of the ratio linearly from the first contact-bearing report.
      if (ratio < 1e299 && ratio > 0) {
        if (first_step < 0) {
          first_step = double(s);
          first_log = std::log(ratio);
        } else if (std::log(ratio) < first_log) {
          const double rate = (first_log - std::log(ratio)) / (double(s) - first_step);
          const double steps_left = (std::log(ratio) - std::log(opt.criterion)) / rate;
          p.eta_s = std::max(0.0, steps_left) * p.elapsed_s / double(s - start);
        }
      }
      hooks.progress(p);
    }
    if (check && s >= opt.min_steps && ratio < opt.criterion) {
      res.converged = true;
      break;
    }
  }
  res.steps = sys.step_count();
  return res;
}

System make_sediment_system(const SedimentSetup& setup, const SystemConfig& config, Pack& placed) {
  if (setup.n_grains < 1) throw InputError("'grains' must be >= 1");
  setup.sizes.validate();
  for (int a = 0; a < setup.dimension; ++a)
    if (!(setup.box.extent(a) > 0)) throw InputError("'box' must have positive extent on every axis");
  // A pack that cannot fit: even at random close packing it would overflow the box.
  const int up = setup.dimension - 1;
  double footprint = setup.box.extent(0) * (setup.dimension == 3 ? setup.box.extent(1) : 1.0);
  const double r3 = setup.sizes.mean_r3();
  const double vol = setup.dimension == 3 ? double(setup.n_grains) * 4.0 / 3.0 * M_PI * r3
                                          : double(setup.n_grains) * M_PI * std::pow(r3, 2.0 / 3.0);
  const double height_needed = vol / (0.64 * footprint);
  if (height_needed > setup.box.extent(up))
    throw InputError("more grains than fit: " + std::to_string(setup.n_grains) +
                     " grains need a settled height of about " + std::to_string(height_needed) +
                     " m at 64% solid, above the box height " + std::to_string(setup.box.extent(up)) + " m");
  Random rng(setup.seed);
  const auto radii = setup.sizes.sample(rng, std::size_t(setup.n_grains));
  PlacementOptions po;
  po.dimension = setup.dimension;
  po.max_solid_fraction = setup.max_placement_solid_fraction;
  placed = place_random(radii, setup.box, rng, po);
  SystemConfig c = config;
  c.dimension = setup.dimension;
  System sys(c);
  sys.add_pack(placed);
  Box walls = placed.box;
  sys.add_box_walls(walls, /*with_top=*/false);
  return sys;
}

}  // namespace sedrock::dem
