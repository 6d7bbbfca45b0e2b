// The sedimentation stage: sedrock-sediment's config, run and outputs (stage_sediment.hpp).
#include "sedrock/stages/stage_sediment.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "sedrock/stages/dem_config.hpp"
#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/stages/resources.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/dem/random.hpp"
#include "sedrock/dem/vtk_io.hpp"

namespace sedrock::app {

namespace {
const char* const kProducer = "sedrock-sediment";

/// The sedimentation's box and seed, carried in its checkpoints (exact: hexfloat).
std::string sediment_state(const dem::Box& b, std::uint64_t seed) {
  std::ostringstream o;
  o << "sediment box" << std::hexfloat;
  for (int a = 0; a < 3; ++a) o << ' ' << b.lo[std::size_t(a)] << ' ' << b.hi[std::size_t(a)];
  o << " seed " << seed;
  return o.str();
}
bool parse_sediment_state(const std::string& s, dem::Box& b, std::uint64_t& seed) {
  std::istringstream in(s);
  std::string w1, w2, w3;
  if (!(in >> w1 >> w2) || w1 != "sediment" || w2 != "box") return false;
  for (int a = 0; a < 3; ++a) {
    std::string lo, hi;
    if (!(in >> lo >> hi)) return false;
    b.lo[std::size_t(a)] = std::strtod(lo.c_str(), nullptr);
    b.hi[std::size_t(a)] = std::strtod(hi.c_str(), nullptr);
    if (!(b.hi[std::size_t(a)] > b.lo[std::size_t(a)])) return false;
  }
  return bool(in >> w3 >> seed) && w3 == "seed";
}

}  // namespace

SedimentPlan read_sediment_plan(Config& cfg, const SedimentOverrides& o) {
  SedimentPlan plan;
  dem::SedimentSetup& setup = plan.setup;
  const bool cfg_seed_given = cfg.has("seed");
  const long cfg_seed = cfg.integer("seed", 1);
  if (cfg_seed < 0) throw dem::InputError("'seed' must be a whole number >= 0, got " + std::to_string(cfg_seed));
  setup.seed = std::uint64_t(cfg_seed);
  if (o.seed >= 0) setup.seed = std::uint64_t(o.seed);
  const long paper_grains = cfg.integer("pack.grains", 14000);
  setup.n_grains = o.grains > 0 ? o.grains : paper_grains;  // --grains is checked by CLI11 (>= 2)
  const auto box = cfg.numbers("pack.box_m", {0, 5e-3, 0, 5e-3, 0, 6e-3});
  if (box.size() != 6) throw dem::InputError("'pack.box_m' needs six numbers x0,x1,y0,y1,z0,z1 (m)");
  for (int a = 0; a < 3; ++a) {
    setup.box.lo[std::size_t(a)] = box[std::size_t(2 * a)];
    setup.box.hi[std::size_t(a)] = box[std::size_t(2 * a + 1)];
  }
  if (o.grains > 0 && o.grains != paper_grains) {
    // Keep the height, scale the footprint with the number of grains (same centre).
    const double s = std::sqrt(double(o.grains) / double(paper_grains));
    for (int a = 0; a < 2; ++a) setup.box.hi[std::size_t(a)] = setup.box.lo[std::size_t(a)] + s * setup.box.extent(a);
  }
  setup.max_placement_solid_fraction = cfg.number("pack.max_placement_solid_fraction", 0.25);
  setup.periodic_sides = cfg.boolean("pack.periodic_sides", false) || o.periodic_sides;
  const std::string placement = plan.placement = cfg.string("pack.placement", "random");
  if (placement != "random" && placement != "drop")
    throw dem::InputError(cfg.source() + ": 'pack.placement' must be random or drop");
  dem::DropOptions& drop = plan.drop;
  drop.interval_steps = cfg.integer("drop.interval_steps", drop.interval_steps);
  drop.release_height_m = cfg.number("drop.release_height_m", drop.release_height_m);
  drop.release_slab_m = cfg.number("drop.release_slab_m", drop.release_slab_m);
  drop.release_speed_m_s = cfg.number("drop.release_speed_m_s", drop.release_speed_m_s);
  setup.sizes = read_sizes(cfg, dem::SizeDistribution{});
  plan.system = read_system_config(cfg, o.threads, o.force);
  dem::SettleOptions& so = plan.settle;
  so.criterion = cfg.number("settle.criterion", 0.01);
  const std::string measure = plan.measure = cfg.string("settle.measure", "mean");
  if (measure == "mean") so.measure = dem::EquilibriumMeasure::MeanRatio;
  else if (measure == "max") so.measure = dem::EquilibriumMeasure::MaxRatio;
  else throw dem::InputError(cfg.source() + ": 'settle.measure' must be mean or max");
  so.check_every = cfg.integer("settle.check_every", 200);
  so.max_steps = cfg.integer("settle.max_steps", 3'000'000);
  so.min_steps = cfg.integer("settle.min_steps", 0);
  so.max_floating_fraction = cfg.number("settle.max_floating_fraction", 0.01);
  const double voxel_m = plan.voxel_m = cfg.number("output.voxel_m", 5e-6);
  const long snapshot_every = plan.snapshot_every = cfg.integer("output.snapshot_every", 0);
  // The config keys are read (and checked) even when a flag overrides them (-1: flag not given).
  const long cfg_every = cfg.integer("output.checkpoint_every", 50000);
  const double cfg_every_wall_s = cfg.number("output.checkpoint_every_wall_s", 0);
  const long checkpoint_every = plan.checkpoint_every = o.checkpoint_every >= 0 ? o.checkpoint_every : cfg_every;
  const double checkpoint_wall_s = plan.checkpoint_every_wall_s =
      o.checkpoint_every_wall_s >= 0 ? o.checkpoint_every_wall_s : cfg_every_wall_s;
  const long progress_every = plan.progress_every = cfg.integer("output.progress_every", 10000);
  check_checkpoint_wall_s(checkpoint_wall_s);
  check_voxel_size(paper_region(setup.box), voxel_m, "output.voxel_m");
  if (so.max_steps < 1) throw dem::InputError("'settle.max_steps' must be >= 1");
  if (so.min_steps < 0) throw dem::InputError("'settle.min_steps' must be >= 0");
  if (so.check_every < 1) throw dem::InputError("'settle.check_every' must be >= 1");
  if (!(so.criterion > 0) || !std::isfinite(so.criterion)) throw dem::InputError("'settle.criterion' must be finite and positive");
  if (!(so.max_floating_fraction >= 0 && so.max_floating_fraction <= 1))
    throw dem::InputError("'settle.max_floating_fraction' must lie in [0, 1]");
  if (checkpoint_every < 0 || progress_every < 0 || snapshot_every < 0)
    throw dem::InputError("'output.checkpoint_every', 'progress_every' and 'snapshot_every' must be >= 0");
  if (!(setup.max_placement_solid_fraction > 0 && setup.max_placement_solid_fraction < 0.5))
    throw dem::InputError("'pack.max_placement_solid_fraction' must lie in (0, 0.5), got " +
                          std::to_string(setup.max_placement_solid_fraction));
  if (setup.n_grains < 2) throw dem::InputError("'pack.grains' must be >= 2, got " + std::to_string(setup.n_grains));
  check_grain_memory(double(setup.n_grains), 3, 5, o.grains > 0 ? "--grains" : "pack.grains");
  {
    // The grains must at least cover the floor once: a box of a kilometre with 14,000 grains is a
    // mistake (and a settled "pack" one grain thick has no region to measure).
    setup.sizes.validate();
    const double r_eff = std::cbrt(setup.sizes.mean_r3());
    const double floor_m2 = setup.box.extent(0) * setup.box.extent(1);
    if (double(setup.n_grains) * M_PI * r_eff * r_eff < floor_m2)
      throw dem::InputError("'pack.box_m': " + std::to_string(setup.n_grains) + " grains do not cover the floor of a " +
                            dem::format_g(setup.box.extent(0)) + " x " + dem::format_g(setup.box.extent(1)) +
                            " m box once (that needs about " +
                            dem::format_g(std::ceil(floor_m2 / (M_PI * r_eff * r_eff))) + "); use a smaller box or more grains");
  }

  plan.seed_given = cfg_seed_given || o.seed >= 0;
  plan.config_file = cfg.source() == "(defaults)" ? "" : cfg.source();
  return plan;
}

Json sediment_summary(const std::string& app, const dem::Pack& pack, const SedimentPlan& plan, const SettleRecord& rec) {
  const dem::SedimentSetup& setup = plan.setup;
  const double voxel_m = plan.voxel_m;
  const double top = dem::pack_top(pack);
  const auto ov = dem::overlap_stats(pack);
  const auto region = paper_region(setup.box);
  const auto layer = paper_layer(setup.box, pack.periodic);
  const Json phi_region = porosity_or_null(pack, region, voxel_m, "paper's region");
  const Json phi_layer = porosity_or_null(pack, layer, voxel_m, "golden layer");
  const auto profile = region_is_valid(layer)
                           ? porosity_profile_z(pack, layer, setup.box.lo[2], top, 0.2e-3, 10e-6)
                           : std::vector<std::array<double, 2>>{};
  Json prof = Json::array();
  for (const auto& p : profile) prof.push_back({p[0], p[1]});
  double rmin = 1e300;
  for (const auto& gr : pack.grains) rmin = std::min(rmin, gr.r);
  dem::Random rng_in(setup.seed + 7777);
  const dem::SystemConfig& sc = plan.system;
  return Json{
      {"app", app},
      {"n_grains", pack.grains.size()},
      {"pack_height_m", top - setup.box.lo[2]},
      {"periodic_sides", setup.periodic_sides},
      {"pack_surface_height_m", dem::pack_top_half_density(pack, 20e-6) - setup.box.lo[2]},
      {"porosity_region", phi_region},
      {"region_m", region_json(region)},
      {"porosity_layer", phi_layer},
      {"layer_m", region_json(layer)},
      {"voxel_size_m", voxel_m},
      {"porosity_profile_z", prof},
      {"steps", rec.steps},
      {"converged", rec.converged},
      {"unbalanced_force_ratio", rec.unbalanced_force_ratio},
      {"max_overlap_over_rmin", ov.max_overlap_m / rmin},
      {"coordination_number", ov.coordination},
      {"size_curve_input", size_curve_json(setup.sizes.sample(rng_in, 20000))},
      {"size_curve_output", size_curve_json(dem::radii(pack))},
      {"gravity_number_C", rec.gravity_number_C},
      {"alpha_bar", rec.alpha_bar},
      {"dt_s", sc.dt_s},
      {"dt_over_critical", rec.dt_over_critical},
      {"box_m", region_json({setup.box.lo[0], setup.box.hi[0], setup.box.lo[1], setup.box.hi[1],
                                  setup.box.lo[2], setup.box.hi[2]})},
      {"threads", rec.threads},
      {"wall_seconds", 0.0},
      {"seed", setup.seed},
      {"config", {{"file", plan.config_file}, {"material", material_json(sc.material)}, {"contact", contact_json(sc.contact)},
                  {"sizes", setup.sizes.describe()}, {"placement", plan.placement}, {"criterion", plan.settle.criterion},
                  {"measure", plan.measure}}}};
}

Json run_sediment(SedimentPlan plan, const std::string& out, const std::string& resume) {
  Stopwatch clock;
  dem::SedimentSetup& setup = plan.setup;
  const dem::SystemConfig& sc = plan.system;
  const dem::SettleOptions& so = plan.settle;
  const dem::DropOptions& drop = plan.drop;
  const std::string& placement = plan.placement;
  const double voxel_m = plan.voxel_m;
  const long snapshot_every = plan.snapshot_every, checkpoint_every = plan.checkpoint_every;
  const long progress_every = plan.progress_every;
  const double checkpoint_wall_s = plan.checkpoint_every_wall_s;
  make_output_dir(out, !resume.empty());
  dem::Pack placed;
  dem::RunHooks drop_hooks;
  drop_hooks.progress_every = progress_every;
  drop_hooks.progress = [](const dem::Progress& p) {
    print_progress("drop", p.step, "grains released", p.figure, p.target, 0, -1);
  };
  dem::System sys = !resume.empty()          ? dem::System::load_checkpoint(resume, kProducer)
                    : placement == "random" ? dem::make_sediment_system(setup, sc, placed)
                                            : dem::drop_grains(setup, sc, drop, drop_hooks);
  if (!resume.empty()) {
    // The box and seed are the checkpoint's, whatever the config and command line say now.
    std::uint64_t ck_seed = 0;
    if (!parse_sediment_state(sys.protocol_state(), setup.box, ck_seed))
      throw dem::InputError("'--resume': checkpoint '" + resume + "' carries no sedimentation box and seed");
    if (ck_seed != setup.seed && plan.seed_given)
      std::cerr << "note: the checkpoint's seed " << ck_seed << " is used, not " << setup.seed << "\n";
    setup.seed = ck_seed;
    check_voxel_size(paper_region(setup.box), voxel_m, "output.voxel_m");
    std::cerr << "resuming from " << resume << " at step " << sys.step_count() << "\n";
    placed.box = setup.box;
  } else if (placement == "drop") {
    placed = sys.to_pack(setup.box);
  }
  sys.set_producer(kProducer);
  sys.set_protocol_state(sediment_state(setup.box, setup.seed));
  sys.initialize();  // checks the time step: nothing is written before it passes
  if (resume.empty()) dem::write_vtp(out + "/initial.vtp", placed);
  std::cerr << "sedrock-sediment: " << sys.size() << " grains, " << setup.sizes.describe() << "; C = "
            << sys.gravity_number() << ", alpha_bar = " << sys.alpha_bar() << ", dt/sqrt(m_min/Kn) = "
            << sc.dt_s / sys.critical_dt_s() << "\n";

  dem::RunHooks hooks =
      stage_hooks("settle", "Fu/Fc", progress_every, checkpoint_every, checkpoint_wall_s, out + "/checkpoint.bin");
  dem::Box out_box = setup.box;
  hooks.periodic = [&, checkpoint = hooks.periodic](dem::System& s) {
    checkpoint(s);
    if (snapshot_every > 0 && s.step_count() % snapshot_every == 0)
      dem::write_vtp(out + "/snapshot_" + std::to_string(s.step_count()) + ".vtp", s.to_pack(out_box));
  };
  const dem::SettleResult res = dem::settle(sys, so, hooks);
  if (!res.converged)
    std::cerr << "warning: not settled after " << res.steps << " steps (ratio " << res.ratio << ")\n";

  // --- outputs ---
  dem::Pack pack = sys.to_pack(out_box);
  pack.box.hi[2] = std::max(setup.box.hi[2], dem::pack_top(pack));
  pack.seed = std::int64_t(setup.seed);
  // The pack first: a failure in the measures below must not lose the run.
  dem::write_pack_csv(out + "/pack.csv", pack,
                      "sedrock-sediment seed " + std::to_string(setup.seed) + ", " + std::to_string(res.steps) + " steps");
  dem::write_vtp(out + "/final.vtp", pack);
  SettleRecord rec;
  rec.steps = res.steps;
  rec.converged = res.converged;
  rec.unbalanced_force_ratio = res.ratio;
  rec.gravity_number_C = sys.gravity_number();
  rec.alpha_bar = sys.alpha_bar();
  rec.dt_over_critical = sc.dt_s / sys.critical_dt_s();
  rec.threads = sc.threads;
  Json summary = sediment_summary("sedrock-sediment", pack, plan, rec);
  summary["wall_seconds"] = clock.seconds();
  write_summary(out, summary);
  std::cerr << "porosity: region " << summary["porosity_region"].dump() << ", layer " << summary["porosity_layer"].dump()
            << "; pack height " << summary["pack_height_m"].get<double>() * 1e3 << " mm; " << res.steps << " steps; "
            << clock.seconds() << " s\n";
  return summary;
}

}  // namespace sedrock::app
