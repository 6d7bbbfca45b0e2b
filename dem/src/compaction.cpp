// Wall-driven compaction and the vertical-shift comparison.
#include "sedrock/dem/compaction.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"

namespace sedrock::dem {

H0Rule parse_h0_rule(const std::string& name) {
  if (name == "top") return H0Rule::Top;
  if (name == "half_density") return H0Rule::HalfDensity;
  if (name == "seated") return H0Rule::Seated;
  throw InputError("'compact.h0_rule' must be top, half_density or seated, got '" + name + "'");
}

std::string h0_rule_name(H0Rule r) {
  return r == H0Rule::Top ? "top" : r == H0Rule::HalfDensity ? "half_density" : "seated";
}

System make_compaction_system(const Pack& pack, const CompactionPlan& plan, const SystemConfig& config,
                              const CompactionWallFriction& friction, CompactionGeometry& geom) {
  if (!(plan.seat_stress_factor > 0) || !std::isfinite(plan.seat_stress_factor))
    throw InputError("'compact.seat_stress_factor' must be finite and positive");
  if (!(plan.target_reduction > 0 && plan.target_reduction < 1))
    throw InputError("'reduction' must lie in (0, 1), got " + std::to_string(plan.target_reduction));
  if (!(plan.strain_rate_per_s > 0) || !std::isfinite(plan.strain_rate_per_s))
    throw InputError("'strain_rate_per_s' must be finite and positive");
  const int nd = pack.dimension;
  if (!plan.axes[0] && !plan.axes[1] && !plan.axes[2]) throw InputError("'axes': no compaction axis chosen");
  if (nd == 2 && plan.axes[2]) throw InputError("'axes': a 2D pack cannot be compacted along z");
  SystemConfig c = config;
  c.dimension = nd;
  for (int a = 0; a < 3; ++a)
    if (pack.periodic[std::size_t(a)]) {
      if (plan.axes[std::size_t(a)]) throw InputError("'axes': cannot compact along a periodic axis of the pack");
      c.periodic[std::size_t(a)] = true;
      c.period_lo_m[std::size_t(a)] = pack.box.lo[std::size_t(a)];
      c.period_hi_m[std::size_t(a)] = pack.box.hi[std::size_t(a)];
    }
  System sys(c);
  sys.add_pack(pack);
  geom.box = pack.box;
  const int up = nd - 1;
  for (int a = 0; a < nd; ++a) {
    if (!plan.axes[std::size_t(a)]) continue;
    double top = -1e300;
    for (const auto& g : pack.grains) top = std::max(top, (a == 0 ? g.x : a == 1 ? g.y : g.z) + g.r);
    geom.box.hi[std::size_t(a)] = top;
    geom.h0_top[std::size_t(a)] = top - geom.box.lo[std::size_t(a)];
    geom.h0[std::size_t(a)] = geom.h0_top[std::size_t(a)];
    if (a == up && nd == 3 && plan.h0_rule == H0Rule::HalfDensity)
      geom.h0[std::size_t(a)] = pack_top_half_density(pack, plan.h0_bin_m) - geom.box.lo[std::size_t(a)];
  }
  if (plan.h0_rule == H0Rule::Seated && config.gravity_m_s2.norm() == 0)
    throw InputError("'compact.h0_rule' = seated needs gravity (the self-weight stress is its reference)");
  // Walls: lower faces on every axis, upper faces on lateral axes and on compacted axes.
  for (int a = 0; a < nd; ++a) {
    if (pack.periodic[std::size_t(a)]) continue;  // no walls across a periodic axis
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
  // Walls were added per axis: lower, then upper (absent for an uncompacted vertical axis).
  int w = 0;
  for (int a = 0; a < nd; ++a) {
    if (pack.periodic[std::size_t(a)]) continue;
    const bool has_upper = a != up || plan.axes[std::size_t(a)];
    const double lo_mu = a == up ? friction.floor : friction.sides;
    const double hi_mu = a == up ? friction.platen : friction.sides;
    if (lo_mu >= 0) sys.set_wall_friction(w, lo_mu);
    ++w;
    if (has_upper) {
      if (hi_mu >= 0) sys.set_wall_friction(w, hi_mu);
      ++w;
    }
  }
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
  CompactionGeometry g = geom;  // the Seated rule sets H0 on the way down
  const int up = sys.config().dimension - 1;
  const int up_wall = g.moving_wall[std::size_t(up)];
  bool seated = plan.h0_rule != H0Rule::Seated || up_wall < 0;
  double seat_stress_pa = 0;
  if (!seated) {
    double weight = 0;
    for (std::size_t i = 0; i < sys.size(); ++i) weight += sys.mass_kg(int(i)) * sys.config().gravity_m_s2.norm();
    double area = 1;
    for (int a = 0; a < sys.config().dimension; ++a)
      if (a != up) area *= g.box.extent(a);
    if (sys.config().dimension == 2) area *= sys.config().disk_thickness_m;
    seat_stress_pa = plan.seat_stress_factor * weight / area;
    g.h0[std::size_t(up)] = g.h0_top[std::size_t(up)];  // until seated: reductions from the top
    // A resumed run was seated before its checkpoint: its H0 is in the protocol state.
    std::istringstream st(sys.protocol_state());
    std::string w1, w2, h0_text;
    long step = -1;
    if (st >> w1 >> w2 >> h0_text >> step && w1 == "compaction" && w2 == "seated") {
      const double h0 = std::strtod(h0_text.c_str(), nullptr);
      if (!(h0 > 0) || !std::isfinite(h0)) throw InputError("checkpoint: a corrupt seated height '" + h0_text + "'");
      g.h0[std::size_t(up)] = h0;
      res.seated_step = step;
      seated = true;
    }
  }
  double red = reduction_now(sys, g);
  if (red < plan.target_reduction) set_speed(plan.strain_rate_per_s);
  while (red < plan.target_reduction && sys.step_count() < plan.max_steps) {
    // Do not overshoot: the last step moves the wall just far enough.
    sys.step();
    if (!seated && sys.wall_stress_pa(up_wall) >= seat_stress_pa) {
      seated = true;
      g.h0[std::size_t(up)] = sys.wall_point_m(up_wall)[up] - g.box.lo[std::size_t(up)];
      res.seated_step = sys.step_count();
      std::ostringstream st;
      st << "compaction seated " << std::hexfloat << g.h0[std::size_t(up)] << ' ' << res.seated_step;
      sys.set_protocol_state(st.str());
    }
    red = seated ? reduction_now(sys, g) : -1;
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
  res.reduction = reduction_now(sys, g);
  for (int a = 0; a < 3; ++a)
    if (g.moving_wall[std::size_t(a)] >= 0) {
      res.h0_m = g.h0[std::size_t(a)];
      break;
    }
  for (int a = 0; a < 3; ++a) {
    const int w = geom.moving_wall[std::size_t(a)];
    if (w < 0) continue;
    res.wall_stress_pa = sys.wall_stress_pa(w);
    break;
  }
  res.final_box = g.box;
  for (int a = 0; a < 3; ++a)
    if (g.moving_wall[std::size_t(a)] >= 0)
      res.final_box.hi[std::size_t(a)] = sys.wall_point_m(g.moving_wall[std::size_t(a)])[a];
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
  const double s = 1 - reduction;
  Pack out = pack;
  for (auto& g : out.grains) {
    double& z = up == 2 ? g.z : g.y;
    z = z0 + s * (z - z0);
  }
  out.box.hi[std::size_t(up)] = z0 + s * (pack_top(pack) - z0);
  return out;
}

}  // namespace sedrock::dem
