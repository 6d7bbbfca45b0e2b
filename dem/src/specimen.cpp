// Specimen genesis by radius growth (PFC style) and bond installation.
#include "sedrock/dem/specimen.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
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

System make_specimen(const SpecimenPlan& plan, const SystemConfig& config, SpecimenReport& report,
                     const RunHooks& hooks) {
  const int nd = plan.dimension;
  if (nd != 2 && nd != 3) throw InputError("'dimension' must be 2 or 3");
  for (int a = 0; a < nd; ++a) positive(plan.size_m[std::size_t(a)], a == 0 ? "width_m" : a == 1 ? (nd == 2 ? "height_m" : "depth_m") : "height_m");
  positive(plan.r_min_m, "r_min_m");
  positive(plan.r_max_m, "r_max_m");
  if (plan.r_min_m > plan.r_max_m) throw InputError("'r_min_m' > 'r_max_m'");
  if (plan.n_grains < 2) throw InputError("'n_grains' must be at least 2, got " + std::to_string(plan.n_grains));
  positive(plan.seating_stress_pa, "seating_stress_pa");
  positive(plan.growth_per_step, "growth_per_step");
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

  // 1. Draw the radii and place the grains at a reduced size.
  Random rng(plan.seed);
  std::vector<double> r(std::size_t(plan.n_grains));
  for (auto& v : r) v = rng.uniform(plan.r_min_m, plan.r_max_m);
  Box box;
  for (int a = 0; a < nd; ++a) box.hi[std::size_t(a)] = plan.size_m[std::size_t(a)];
  const double frac_full = solid_fraction(r, box, nd);
  const double shrink = std::pow(plan.placement_solid_fraction / frac_full, 1.0 / nd);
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

  // 2. Grow every radius until the mean wall stress reaches the seating stress: at a constant rate
  // before the first load, then at a rate proportional to the stress error (shrinking if above).
  const auto t0 = std::chrono::steady_clock::now();
  const double target = plan.seating_stress_pa;
  double factor = std::min(shrink, 1.0);
  long stable = 0;
  long s = 0;
  auto progress = [&](double figure) {
    if (hooks.progress && hooks.progress_every > 0 && s % hooks.progress_every == 0) {
      Progress p;
      p.step = s;
      p.figure = figure;
      p.target = target;
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      hooks.progress(p);
    }
  };
  // Radii grow fast up to a solid fraction safely below jamming, then at 1e-6 per step until the
  // network carries load (a smoothed mean wall stress above a third of the target; a single grain
  // striking a wall gives a few per cent of it) or the solid fraction reaches phi_slow; last the
  // walls are servoed (PFC gain) to the seating stress: a stiff granular network cannot be brought
  // to a small stress by growing radii within the time the stress needs to cross the specimen.
  const double phi_fast = nd == 2 ? 0.80 : 0.58, phi_slow = nd == 2 ? 0.835 : 0.625;
  double phi = plan.placement_solid_fraction;
  int stage = 0;
  double sigma_avg = 0;
  while (s < plan.max_steps && stage < 2) {
    const double sigma = mean_wall_stress(sys);
    sigma_avg += 0.01 * (sigma - sigma_avg);
    if (stage == 0 && phi >= phi_fast) stage = 1;
    if (stage == 1 && (sigma_avg > target / 3 || phi >= phi_slow)) stage = 2;
    if (s % 100 == 0) sys.set_time_step(config.dt_s * std::min(1.0, std::pow(factor, 0.5 * nd)));
    const double g = stage == 0 ? plan.growth_per_step : stage == 1 ? std::min(plan.growth_per_step, 1e-6) : 0.0;
    if (g != 0) {
      sys.scale_radii(1 + g);
      factor *= 1 + g;
      phi *= std::pow(1 + g, nd);
    }
    sys.step();
    ++s;
    progress(sigma);
  }
  sys.set_time_step(config.dt_s * std::min(1.0, std::pow(factor, 0.5 * nd)));
  for (int w = 0; w < sys.wall_count(); ++w) sys.set_wall_servo_pfc(w, target, 0.5, 0.2);
  // A large frictionless pack just below jamming flows under the walls: the proportional servo then
  // trails the target by a rate-dependent stress (about 0.7 of it at full scale, the walls creeping
  // in at a few cm/s). After `seating_max_steps` the seating ends where it is; the report says so.
  const long seat_start = s;
  report.seating_reached = false;
  while (s < plan.max_steps) {
    if (s - seat_start >= plan.seating_max_steps) break;
    // The mean wall stress within the tolerance for 2000 steps: a frictionless pack creeps under
    // the servoed walls, and single walls fluctuate by several per cent with their few contacts.
    const double err = std::abs(mean_wall_stress(sys) - target) / target;
    stable = err < plan.seating_tolerance ? stable + 1 : 0;
    if (stable > 2000) {
      report.seating_reached = true;
      break;
    }
    sys.step();
    ++s;
    progress(mean_wall_stress(sys));
  }
  if (s >= plan.max_steps)
    throw SimulationError("specimen genesis did not reach the seating stress " + std::to_string(target) +
                          " Pa within 'max_steps' = " + std::to_string(plan.max_steps) + " (mean wall stress " +
                          std::to_string(mean_wall_stress(sys)) + " Pa)");

  // 3. Floaters: a grain with fewer than min_contacts contacts (walls included) grows just enough
  // to touch its min_contacts-th nearest neighbour (surface to surface), if that takes no more
  // than `floater_growth` of its radius; the walls keep the seating stress meanwhile. Repeated
  // `floater_rounds` times at most, since a grown floater can lift a neighbour.
  report.floaters_initial = count_floaters(sys, plan.min_contacts);
  int rounds = 0;
  for (; rounds < plan.floater_rounds; ++rounds) {
    std::vector<int> fl;
    if (count_floaters(sys, plan.min_contacts, &fl) == 0) break;
    std::vector<char> is_floater(sys.size(), 0);
    for (int i : fl) is_floater[std::size_t(i)] = 1;
    std::vector<std::vector<double>> gaps(sys.size());
    for (const auto& [i, j] : sys.pairs_within_gap(2 * plan.floater_growth * plan.r_max_m)) {
      const double g = (sys.position_m(j) - sys.position_m(i)).norm() - sys.radius_m(i) - sys.radius_m(j);
      if (is_floater[std::size_t(i)]) gaps[std::size_t(i)].push_back(g);
      if (is_floater[std::size_t(j)]) gaps[std::size_t(j)].push_back(g);
    }
    for (int i : fl)
      for (int w = 0; w < sys.wall_count(); ++w)
        gaps[std::size_t(i)].push_back((sys.position_m(i) - sys.wall_point_m(w)).dot(sys.wall(w).normal) -
                                       sys.radius_m(i));
    // The floater is grown to touch with the mean overlap of the pack, so that it carries about the
    // mean contact force and keeps its contacts while the pack relaxes.
    const auto ov = sys.overlaps_m();
    double mean_ov = 0;
    for (double o : ov) mean_ov += o;
    mean_ov = ov.empty() ? 0 : mean_ov / double(ov.size());
    int grown = 0;
    for (int i : fl) {
      auto& g = gaps[std::size_t(i)];
      std::sort(g.begin(), g.end());
      if (int(g.size()) < plan.min_contacts) continue;
      const double need = g[std::size_t(plan.min_contacts - 1)];
      const double ri = sys.radius_m(i);
      if (need <= 0 || need > plan.floater_growth * ri) continue;
      sys.scale_radii((ri + need + mean_ov) / ri, i);
      ++grown;
    }
    if (grown == 0) break;
    for (long k = 0; k < plan.relax_steps; ++k, ++s) sys.step();
  }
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
  return sys;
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

BondReport install_bonds(System& sys, double gap_m, const BondStrengths& strengths, std::uint64_t seed) {
  if (!std::isfinite(gap_m) || gap_m < 0) throw InputError("'bonding_gap_m' must be finite and >= 0");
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

}  // namespace sedrock::dem
