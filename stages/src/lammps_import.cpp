// The LAMMPS job's result read back into a sedrock pack and summary (lammps_job.hpp, docs/lammps.md).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/lammps_dump.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/dem/system.hpp"
#include "sedrock/dem/vtk_io.hpp"
#include "sedrock/stages/dem_config.hpp"
#include "sedrock/stages/lammps_job.hpp"

namespace sedrock::app {

namespace {

/// The contact law's elastic force (N) on a grain of radius `r_m` pressed `overlap_m` into a wall,
/// at rest (its spring alone; 0 when apart): kn Un for the linear law, 4/3 E* sqrt(R) Un^1.5 for
/// Hertz-Mindlin. Evaluated by the law itself in SI units.
double wall_spring_force_N(const dem::SystemConfig& sc, double overlap_m, double r_m) {
  if (!(overlap_m > 0)) return 0.0;
  double f = 0;
  dem::with_contact_law(sc.contact.model, [&](auto law) {
    using Law = decltype(law);
    const auto p = Law::make_wall(sc.material, sc.contact, dem::Scales::identity(), r_m);
    dem::Vec3 shear = dem::Vec3::Zero();
    const dem::PairGeometry g{dem::Vec3::UnitZ(), overlap_m, r_m, dem::Vec3::Zero(), 1.0};
    f = Law::eval(g, shear, 0.0, p).normal;
  });
  return f;
}

const char* const kApp = "sedrock-lammps import";

/// What the LAMMPS log says of its runs: "Loop time of T on N procs for S steps with A atoms".
struct LogRuns {
  int ranks = 0;
  double loop_seconds = 0, particle_steps = 0;
};

LogRuns read_log(const std::string& path) {
  LogRuns r;
  std::ifstream in(path);
  if (!in) return r;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Loop time of ", 0) != 0) continue;
    std::istringstream s(line.substr(13));
    double t = 0, steps = 0, atoms = 0;
    int n = 0;
    std::string on, procs, for_, steps_w, with;
    if (s >> t >> on >> n >> procs >> for_ >> steps >> steps_w >> with >> atoms && on == "on" && for_ == "for") {
      r.ranks = n;
      r.loop_seconds += t;
      r.particle_steps += steps * atoms;
    }
  }
  return r;
}

std::array<double, 6> six(Config& rec, const std::string& key) {
  const auto v = rec.numbers(key, {});
  if (v.size() != 6) throw dem::InputError(rec.source() + ": '" + key + "' needs six numbers x0,x1,y0,y1,z0,z1 (m)");
  std::array<double, 6> a{};
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(v[std::size_t(i)])) throw dem::InputError(rec.source() + ": '" + key + "' holds a number that is not finite");
    a[std::size_t(i)] = v[std::size_t(i)];
  }
  for (int ax = 0; ax < 3; ++ax)
    if (!(a[std::size_t(2 * ax + 1)] > a[std::size_t(2 * ax)]))
      throw dem::InputError(rec.source() + ": '" + key + "' has an empty extent on axis " + "xyz"[ax]);
  return a;
}

dem::Box box_of(const std::array<double, 6>& a) {
  dem::Box b;
  for (int ax = 0; ax < 3; ++ax) {
    b.lo[std::size_t(ax)] = a[std::size_t(2 * ax)];
    b.hi[std::size_t(ax)] = a[std::size_t(2 * ax + 1)];
  }
  return b;
}

/// The solver's scales of the pack (gravity number, ᾱ, the stable step), as sedrock's run has them.
dem::System system_of(const dem::Pack& pack, const dem::SystemConfig& config) {
  dem::SystemConfig c = config;
  for (int a = 0; a < 3; ++a)
    if (pack.periodic[std::size_t(a)]) {
      c.periodic[std::size_t(a)] = true;
      c.period_lo_m[std::size_t(a)] = pack.box.lo[std::size_t(a)];
      c.period_hi_m[std::size_t(a)] = pack.box.hi[std::size_t(a)];
    }
  c.allow_large_dt = true;  // only the scales are wanted
  dem::System sys(c);
  sys.add_pack(pack);
  sys.initialize();
  return sys;
}

Json lammps_json(const std::string& dump, const std::string& walls, const std::string& log, const LogRuns& runs,
                 long steps) {
  Json j{{"dump", dump}, {"walls", walls}, {"steps", steps}};
  if (runs.ranks > 0) {
    j["log"] = log;
    j["ranks"] = runs.ranks;
    j["loop_seconds"] = runs.loop_seconds;
    j["particle_steps_per_second"] = runs.loop_seconds > 0 ? runs.particle_steps / runs.loop_seconds : 0.0;
  }
  return j;
}

}  // namespace

namespace {

/// The job's record of its walls (final.walls), its keys checked; the stage's own config keys are
/// read into `splan` or `cplan` between them, as the exporter read them.
struct WallsRecord {
  std::string stage;
  std::array<double, 6> box_m{};
  std::vector<double> per;
  long grains = -1, step = -1, id_offset = 0, seed = -1, settled = -1;
  double ratio = NAN, h0 = NAN, h0_top = NAN, h0_half = NAN, platen_start = NAN, platen = NAN;
  std::string input_rel;
};

WallsRecord read_walls_record(const std::string& walls_path, Config& cfg, SedimentPlan& splan, CompactPlan& cplan) {
  WallsRecord r;
  if (!std::filesystem::is_regular_file(walls_path))
    throw dem::InputError("'--walls': no record of the walls '" + walls_path +
                          "' (the LAMMPS job writes final.walls beside final.dump at its end; did it finish?)");
  Config rec = Config::load(walls_path);
  r.stage = rec.string("stage", "");
  if (r.stage != "sediment" && r.stage != "compact")
    throw dem::InputError(walls_path + ": 'stage' must be \"sediment\" or \"compact\", got \"" + r.stage + "\"");
  (void)rec.string("exported_by", "");
  r.box_m = six(rec, "box_m");
  r.per = rec.numbers("periodic", {0, 0, 0});
  if (r.per.size() != 3) throw dem::InputError(walls_path + ": 'periodic' needs three numbers (1 periodic, 0 walls)");
  r.grains = rec.integer("grains", -1);
  r.step = rec.integer("step", -1);
  r.id_offset = rec.integer("id_offset", 0);
  r.ratio = rec.number("unbalanced_force_ratio", NAN);

  // The stage's keys, read and checked as the exporter read them (unknown keys are errors).
  if (r.stage == "sediment") splan = read_sediment_plan(cfg, SedimentOverrides{});
  else {
    (void)cfg.string("compact.pack", "");  // sedrock-compact's input; the job's is its record's
    cplan = read_compact_plan(cfg, CompactOverrides{});
  }
  cfg.reject_unknown();
  r.seed = r.stage == "sediment" ? rec.integer("seed", -1) : -1;
  r.settled = r.stage == "sediment" ? rec.integer("settled", -1) : -1;
  r.input_rel = r.stage == "compact" ? rec.string("input_pack", "input_pack.csv") : "";
  r.h0 = r.stage == "compact" ? rec.number("h0_m", NAN) : NAN;
  r.h0_top = r.stage == "compact" ? rec.number("h0_top_m", NAN) : NAN;
  r.h0_half = r.stage == "compact" ? rec.number("h0_half_density_m", NAN) : NAN;
  r.platen_start = r.stage == "compact" ? rec.number("platen_start_m", NAN) : NAN;
  r.platen = r.stage == "compact" ? rec.number("platen_z_m", NAN) : NAN;
  rec.reject_unknown();
  if (r.grains < 1 || r.step < 0) throw dem::InputError(walls_path + ": 'grains' and 'step' must be given (>= 1, >= 0)");
  if (r.stage == "sediment" && (r.seed < 0 || (r.settled != 0 && r.settled != 1)))
    throw dem::InputError(walls_path + ": 'seed' (>= 0) and 'settled' (0 or 1) must be given");
  if (r.stage == "compact")
    for (const auto& [k, v] : {std::pair{"h0_m", r.h0}, {"h0_top_m", r.h0_top}, {"h0_half_density_m", r.h0_half},
                               {"platen_start_m", r.platen_start}, {"platen_z_m", r.platen}})
      if (!std::isfinite(v)) throw dem::InputError(walls_path + ": '" + k + "' must be a finite number");

  return r;
}

/// The dump must be the job's end: its grain count, step and periodic axes.
std::array<bool, 3> check_dump(const dem::LammpsDump& dump, const WallsRecord& w, const std::string& dump_path,
                               const std::string& walls_path) {
  const long grains = w.grains, step = w.step;
  const auto& per = w.per;
  if (long(dump.pack.grains.size()) != grains)
    throw dem::InputError("'--dump': " + dump_path + " holds " + std::to_string(dump.pack.grains.size()) +
                          " grains, the job " + std::to_string(grains) + " (" + walls_path + ")");
  if (dump.timestep != step)
    throw dem::InputError("'--dump': " + dump_path + " is of step " + std::to_string(dump.timestep) + ", the walls' record of step " +
                          std::to_string(step) + ": not the same job's end");
  std::array<bool, 3> periodic{};
  for (int a = 0; a < 3; ++a) {
    periodic[std::size_t(a)] = per[std::size_t(a)] != 0;
    if (dump.periodic[std::size_t(a)] != periodic[std::size_t(a)])
      throw dem::InputError("'--dump': " + dump_path + " is " + (dump.periodic[std::size_t(a)] ? "" : "not ") +
                            "periodic along " + "xyz"[a] + ", the job was " + (periodic[std::size_t(a)] ? "" : "not"));
  }
  return periodic;
}

/// The imported sedimentation: pack.csv, final.vtp and sedrock-sediment's summary.
Json imported_sediment(dem::Pack& pack, SedimentPlan& splan, const WallsRecord& w, const std::array<bool, 3>& periodic,
                       const LogRuns& runs, const std::string& dump_path, const std::string& out) {
  // The box as sedrock-sediment writes it: the walls, its top raised to the highest grain.
  splan.setup.box = pack.box;
  splan.setup.seed = std::uint64_t(w.seed);
  splan.setup.n_grains = w.grains;
  splan.setup.periodic_sides = periodic[0] && periodic[1];
  pack.box.hi[2] = std::max(pack.box.hi[2], dem::pack_top(pack));
  pack.seed = w.seed;
  dem::check_pack(pack, "the LAMMPS pack " + dump_path);
  dem::write_pack_csv(out + "/pack.csv", pack, "sedrock-lammps import of " + dump_path + ", step " + std::to_string(w.step));
  dem::write_vtp(out + "/final.vtp", pack);
  const dem::System sys = system_of(pack, splan.system);
  SettleRecord r;
  r.steps = w.step;
  r.converged = w.settled == 1;
  r.unbalanced_force_ratio = w.ratio;
  r.gravity_number_C = sys.gravity_number();
  r.alpha_bar = sys.alpha_bar();
  r.dt_over_critical = splan.system.dt_s / sys.critical_dt_s();
  r.threads = runs.ranks;
  return sediment_summary(kApp, pack, splan, r);
}

/// The imported compaction: pack.csv, final.vtp and sedrock-compact's summary (the platen's stress
/// from the final overlaps).
Json imported_compaction(dem::Pack& pack, const CompactPlan& cplan, const WallsRecord& w, const LogRuns& runs,
                         const std::string& dump_path, const std::string& walls_path, const std::string& out) {
  const std::string input_path = (std::filesystem::path(walls_path).parent_path() / w.input_rel).string();
  const dem::Pack input = dem::read_pack_csv(input_path);
  if (input.grains.size() != pack.grains.size())
    throw dem::InputError(input_path + " holds " + std::to_string(input.grains.size()) + " grains, the dump " +
                          std::to_string(pack.grains.size()));
  // The box as sedrock-compact writes it: the input's walls, its top the w.platen.
  pack.box = input.box;
  pack.box.hi[2] = w.platen;
  pack.seed = input.seed;
  dem::check_pack(pack, "the LAMMPS pack " + dump_path);
  dem::write_pack_csv(out + "/pack.csv", pack, "sedrock-lammps import of " + dump_path + ", step " + std::to_string(w.step));
  dem::write_vtp(out + "/final.vtp", pack);
  const Json m = compaction_measures(input, pack, cplan.voxel_m);
  const double reduction = 1 - (w.platen - input.box.lo[2]) / w.h0;
  // The w.platen's stress from the final overlaps (the spring force; the run ends at rest or near it).
  double force = 0, dsum = 0;
  for (const auto& g : pack.grains) {
    force += wall_spring_force_N(cplan.system, g.r - (w.platen - g.z), g.r);
    dsum += 2 * g.r;
  }
  const double area = input.box.extent(0) * input.box.extent(1);
  const double stress = force / area;
  const double dbar = dsum / double(pack.grains.size());
  const dem::MaterialSI& mat = cplan.system.material;
  const auto& fr = cplan.friction;
  Json summary{{"app", kApp},
                 {"method", "wall"},
                 {"input_pack", input_path},
                 {"n_grains", m["n_grains"]},
                 {"bulk_volume_reduction", reduction},
                 {"target_reached", reduction >= cplan.plan.target_reduction * (1 - 1e-9)},
                 {"h0_rule", dem::h0_rule_name(cplan.plan.h0_rule)},
                 {"h0_m", w.h0},
                 {"h0_top_m", w.h0_top},
                 {"h0_half_density_m", w.h0_half},
                 {"seated_step", nullptr},
                 {"shift_factor", nullptr}};
  for (const auto& [k, v] : m.items()) summary[k] = v;
  summary["wall_stress_pa"] = stress;
  summary["wall_stress_note"] = "the platen's spring force from the final overlaps (the contact law at rest); scales with the (softened) contact stiffness";
  summary["inertial_number"] = stress > 0 ? cplan.plan.strain_rate_per_s * dbar * std::sqrt(mat.density_kg_m3 / stress) : 0.0;
  summary["strain_rate_per_s"] = cplan.plan.strain_rate_per_s;
  summary["steps"] = w.step;
  summary["threads"] = runs.ranks;
  summary["wall_seconds"] = 0.0;
  summary["seed"] = input.seed >= 0 ? Json(input.seed) : Json(nullptr);
  summary["unbalanced_force_ratio"] = w.ratio;
  summary["config"] = {{"file", cplan.config_file}, {"axes", cplan.axes}, {"material", material_json(mat)},
                       {"wall_friction", cplan.wall_friction < 0 ? mat.friction : cplan.wall_friction},
                       {"floor_friction", fr.floor < 0 ? mat.friction : fr.floor},
                       {"platen_friction", fr.platen < 0 ? mat.friction : fr.platen},
                       {"side_wall_friction", fr.sides < 0 ? mat.friction : fr.sides},
                       {"seat_stress_factor", cplan.plan.seat_stress_factor}};
  return summary;
}

}  // namespace

Json import_lammps(const std::string& dump_path, const std::string& walls_path, const std::string& log_path,
                   Config& cfg, const std::string& out) {
  Stopwatch clock;
  SedimentPlan splan;
  CompactPlan cplan;
  const WallsRecord w = read_walls_record(walls_path, cfg, splan, cplan);
  const dem::LammpsDump dump = dem::read_lammps_dump(dump_path);
  const std::array<bool, 3> periodic = check_dump(dump, w, dump_path, walls_path);
  const LogRuns runs = read_log(log_path);
  make_output_dir(out);
  dem::Pack pack = dump.pack;
  for (auto& g : pack.grains) g.id -= w.id_offset;  // back to the pack's own ids
  pack.periodic = periodic;
  pack.has_box = true;
  pack.box = box_of(w.box_m);
  Json summary = w.stage == "sediment" ? imported_sediment(pack, splan, w, periodic, runs, dump_path, out)
                                       : imported_compaction(pack, cplan, w, runs, dump_path, walls_path, out);
  summary["lammps"] = lammps_json(dump_path, walls_path, log_path, runs, w.step);
  summary["wall_seconds"] = clock.seconds();
  write_summary(out, summary);
  std::cerr << kApp << ": " << w.stage << ", " << w.grains << " grains at step " << w.step << "; porosity region "
            << summary["porosity_region"].dump() << ", layer " << summary["porosity_layer"].dump() << "; pack height "
            << summary["pack_height_m"].get<double>() * 1e3 << " mm\n";
  return summary;
}

}  // namespace sedrock::app
