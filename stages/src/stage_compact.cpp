// The compaction stage: sedrock-compact's config, run and outputs (stage_compact.hpp).
#include "sedrock/stages/stage_compact.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "sedrock/stages/dem_config.hpp"
#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/stages/resources.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/dem/size_distribution.hpp"
#include "sedrock/dem/vtk_io.hpp"

namespace sedrock::app {

namespace {
std::array<bool, 3> parse_axes(const std::string& s) {
  std::array<bool, 3> a{false, false, false};
  std::stringstream ss(s);
  std::string t;
  while (std::getline(ss, t, ',')) {
    if (t == "x") a[0] = true;
    else if (t == "y") a[1] = true;
    else if (t == "z") a[2] = true;
    else throw dem::InputError("'axes': '" + t + "' is not x, y or z");
  }
  return a;
}

}  // namespace

CompactPlan read_compact_plan(Config& cfg, const CompactOverrides& o) {
  CompactPlan out;
  dem::CompactionPlan& plan = out.plan;
  plan.target_reduction = cfg.number("compact.reduction", 0.188);
  if (o.reduction >= 0) plan.target_reduction = o.reduction;
  plan.strain_rate_per_s = cfg.number("compact.strain_rate_per_s", 2.0);
  if (o.strain_rate_per_s > 0) plan.strain_rate_per_s = o.strain_rate_per_s;
  plan.relax_steps = cfg.integer("compact.relax_steps", 0);
  plan.max_steps = cfg.integer("compact.max_steps", 50'000'000);
  std::string& method = out.method = cfg.string("compact.method", "wall");
  if (!o.method.empty()) method = o.method;
  std::string& axes = out.axes = cfg.string("compact.axes", "z");
  if (!o.axes.empty()) axes = o.axes;
  plan.axes = parse_axes(axes);
  const double wall_friction = out.wall_friction = cfg.number("compact.wall_friction", -1);  // < 0: the grains' μ
  dem::CompactionWallFriction& friction = out.friction;  // each < 0: compact.wall_friction, then the grains' μ
  friction.floor = cfg.number("compact.floor_friction", wall_friction);
  friction.platen = cfg.number("compact.platen_friction", wall_friction);
  friction.sides = cfg.number("compact.side_wall_friction", wall_friction);
  plan.h0_rule = dem::parse_h0_rule(cfg.string("compact.h0_rule", "half_density"));
  plan.seat_stress_factor = cfg.number("compact.seat_stress_factor", 1.0);
  out.system = read_system_config(cfg, o.threads, o.force);
  out.voxel_m = cfg.number("output.voxel_m", 5e-6);
  // The config keys are read (and checked) even when a flag overrides them (-1: flag not given).
  const long cfg_every = cfg.integer("output.checkpoint_every", 50000);
  const double cfg_every_wall_s = cfg.number("output.checkpoint_every_wall_s", 0);
  const long checkpoint_every = out.checkpoint_every = o.checkpoint_every >= 0 ? o.checkpoint_every : cfg_every;
  const double checkpoint_wall_s = out.checkpoint_every_wall_s =
      o.checkpoint_every_wall_s >= 0 ? o.checkpoint_every_wall_s : cfg_every_wall_s;
  const long progress_every = out.progress_every = cfg.integer("output.progress_every", 10000);
  check_checkpoint_wall_s(checkpoint_wall_s);
  if (checkpoint_every < 0 || progress_every < 0)
    throw dem::InputError("'output.checkpoint_every' and 'output.progress_every' must be >= 0");
  if (method != "wall" && method != "shift") throw dem::InputError("'method' must be wall or shift");
  if (!(plan.target_reduction > 0 && plan.target_reduction < 1))
    throw dem::InputError("'compact.reduction' must be a fraction in (0, 1)");
  if (plan.max_steps < 1) throw dem::InputError("'compact.max_steps' must be >= 1");
  if (plan.relax_steps < 0) throw dem::InputError("'compact.relax_steps' must be >= 0");
  if (!(plan.strain_rate_per_s > 0) || !std::isfinite(plan.strain_rate_per_s))
    throw dem::InputError("'compact.strain_rate_per_s' must be finite and positive");
  for (const auto& [key, mu] : {std::pair{"compact.wall_friction", wall_friction}, {"compact.floor_friction", friction.floor},
                                {"compact.platen_friction", friction.platen}, {"compact.side_wall_friction", friction.sides}})
    if (!std::isfinite(mu)) throw dem::InputError(std::string("'") + key + "' must be finite (negative: the grains' friction)");
  if (!(plan.seat_stress_factor > 0) || !std::isfinite(plan.seat_stress_factor))
    throw dem::InputError("'compact.seat_stress_factor' must be finite and positive");

  out.config_file = cfg.source() == "(defaults)" ? "" : cfg.source();
  return out;
}

Json compaction_measures(const dem::Pack& input, const dem::Pack& result, double voxel_m) {
  const dem::Box& box0 = input.box;
  const double h0 = dem::pack_top(input) - box0.lo[2];
  const auto ov = dem::overlap_stats(result);
  const auto region = paper_region(box0);
  const auto layer = paper_layer(box0, input.periodic);
  const Json phi_region = porosity_or_null(result, region, voxel_m, "paper's region");
  const Json phi_layer = porosity_or_null(result, layer, voxel_m, "golden layer");
  const auto profile = region_is_valid(layer)
                           ? porosity_profile_z(result, layer, box0.lo[2], result.box.hi[2], 0.2e-3, 10e-6)
                           : std::vector<std::array<double, 2>>{};
  Json prof = Json::array();
  for (const auto& p : profile) prof.push_back({p[0], p[1]});
  // Whole-pack porosity from volumes: bulk = box footprint × compacted height; solid = Σ V - Σ lens.
  const double bulk = result.box.extent(0) * result.box.extent(1) * (result.box.hi[2] - result.box.lo[2]);
  const double phi_whole = 1 - (ov.grain_volume_m3 - ov.lens_volume_m3) / bulk;
  // The strain the grains actually saw: those starting in the golden layer, and all of them.
  const auto [strain_layer, tracked_layer] = tracked_vertical_strain(input, result, layer);
  const Region everything{box0.lo[0], box0.hi[0], box0.lo[1], box0.hi[1], box0.lo[2], box0.lo[2] + 2 * h0};
  const auto [strain_all, tracked_all] = tracked_vertical_strain(input, result, everything);
  auto num_or_null = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  return Json{{"n_grains", result.grains.size()},
              {"tracked_strain_layer", num_or_null(strain_layer)},
              {"tracked_grains_layer", tracked_layer},
              {"tracked_strain_whole", num_or_null(strain_all)},
              {"pack_height_m", result.box.hi[2] - result.box.lo[2]},
              {"porosity_region", phi_region},
              {"region_m", region_json(region)},
              {"porosity_layer", phi_layer},
              {"layer_m", region_json(layer)},
              {"porosity_whole", phi_whole},
              {"porosity_profile_z", prof},
              {"voxel_size_m", voxel_m},
              {"overlap_volume_fraction", ov.overlap_volume_fraction()},
              {"max_overlap_over_rmin", ov.max_overlap_m / dem::radius_quantiles(dem::radii(result), {0.0})[0]},
              {"mean_overlap_m", ov.mean_overlap_m},
              {"coordination_number", ov.coordination}};
}

Json run_compact(const CompactPlan& p, const std::string& pack_path, const std::string& out,
                 const std::string& resume) {
  Stopwatch clock;
  const dem::CompactionPlan& plan = p.plan;
  const dem::CompactionWallFriction& friction = p.friction;
  const double wall_friction = p.wall_friction;
  const std::string& method = p.method;
  const std::string& axes = p.axes;
  const dem::SystemConfig& sc = p.system;
  const double voxel_m = p.voxel_m;
  const long checkpoint_every = p.checkpoint_every, progress_every = p.progress_every;
  const double checkpoint_wall_s = p.checkpoint_every_wall_s;
  const dem::Pack input = dem::read_pack_csv(pack_path);
  check_grain_memory(double(input.grains.size()), 3, 6, "--pack");
  if (input.dimension != 3) throw dem::InputError("'--pack': sedrock-compact needs a 3D pack");
  make_output_dir(out, !resume.empty());
  const dem::Box box0 = input.box;
  const double h0 = dem::pack_top(input) - box0.lo[2];  // the top grain: the reachability check's (conservative) height
  const double h0_half = dem::pack_top_half_density(input, plan.h0_bin_m) - box0.lo[2];
  check_voxel_size(paper_region(box0), voxel_m, "output.voxel_m");
  {
    // A reduction cannot take away more than the pore volume: refuse one that would leave the bulk
    // porosity (grains over the box footprint times the pack height) below zero.
    double solid = 0;
    for (const auto& g : input.grains) solid += 4.0 / 3.0 * M_PI * g.r * g.r * g.r;
    const double bulk = box0.extent(0) * box0.extent(1) * h0;
    const double n0 = 1 - solid / bulk;
    const double n1 = 1 - (1 - n0) / (1 - plan.target_reduction);
    if (n1 < 0.0)
      throw dem::InputError("'compact.reduction' " + std::to_string(plan.target_reduction) +
                            " is unreachable: the pack's bulk porosity is " + std::to_string(n0) +
                            ", so it would end at a porosity of " + std::to_string(n1));
  }
  dem::Pack result;
  dem::CompactionResult cres;
  double inertial = 0, unbalanced = 0;
  long steps = 0;
  if (method == "shift") {
    result = dem::vertical_shift(input, plan.target_reduction);
    cres.reduction = plan.target_reduction;
  } else {
    dem::CompactionGeometry geom;
    dem::System sys = dem::make_compaction_system(input, plan, sc, friction, geom);
    if (!resume.empty()) {
      sys = dem::System::load_checkpoint(resume, "sedrock-compact");
      if (sys.size() != std::size_t(input.grains.size()))
        throw dem::InputError("'--resume': checkpoint '" + resume + "' holds " + std::to_string(sys.size()) +
                              " grains, the pack '" + pack_path + "' " + std::to_string(input.grains.size()));
      std::cerr << "resuming from " << resume << " at step " << sys.step_count() << "\n";
    }
    sys.set_producer("sedrock-compact");
    const dem::RunHooks hooks =
        stage_hooks("compact", "reduction", progress_every, checkpoint_every, checkpoint_wall_s, out + "/checkpoint.bin");
    cres = dem::compact(sys, plan, geom, hooks);
    if (!cres.reached_target)
      std::cerr << "warning: 'compact.max_steps' = " << plan.max_steps << " ended the compaction at a reduction of "
                << cres.reduction << ", short of the target " << plan.target_reduction
                << " (summary.json: target_reached false)\n";
    result = sys.to_pack(cres.final_box);
    inertial = cres.max_inertial_number;
    unbalanced = sys.stats().mean_ratio();
    steps = cres.steps;
  }
  result.box.hi[2] = std::min(result.box.hi[2], box0.lo[2] + (1 - plan.target_reduction) * h0 + 1e-15);
  if (method == "wall") result.box = cres.final_box;
  result.seed = input.seed;
  // A grain pushed more than its radius into a wall leaves its centre outside the box: a pack
  // that every reader refuses (dem::check_pack). Found here, with its cause, not by the next stage.
  try {
    dem::check_pack(result, "the compacted pack");
  } catch (const dem::InputError& e) {
    const auto ov = dem::overlap_stats(result);
    throw dem::SimulationError(std::string(e.what()) + ". The grains interpenetrate instead of rearranging: the largest overlap is " +
                               std::to_string(ov.max_overlap_m / dem::radius_quantiles(dem::radii(result), {0.0})[0]) +
                               " of the smallest radius and the wall stress " + std::to_string(cres.wall_stress_pa) +
                               " Pa with 'material.kn_N_m' = " + std::to_string(sc.material.kn_N_m) + " N/m. A narrow box (few grains) carries the load on its side walls and "
                               "needs far more stress for the same reduction; raise 'material.kn_N_m', use more grains, or "
                               "lower 'compact.reduction' (the checkpoint is kept; no pack.csv was written)");
  }
  dem::write_pack_csv(out + "/pack.csv", result, "sedrock-compact method " + method);  // before the measures
  dem::write_vtp(out + "/final.vtp", result);
  const Json m = compaction_measures(input, result, voxel_m);
  Json summary{
      {"app", "sedrock-compact"},
      {"method", method},
      {"input_pack", pack_path},
      {"n_grains", m["n_grains"]},
      {"bulk_volume_reduction", cres.reduction},
      {"target_reached", method == "shift" || cres.reached_target},
      {"h0_rule", method == "shift" ? "(shift: every height scales by 1 - reduction)" : dem::h0_rule_name(plan.h0_rule)},
      {"h0_m", method == "shift" ? h0_half : cres.h0_m},
      {"h0_top_m", h0},
      {"h0_half_density_m", h0_half},
      {"seated_step", cres.seated_step >= 0 ? Json(cres.seated_step) : Json(nullptr)},
      {"shift_factor", method == "shift" ? Json(1 - plan.target_reduction) : Json(nullptr)}};
  for (const auto& [k, v] : m.items()) summary[k] = v;
  summary["wall_stress_pa"] = cres.wall_stress_pa;
  summary["wall_stress_note"] = "scales with the (softened) contact stiffness kn_N_m";
  summary["inertial_number"] = inertial;
  summary["strain_rate_per_s"] = method == "wall" ? plan.strain_rate_per_s : 0.0;
  summary["steps"] = steps;
  summary["threads"] = sc.threads;
  summary["wall_seconds"] = clock.seconds();
  summary["seed"] = input.seed >= 0 ? Json(input.seed) : Json(nullptr);  // the input pack's (no draws here)
  summary["unbalanced_force_ratio"] = unbalanced;
  summary["config"] = {{"file", p.config_file}, {"axes", axes}, {"material", material_json(sc.material)}, {"contact", contact_json(sc.contact)},
                       {"wall_friction", wall_friction < 0 ? sc.material.friction : wall_friction},
                       {"floor_friction", friction.floor < 0 ? sc.material.friction : friction.floor},
                       {"platen_friction", friction.platen < 0 ? sc.material.friction : friction.platen},
                       {"side_wall_friction", friction.sides < 0 ? sc.material.friction : friction.sides},
                       {"seat_stress_factor", plan.seat_stress_factor}};
  write_summary(out, summary);
  std::cerr << "compaction (" << method << "): reduction " << cres.reduction << ", porosity region " << m["porosity_region"].dump()
            << ", layer " << m["porosity_layer"].dump() << ", whole " << m["porosity_whole"].dump()
            << ", overlap volume fraction " << m["overlap_volume_fraction"].dump() << ", wall stress " << cres.wall_stress_pa << " Pa; H0 "
            << (method == "shift" ? h0_half : cres.h0_m) << " m (top " << h0 << ", half density " << h0_half
            << "); strain of the layer's grains " << m["tracked_strain_layer"].dump() << "\n";
  return summary;
}

}  // namespace sedrock::app
