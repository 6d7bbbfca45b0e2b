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
  sys.set_stats_interval(opt.check_every);
  while (sys.step_count() < opt.max_steps) {
    sys.step();
    const long s = sys.step_count();
    const bool check = s % opt.check_every == 0;
    // Progress is reported on check steps only (the statistics are computed there).
    const bool report = check && hooks.progress && hooks.progress_every > 0 && (s / opt.check_every) % std::max(1L, hooks.progress_every / opt.check_every) == 0;
    // The periodic hook (checkpoints) runs after this step's check, and not at all on the step
    // that converges: a run resumed from a checkpoint starts with the next step, so a checkpoint
    // written before a converging check would step past it (found by the kill -9 test).
    if (!check && !report) {
      if (hooks.periodic_due(s)) hooks.periodic(sys);
      continue;
    }
    if (check) {
      const long lost = sys.grains_behind_walls();
      if (lost > 0)
        throw SimulationError("step " + std::to_string(s) + ": " + std::to_string(lost) +
                              " grains have passed through a wall (a time step far too large? dt = " +
                              format_g(sys.dt_s()) + " s, stability limit sqrt(m_min/Kn) = " +
                              format_g(sys.critical_dt_s()) + " s)");
    }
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
    const double floating = double(st.floating) / double(sys.size());
    if (check && s >= opt.min_steps && ratio < opt.criterion && floating <= opt.max_floating_fraction) {
      res.converged = true;
      break;
    }
    if (hooks.periodic_due(s)) hooks.periodic(sys);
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
  SystemConfig c = config;
  c.dimension = setup.dimension;
  if (setup.periodic_sides)
    for (int a = 0; a < up; ++a) {
      po.periodic[std::size_t(a)] = true;
      c.periodic[std::size_t(a)] = true;
      c.period_lo_m[std::size_t(a)] = setup.box.lo[std::size_t(a)];
      c.period_hi_m[std::size_t(a)] = setup.box.hi[std::size_t(a)];
    }
  placed = place_random(radii, setup.box, rng, po);
  placed.periodic = po.periodic;
  System sys(c);
  sys.add_pack(placed);
  Box walls = placed.box;
  sys.add_box_walls(walls, /*with_top=*/false);
  return sys;
}

}  // namespace sedrock::dem

namespace sedrock::dem {

System drop_grains(const SedimentSetup& setup, const SystemConfig& config, const DropOptions& drop,
                   const RunHooks& hooks) {
  if (setup.n_grains < 1) throw InputError("'grains' must be >= 1");
  if (setup.periodic_sides) throw InputError("'pack.periodic_sides': dropping grains needs walled sides (use random placement)");
  if (drop.interval_steps < 0) throw InputError("'drop.interval_steps' must be >= 0 (0: automatic)");
  if (!(drop.release_speed_m_s >= 0) || !std::isfinite(drop.release_speed_m_s))
    throw InputError("'drop.release_speed_m_s' must be finite and >= 0");
  setup.sizes.validate();
  Random rng(setup.seed);
  const auto radii = setup.sizes.sample(rng, std::size_t(setup.n_grains));
  double rmax = 0;
  for (double r : radii) rmax = std::max(rmax, r);
  const Box& b = setup.box;
  for (int a = 0; a < 2; ++a)
    if (!(b.extent(a) > 2 * rmax)) throw InputError("'box' is not wider than the largest grain");
  const double z_release = drop.release_height_m > 0 ? drop.release_height_m : b.hi[2] - rmax;
  if (!(z_release > b.lo[2] + rmax)) throw InputError("'drop.release_height_m' is below the floor");
  if (!(drop.release_slab_m >= 0)) throw InputError("'drop.release_slab_m' must be >= 0");
  const double z_slab_lo = std::max(b.lo[2] + rmax, z_release - drop.release_slab_m);
  // Automatic interval: grains cross the slab at about the release speed (or fall through it
  // from rest); release no faster than keeps the slab below 10% solid.
  long interval = drop.interval_steps;
  if (interval == 0) {
    const double slab = std::max(z_release - z_slab_lo, 2 * rmax);
    const double g = std::max(config.gravity_m_s2.norm(), 1e-12);
    const double v = std::max(drop.release_speed_m_s, std::sqrt(g * slab));
    const double residence_steps = slab / v / config.dt_s;
    const double slab_volume = b.extent(0) * b.extent(1) * slab;
    const double grain_volume = 4.0 / 3.0 * M_PI * setup.sizes.mean_r3();
    interval = std::max(1L, long(std::ceil(grain_volume * residence_steps / (0.1 * slab_volume))));
  }
  SystemConfig c = config;
  c.dimension = 3;
  c.scale_radius_m = rmax;
  System sys(c);
  sys.add_box_walls(b, /*with_top=*/false);
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double r = radii[k];
    bool placed = false;
    for (int t = 0; t < drop.max_attempts && !placed; ++t) {
      const Vec3 x(rng.uniform(b.lo[0] + r, b.hi[0] - r), rng.uniform(b.lo[1] + r, b.hi[1] - r),
                   rng.uniform(z_slab_lo, z_release));
      placed = true;
      for (std::size_t i = 0; i < sys.size(); ++i) {
        const double rs = sys.radius_m(int(i)) + r;
        if ((sys.position_m(int(i)) - x).squaredNorm() < rs * rs) {
          placed = false;
          break;
        }
      }
      if (placed) {
        const int i = sys.add_grain(x, r, std::int64_t(k));
        sys.set_velocity(i, Vec3(0, 0, -drop.release_speed_m_s));
      }
    }
    if (!placed)
      throw InputError("more grains than fit: no free release spot for grain " + std::to_string(k) +
                       " at z = " + std::to_string(z_release) + " m (the pack reached the release height)");
    sys.initialize();  // first grain: scales and forces; later: re-checks dt for the new grain
    for (long s = 0; s < interval; ++s) {
      sys.step();
      if (hooks.progress && hooks.progress_every > 0 && sys.step_count() % hooks.progress_every == 0) {
        Progress p;
        p.step = sys.step_count();
        p.figure = double(k + 1);
        p.target = double(radii.size());
        hooks.progress(p);
      }
    }
  }
  return sys;
}

}  // namespace sedrock::dem
