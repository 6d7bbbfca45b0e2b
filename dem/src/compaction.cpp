// Wall-driven compaction and the vertical-shift comparison.
#include "sedrock/dem/compaction.hpp"

#include <chrono>
#include <cmath>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"

namespace sedrock::dem {

System make_compaction_system(const Pack& pack, const CompactionPlan& plan, const SystemConfig& config,
                              double wall_friction, CompactionGeometry& geom) {
  if (!(plan.target_reduction > 0 && plan.target_reduction < 1))
    throw InputError("'reduction' must lie in (0, 1), got " + std::to_string(plan.target_reduction));
  if (!(plan.strain_rate_per_s > 0) || !std::isfinite(plan.strain_rate_per_s))
    throw InputError("'strain_rate_per_s' must be finite and positive");
  const int nd = pack.dimension;
  if (!plan.axes[0] && !plan.axes[1] && !plan.axes[2]) throw InputError("'axes': no compaction axis chosen");
  if (nd == 2 && plan.axes[2]) throw InputError("'axes': a 2D pack cannot be compacted along z");
  SystemConfig c = config;
  c.dimension = nd;
  System sys(c);
  sys.add_pack(pack);
  geom.box = pack.box;
  const int up = nd - 1;
  for (int a = 0; a < nd; ++a) {
    if (!plan.axes[std::size_t(a)]) continue;
    double top = -1e300;
    for (const auto& g : pack.grains) top = std::max(top, (a == 0 ? g.x : a == 1 ? g.y : g.z) + g.r);
    geom.box.hi[std::size_t(a)] = top;
    geom.h0[std::size_t(a)] = top - geom.box.lo[std::size_t(a)];
  }
  // Walls: lower faces on every axis, upper faces on lateral axes and on compacted axes.
  for (int a = 0; a < nd; ++a) {
    Vec3 n = Vec3::Zero();
    n[a] = 1;
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    lo[a] = geom.box.lo[std::size_t(a)];
    hi[a] = geom.box.hi[std::size_t(a)];
    double area = 1;
    for (int o = 0; o < nd; ++o)
      if (o != a) area *= geom.box.extent(o);
    if (nd == 2) area *= c.disk_thickness_m;
    const int wl = sys.add_wall(lo, n);
    sys.set_wall_area(wl, area);
    if (a != up || plan.axes[std::size_t(a)]) {
      const int wh = sys.add_wall(hi, -n);
      sys.set_wall_area(wh, area);
      if (plan.axes[std::size_t(a)]) geom.moving_wall[std::size_t(a)] = wh;
    }
  }
  if (wall_friction >= 0)
    for (int w = 0; w < sys.wall_count(); ++w) sys.set_wall_friction(w, wall_friction);
  return sys;
}

namespace {
double reduction_now(const System& sys, const CompactionGeometry& g) {
  double ratio = 1;
  for (int a = 0; a < 3; ++a) {
    const int w = g.moving_wall[std::size_t(a)];
    if (w < 0) continue;
    const double h = sys.wall_point_m(w)[a] - g.box.lo[std::size_t(a)];
    ratio *= h / g.h0[std::size_t(a)];
  }
  return 1 - ratio;
}
}  // namespace

CompactionResult compact(System& sys, const CompactionPlan& plan, const CompactionGeometry& geom,
                         const RunHooks& hooks) {
  const auto t0 = std::chrono::steady_clock::now();
  const long start = sys.step_count();
  sys.initialize();
  sys.set_stats_interval(1000);  // only the wall forces are needed every step
  auto set_speed = [&](double rate) {
    for (int a = 0; a < 3; ++a) {
      const int w = geom.moving_wall[std::size_t(a)];
      if (w < 0) continue;
      Vec3 v = Vec3::Zero();
      v[a] = -rate * geom.h0[std::size_t(a)];
      sys.set_wall_velocity(w, v);
    }
  };
  CompactionResult res;
  double red = reduction_now(sys, geom);
  if (red < plan.target_reduction) set_speed(plan.strain_rate_per_s);
  while (red < plan.target_reduction && sys.step_count() < plan.max_steps) {
    // Do not overshoot: the last step moves the wall just far enough.
    sys.step();
    red = reduction_now(sys, geom);
    const long s = sys.step_count();
    if (hooks.periodic_due(s)) hooks.periodic(sys);
    if (hooks.progress && hooks.progress_every > 0 && s % hooks.progress_every == 0) {
      Progress p;
      p.step = s;
      p.figure = red;
      p.target = plan.target_reduction;
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double frac = red > 0 ? red / plan.target_reduction : 0;
      if (frac > 0) p.eta_s = p.elapsed_s * (1 - frac) / frac;
      hooks.progress(p);
    }
  }
  res.reached_target = red >= plan.target_reduction;
  set_speed(0);
  sys.run(plan.relax_steps);
  (void)start;
  res.steps = sys.step_count();
  res.reduction = reduction_now(sys, geom);
  for (int a = 0; a < 3; ++a) {
    const int w = geom.moving_wall[std::size_t(a)];
    if (w < 0) continue;
    res.wall_stress_pa = sys.wall_stress_pa(w);
    break;
  }
  res.final_box = geom.box;
  for (int a = 0; a < 3; ++a)
    if (geom.moving_wall[std::size_t(a)] >= 0)
      res.final_box.hi[std::size_t(a)] = sys.wall_point_m(geom.moving_wall[std::size_t(a)])[a];
  // Inertial number with the mean grain diameter.
  double dsum = 0;
  for (std::size_t i = 0; i < sys.size(); ++i) dsum += 2 * sys.radius_m(int(i));
  const double dbar = dsum / double(sys.size());
  if (res.wall_stress_pa > 0)
    res.max_inertial_number = plan.strain_rate_per_s * dbar *
                              std::sqrt(sys.config().material.density_kg_m3 / res.wall_stress_pa);
  return res;
}

Pack vertical_shift(const Pack& pack, double reduction) {
  if (!(reduction > 0 && reduction < 1))
    throw InputError("'reduction' must lie in (0, 1), got " + std::to_string(reduction));
  const int up = pack.dimension - 1;
  const double z0 = pack.box.lo[std::size_t(up)];
  const double h0 = pack_top(pack) - z0;
  const double target = z0 + (1 - reduction) * h0;
  auto coord = [&](const Grain& g) { return up == 2 ? g.z : g.y; };
  auto top_for = [&](double s) {
    double t = -1e300;
    for (const auto& g : pack.grains) t = std::max(t, z0 + s * (coord(g) - z0) + g.r);
    return t;
  };
  double lo = 0, hi = 1;
  if (top_for(lo) > target) throw InputError("vertical shift: reduction too large for the largest grain");
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (top_for(mid) > target ? hi : lo) = mid;
  }
  Pack out = pack;
  for (auto& g : out.grains) {
    double& z = up == 2 ? g.z : g.y;
    z = z0 + lo * (z - z0);
  }
  out.box.hi[std::size_t(up)] = target;
  return out;
}

}  // namespace sedrock::dem
