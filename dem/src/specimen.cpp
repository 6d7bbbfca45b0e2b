// Specimen genesis by radius growth (PFC style) and bond installation.
#include "sedrock/dem/specimen.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/placement.hpp"

namespace sedrock::dem {

namespace {
void positive(double v, const char* field) {
  if (!std::isfinite(v) || !(v > 0))
    throw InputError(std::string("'") + field + "' must be finite and positive, got " + std::to_string(v));
}

double mean_wall_stress(const System& s) {
  double sum = 0;
  for (int w = 0; w < s.wall_count(); ++w) sum += s.wall_stress_pa(w);
  return sum / s.wall_count();
}

double mean_overlap_m(const System& s) {
  const auto ov = s.overlaps_m();
  double sum = 0;
  for (double o : ov) sum += o;
  return ov.empty() ? 0 : sum / double(ov.size());
}

/// Surface-to-surface gaps (m; negative: overlaps) of each grain with `which[i]` set to its
/// neighbours closer than `range_m` and to the walls, sorted ascending.
std::vector<std::vector<double>> surface_gaps_m(System& s, const std::vector<char>& which, double range_m) {
  std::vector<std::vector<double>> gaps(s.size());
  for (const auto& [i, j] : s.pairs_within_gap(range_m)) {
    if (!which[std::size_t(i)] && !which[std::size_t(j)]) continue;
    const double g = (s.position_m(j) - s.position_m(i)).norm() - s.radius_m(i) - s.radius_m(j);
    if (which[std::size_t(i)]) gaps[std::size_t(i)].push_back(g);
    if (which[std::size_t(j)]) gaps[std::size_t(j)].push_back(g);
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!which[i]) continue;
    for (int w = 0; w < s.wall_count(); ++w)
      gaps[i].push_back((s.position_m(int(i)) - s.wall_point_m(w)).dot(s.wall(w).normal) - s.radius_m(int(i)));
    std::sort(gaps[i].begin(), gaps[i].end());
  }
  return gaps;
}

long count_floaters(const System& s, int min_contacts, std::vector<int>* which = nullptr) {
  const auto c = s.contact_counts(true);
  long n = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i] < min_contacts) {
      ++n;
      if (which) which->push_back(int(i));
    }
  return n;
}
}  // namespace

void check_specimen_plan(const SpecimenPlan& plan, const SystemConfig& config) {
  System::validate_config(config);
  const int nd = plan.dimension;
  if (nd != 2 && nd != 3) throw InputError("'dimension' must be 2 or 3");
  for (int a = 0; a < nd; ++a) positive(plan.size_m[std::size_t(a)], a == 0 ? "width_m" : a == 1 ? (nd == 2 ? "height_m" : "depth_m") : "height_m");
  positive(plan.r_min_m, "r_min_m");
  positive(plan.r_max_m, "r_max_m");
  if (plan.r_min_m > plan.r_max_m) throw InputError("'r_min_m' > 'r_max_m'");
  if (plan.n_grains < 2) throw InputError("'n_grains' must be at least 2, got " + std::to_string(plan.n_grains));
  positive(plan.seating_stress_pa, "seating_stress_pa");
  positive(plan.growth_per_step, "growth_per_step");
  positive(plan.jam_growth, "jam_growth");
  positive(plan.relax_ratio, "relax_ratio");
  if (!std::isfinite(plan.genesis_drag_per_s) || plan.genesis_drag_per_s < 0)
    throw InputError("'genesis_drag_per_s' must be finite and >= 0");
  if (plan.relax_max_steps < 1) throw InputError("'relax_max_steps' must be >= 1");
  if (plan.jam_max_cycles < 1) throw InputError("'jam_max_cycles' must be >= 1");
  if (!(plan.placement_solid_fraction > 0 && plan.placement_solid_fraction < (nd == 2 ? 0.5 : 0.35)))
    throw InputError("'placement_solid_fraction' must lie in (0, " + std::string(nd == 2 ? "0.5" : "0.35") +
                     ") (random placement jams above)");
  for (int a = 0; a < nd; ++a)
    if (plan.size_m[std::size_t(a)] < 8 * plan.r_max_m)
      throw InputError("the specimen is too small for its grains: side " + std::to_string(plan.size_m[std::size_t(a)]) +
                       " m is less than 8 r_max");
  const double box_measure = nd == 2 ? plan.size_m[0] * plan.size_m[1] : plan.size_m[0] * plan.size_m[1] * plan.size_m[2];
  const double rm = 0.5 * (plan.r_min_m + plan.r_max_m);
  const double grain_measure = nd == 2 ? M_PI * rm * rm : 4.0 / 3.0 * M_PI * rm * rm * rm;
  if (plan.n_grains * grain_measure > (nd == 2 ? 0.95 : 0.75) * box_measure)
    throw InputError("'n_grains': " + std::to_string(plan.n_grains) + " grains do not fit in the box (solid fraction " +
                     std::to_string(plan.n_grains * grain_measure / box_measure) + ")");
  if (nd == 2 && config.disk_thickness_m <= 0) throw InputError("'disk_thickness_m' must be positive");
  // Too few grains for the box: the genesis grows the radii until the pack jams (solid fraction
  // ≈ 0.83 in 2D, 0.62 in 3D), so the grains would end far larger than their drawn sizes.
  const double min_fill = nd == 2 ? 0.40 : 0.30;
  if (plan.n_grains * grain_measure < min_fill * box_measure)
    throw InputError("'n_grains': " + std::to_string(plan.n_grains) + " grains at their drawn sizes fill only " +
                     format_g(plan.n_grains * grain_measure / box_measure) + " of the box (at least " + format_g(min_fill) +
                     " needed: the genesis would have to grow them far beyond r_max); use more grains or a smaller box");
}

namespace {

/// 1. The radii drawn and the grains placed at a reduced size (a solid fraction of
/// `placement_solid_fraction`) in the box, frictionless and undamped but for the local damping;
/// `shrink` is the placement's radius factor.
System placed_system(const SpecimenPlan& plan, const SystemConfig& config, double& shrink) {
  const int nd = plan.dimension;
  // 1. Draw the radii and place the grains at a reduced size.
  Random rng(plan.seed);
  std::vector<double> r(std::size_t(plan.n_grains));
  for (auto& v : r) v = rng.uniform(plan.r_min_m, plan.r_max_m);
  Box box;
  for (int a = 0; a < nd; ++a) box.hi[std::size_t(a)] = plan.size_m[std::size_t(a)];
  const double frac_full = solid_fraction(r, box, nd);
  shrink = std::pow(plan.placement_solid_fraction / frac_full, 1.0 / nd);
  std::vector<double> r0(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) r0[i] = r[i] * std::min(shrink, 1.0);
  PlacementOptions po;
  po.dimension = nd;
  po.grow_height = false;
  po.max_solid_fraction = plan.placement_solid_fraction * 1.0001;
  Pack placed = place_random(r0, box, rng, po);
  SystemConfig c = config;
  c.dimension = nd;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.friction = 0;
  c.material.local_damping = plan.genesis_local_damping;
  c.material.alpha_per_s = 0;
  c.material.gamma_n_per_s = 0;
  c.material.beta_s = 0;
  c.dt_s = config.dt_s * std::pow(std::min(shrink, 1.0), 0.5 * nd);  // masses are smaller while placed
  System sys(c);
  sys.add_pack(placed);
  sys.add_box_walls(box, true, true);
  for (int w = 0; w < sys.wall_count(); ++w) sys.set_wall_friction(w, 0.0);
  sys.initialize();
  sys.set_stats_interval(1000);
  return sys;

}

/// The genesis's running state: the system, its step count and radius factor, and the protocol's
/// steps (grow fast, seat by cycles, treat floaters).
struct Genesis {
  const SpecimenPlan& plan;
  const SystemConfig& config;
  const RunHooks& hooks;
  System sys;
  double factor;                 ///< the radii's factor from the drawn sizes
  long s = 0;                    ///< steps so far
  double r_mean = 0;             ///< the mean radius after the fast growth
  double target;                 ///< the seating stress (Pa)
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  int nd() const { return plan.dimension; }

  void progress(double figure) const {
    if (hooks.progress && hooks.progress_every > 0 && s % hooks.progress_every == 0) {
      Progress p;
      p.step = s;
      p.figure = figure;
      p.target = target;
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      hooks.progress(p);
    }
  }
  /// Radii grow fast up to a solid fraction safely below jamming, with drag.
  void grow_fast();
  /// Cycles of relaxation and uniform radius change until the mean wall stress is within the
  /// tolerance of the target (true) or `jam_max_cycles` are spent (false).
  bool seat(int& cycles);
  /// Throws SimulationError when 'max_steps' ran out.
  void check_steps() const;
  /// 3. Floaters grown to touch, wedged grains trimmed; returns the rounds done.
  int treat_floaters();
};

void Genesis::grow_fast() {
  const int nd = this->nd();
  // Radii grow fast (`growth_per_step`) up to a solid fraction safely below jamming, with a viscous
  // drag on every grain so that the kinetic energy the growth feeds in is taken out (local damping
  // alone does not slow a grain in free flight, and a "hot" pack presses on the walls without being
  // jammed). Then the pack is jammed quasi-statically, PFC's way, by cycles of a uniform radius
  // change and a relaxation to equilibrium: below the target the radii grow by `jam_growth`, or by
  // the overlap the stress asks for once the network carries load; above it they shrink by the
  // overlap in excess (the stress is proportional to the mean overlap for a jammed network). The
  // walls stay where they are: the specimen keeps its box.
  const double phi_fast = nd == 2 ? 0.80 : 0.58;
  double phi = plan.placement_solid_fraction;
  sys.set_damping(plan.genesis_local_damping, plan.genesis_drag_per_s);
  while (s < plan.max_steps && phi < phi_fast) {
    if (s % 100 == 0) sys.set_time_step(config.dt_s * std::min(1.0, std::pow(factor, 0.5 * nd)));
    sys.scale_radii(1 + plan.growth_per_step);
    factor *= 1 + plan.growth_per_step;
    phi *= std::pow(1 + plan.growth_per_step, nd);
    sys.step();
    ++s;
    progress(mean_wall_stress(sys));
  }
  sys.set_time_step(config.dt_s * std::min(1.0, std::pow(factor, 0.5 * nd)));
  r_mean = 0.5 * (plan.r_min_m + plan.r_max_m) * factor;
}

bool Genesis::seat(int& cycles) {
  double growth = plan.jam_growth;
  bool was_above = false;
  for (cycles = 0; cycles < plan.jam_max_cycles && s < plan.max_steps; ++cycles) {
    // Relax: until the unbalanced-force ratio is below `relax_ratio` (checked every 100 steps).
    sys.set_stats_interval(100);
    for (long k = 0; k < plan.relax_max_steps && s < plan.max_steps; ++k, ++s) {
      sys.step();
      progress(mean_wall_stress(sys));
      if (k % 100 != 99) continue;
      if (sys.stats().contacts > 0 && sys.stats().mean_ratio() < plan.relax_ratio) break;
      // An unjammed pack (no wall stress to speak of) flows on without reaching a small ratio:
      // nothing to wait for.
      if (k >= 2000 && mean_wall_stress(sys) < 1e-3 * target) break;
    }
    const double sigma = mean_wall_stress(sys);
    if (std::abs(sigma - target) <= plan.seating_tolerance * target) return true;
    const double mean_ov = mean_overlap_m(sys);
    if (std::getenv("SEDROCK_DEBUG_GENESIS"))
      std::fprintf(stderr, "seat %d step %ld sigma %.4g mean_ov %.4g factor %.9f ratio %.3g growth %.3g\n", cycles, s,
                   sigma, mean_ov, factor, sys.stats().mean_ratio(), growth);
    // Unjammed (no stress to speak of): grow by `growth`, a quarter of the last after every
    // overshoot. Jammed: a uniform radius change dr changes every overlap by 2 dr and the stress
    // follows the mean overlap, so dr = mean_ov (target/sigma - 1)/2, but never a shrink of more
    // than a quarter of the mean overlap per cycle (contact forces are spread widely, and a larger
    // shrink opens most contacts and unjams the pack).
    double dr;
    if (sigma < 0.05 * target || mean_ov <= 0) {
      if (was_above) growth *= 0.25;
      dr = growth * r_mean;
    } else {
      dr = std::clamp(0.5 * mean_ov * (target / sigma - 1), -0.25 * mean_ov, growth * r_mean);
    }
    was_above = sigma > target;
    sys.scale_radii(1 + dr / r_mean);
    factor *= 1 + dr / r_mean;
  }
  return false;
}

void Genesis::check_steps() const {
  if (s >= plan.max_steps)
    throw SimulationError("specimen genesis did not reach the seating stress " + std::to_string(target) +
                          " Pa within 'max_steps' = " + std::to_string(plan.max_steps) + " (mean wall stress " +
                          std::to_string(mean_wall_stress(sys)) + " Pa)");
}

int Genesis::treat_floaters() {
  // 3. Floaters: a grain with fewer than min_contacts contacts (walls included) grows just enough
  // to touch its min_contacts-th nearest neighbour (surface to surface) with the pack's mean
  // overlap, if that takes no more than `floater_growth` of its radius. Growing into a cage it
  // cannot leave wedges it with overlaps far above the mean (hundreds of times the mean contact
  // force), so every grain once a floater is then trimmed: shrunk until its min_contacts-th contact
  // has the mean overlap. Rounds of both, each followed by `relax_steps`, until nothing changes or
  // `floater_rounds` are done; the walls stay where they are.
  std::vector<char> treated(sys.size(), 0);
  int rounds = 0;
  for (; rounds < plan.floater_rounds; ++rounds) {
    std::vector<int> fl;
    count_floaters(sys, plan.min_contacts, &fl);
    for (int i : fl) treated[std::size_t(i)] = 1;
    const double mean_ov = mean_overlap_m(sys);
    const auto gaps = surface_gaps_m(sys, treated, 2 * plan.floater_growth * plan.r_max_m);
    int changed = 0;
    for (std::size_t i = 0; i < sys.size(); ++i) {
      if (!treated[i]) continue;
      const auto& g = gaps[i];
      if (int(g.size()) < plan.min_contacts) continue;
      const double kth = g[std::size_t(plan.min_contacts - 1)];  // > 0: a gap to close; < 0: an overlap
      const double ri = sys.radius_m(int(i));
      double dr = 0;
      if (kth > 0 && kth <= plan.floater_growth * ri)  // grow to touch, in halves of the gap while it is
        dr = kth > 2 * mean_ov ? 0.5 * kth : kth + mean_ov;  // wide, so that it shifts in its cage meanwhile
      else if (kth < 0 && -kth > 2 * mean_ov)
        dr = -(-kth - mean_ov);  // trim the wedge
      if (dr == 0) continue;
      sys.scale_radii((ri + dr) / ri, int(i));
      ++changed;
    }
    if (std::getenv("SEDROCK_DEBUG_GENESIS"))
      std::fprintf(stderr, "floater round %d: %zu floaters, %d changed, sigma %.4g mean_ov %.4g\n", rounds, fl.size(), changed, mean_wall_stress(sys), mean_ov);
    if (changed == 0) break;
    for (long k = 0; k < plan.relax_steps; ++k, ++s) sys.step();
  }
  return rounds;
}

}  // namespace

System make_specimen(const SpecimenPlan& plan, const SystemConfig& config, SpecimenReport& report,
                     const RunHooks& hooks) {
  check_specimen_plan(plan, config);
  const int nd = plan.dimension;
  double shrink = 1;
  System placed = placed_system(plan, config, shrink);
  // 2. Grow every radius until the mean wall stress reaches the seating stress: at a constant rate
  // before the first load, then at a rate proportional to the stress error (shrinking if above).
  Genesis g{plan, config, hooks, std::move(placed), std::min(shrink, 1.0), 0, 0, plan.seating_stress_pa};
  g.grow_fast();
  report.seating_reached = g.seat(report.jam_cycles);
  g.check_steps();
  report.floaters_initial = count_floaters(g.sys, plan.min_contacts);
  const int rounds = g.treat_floaters();
  // The floaters raise the stress a little; the uniform cycles bring it back.
  report.floaters_after_growth = count_floaters(g.sys, plan.min_contacts);
  report.seating_reached = g.seat(report.reseat_cycles);
  g.check_steps();
  System& sys = g.sys;
  const long s = g.s;
  const double factor = g.factor;
  sys.set_damping(plan.genesis_local_damping, 0.0);
  report.floaters_final = count_floaters(sys, plan.min_contacts);
  for (int w = 0; w < sys.wall_count(); ++w) sys.set_wall_velocity(w, Vec3::Zero());
  sys.set_time_step(config.dt_s);
  report.floater_rounds = rounds;
  report.steps = s;
  report.radius_factor = factor;
  report.seating_stress_pa = mean_wall_stress(sys);
  double solid = 0;
  for (std::size_t i = 0; i < sys.size(); ++i) {
    const double ri = sys.radius_m(int(i));
    solid += nd == 2 ? M_PI * ri * ri : 4.0 / 3.0 * M_PI * ri * ri * ri;
  }
  double bm = 1;
  for (int a = 0; a < nd; ++a) {
    const int lo = 2 * a, hi = 2 * a + 1;
    bm *= std::abs((sys.wall_point_m(hi) - sys.wall_point_m(lo))[a]);
  }
  report.porosity = 1 - solid / bm;
  for (std::size_t i = 0; i < sys.size(); ++i) {
    sys.set_velocity(int(i), Vec3::Zero());
    sys.set_angular_velocity(int(i), Vec3::Zero());
  }
  return std::move(g.sys);
}

System specimen_from_pack(const Pack& pack, const SystemConfig& config, double max_overlap_fraction) {
  validate_pack(pack, "specimen");
  const int nd = pack.dimension;
  if (!pack.has_box) throw InputError("'--specimen': the pack file has no '# box' line to place the walls");
  for (const auto& g : pack.grains) {
    const double x[3] = {g.x, g.y, g.z};
    for (int a = 0; a < nd; ++a)
      // A grain may press into a wall by the same fraction of its radius as into a neighbour.
      if (x[a] - g.r < pack.box.lo[std::size_t(a)] - max_overlap_fraction * g.r ||
          x[a] + g.r > pack.box.hi[std::size_t(a)] + max_overlap_fraction * g.r)
        throw InputError("'--specimen': grain " + std::to_string(g.id) + " lies outside the box along axis " +
                         std::to_string(a) + " (by more than the allowed overlap fraction " +
                         std::to_string(max_overlap_fraction) + " of its radius)");
  }
  SystemConfig c = config;
  c.dimension = nd;
  c.gravity_m_s2 = Vec3::Zero();
  System sys(c);
  sys.add_pack(pack);
  sys.add_box_walls(pack.box, true, true);
  for (int w = 0; w < sys.wall_count(); ++w) sys.set_wall_friction(w, 0.0);
  sys.initialize();
  for (const auto& [i, j] : sys.pairs_within_gap(0)) {
    const double ri = sys.radius_m(i), rj = sys.radius_m(j);
    const double ov = ri + rj - (sys.position_m(j) - sys.position_m(i)).norm();
    if (ov > max_overlap_fraction * std::min(ri, rj)) {
      std::ostringstream m;
      m << "'--specimen': grains " << sys.id(i) << " and " << sys.id(j) << " overlap by " << ov / std::min(ri, rj)
        << " of the smaller radius (more than the allowed " << max_overlap_fraction << ")";
      throw InputError(m.str());
    }
  }
  return sys;
}

void check_bond_plan(double gap_m, const BondStrengths& strengths) {
  if (!std::isfinite(gap_m) || gap_m < 0) throw InputError("'bonding_gap_m' must be finite and >= 0");
  check_bond_strengths(strengths);
}

BondReport install_bonds(System& sys, double gap_m, const BondStrengths& strengths, std::uint64_t seed) {
  check_bond_plan(gap_m, strengths);
  const auto pairs = sys.pairs_within_gap(gap_m);
  BondReport rep;
  const auto draws = draw_bond_strengths(strengths, seed, pairs.size(), &rep.strength_redraws);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [i, j] = pairs[k];
    const double ov = sys.radius_m(i) + sys.radius_m(j) - (sys.position_m(j) - sys.position_m(i)).norm();
    (ov > 0 ? rep.bonded_in_contact : rep.bonded_across_gap)++;
    sys.add_bond(i, j, draws[k].first, draws[k].second);
  }
  rep.bonds = long(pairs.size());
  rep.bonds_per_grain = sys.size() ? double(rep.bonds) / double(sys.size()) : 0;
  return rep;
}

long redraw_bond_strengths(System& sys, const BondStrengths& strengths, std::uint64_t seed) {
  long redraws = 0;
  const auto draws = draw_bond_strengths(strengths, seed, sys.bond_count(), &redraws);
  for (std::size_t b = 0; b < draws.size(); ++b) sys.set_bond_strengths(int(b), draws[b].first, draws[b].second);
  return redraws;
}

}  // namespace sedrock::dem
