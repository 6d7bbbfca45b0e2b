// Reading the shared DEM config sections.
#include "sedrock/stages/dem_config.hpp"

#include "sedrock/dem/errors.hpp"

namespace sedrock::app {

dem::MaterialSI read_material(Config& c, const dem::MaterialSI& d) {
  dem::MaterialSI m;
  m.density_kg_m3 = c.number("material.density_kg_m3", d.density_kg_m3);
  m.kn_N_m = c.number("material.kn_N_m", d.kn_N_m);
  m.kt_N_m = c.number("material.kt_N_m", d.kt_N_m);
  m.friction = c.number("material.friction", d.friction);
  m.cohesion_N = c.number("material.cohesion_N", d.cohesion_N);
  m.beta_s = c.number("material.beta_s", d.beta_s);
  m.gamma_n_per_s = c.number("material.gamma_n_per_s", d.gamma_n_per_s);
  m.alpha_per_s = c.number("material.alpha_per_s", d.alpha_per_s);
  m.spin_drag = c.boolean("material.spin_drag", d.spin_drag);
  return m;
}

dem::LawSettings read_contact(Config& c, const std::string& table) {
  dem::LawSettings ls;
  ls.model = c.string(table + ".model", ls.model);
  try {
    dem::with_contact_law(ls.model, [&](auto law) {
      for (const dem::LawKey& k : decltype(law)::keys()) {
        const std::string key = table + "." + k.key;
        if (c.has(key)) ls.values[k.key] = c.number(key, k.default_value);
      }
    });
  } catch (const dem::InputError& e) {
    throw dem::InputError(c.source() + ": " + e.what());
  }
  return ls;
}

Json contact_json(const dem::LawSettings& ls) {
  Json j{{"model", ls.model}};
  for (const auto& [key, value] : ls.values) j[key] = value;
  return j;
}

void read_solver(Config& c, dem::SystemConfig& sc) {
  sc.dt_s = c.number("solver.dt_s", sc.dt_s);
  sc.skin_m = c.number("solver.skin_m", sc.skin_m);
  const long threads = c.integer("solver.threads", sc.threads);
  check_threads(threads, "solver.threads");
  sc.threads = int(threads);
  sc.sort_every_builds = int(c.integer("solver.sort_every_builds", sc.sort_every_builds));
  sc.allow_large_dt = c.boolean("solver.allow_large_dt", sc.allow_large_dt);
}

dem::SizeDistribution read_sizes(Config& c, const dem::SizeDistribution& d) {
  dem::SizeDistribution s = d;
  const std::string law = c.string("sizes.law", "uniform");
  if (law == "uniform") s.law = dem::SizeLaw::Uniform;
  else if (law == "normal") s.law = dem::SizeLaw::Normal;
  else if (law == "lognormal") s.law = dem::SizeLaw::LogNormal;
  else if (law == "table") s.law = dem::SizeLaw::Table;
  else throw dem::InputError(c.source() + ": 'sizes.law' must be uniform, normal, lognormal or table");
  s.r_min_m = c.number("sizes.r_min_m", d.r_min_m);
  s.r_max_m = c.number("sizes.r_max_m", d.r_max_m);
  s.mean_m = c.number("sizes.mean_m", d.mean_m);
  s.stddev_m = c.number("sizes.stddev_m", d.stddev_m);
  s.median_m = c.number("sizes.median_m", d.median_m);
  s.sigma_ln = c.number("sizes.sigma_ln", d.sigma_ln);
  s.table_radius_m = c.numbers("sizes.table_radius_m", d.table_radius_m);
  s.table_cdf = c.numbers("sizes.table_cdf", d.table_cdf);
  const std::string basis = c.string("sizes.table_basis", "number");
  if (basis == "number") s.table_basis = dem::CurveBasis::Number;
  else if (basis == "mass") s.table_basis = dem::CurveBasis::Mass;
  else throw dem::InputError(c.source() + ": 'sizes.table_basis' must be number or mass");
  s.validate();
  return s;
}

Json material_json(const dem::MaterialSI& m) {
  return Json{{"density_kg_m3", m.density_kg_m3}, {"kn_N_m", m.kn_N_m},         {"kt_N_m", m.kt_N_m},
              {"friction", m.friction},           {"cohesion_N", m.cohesion_N}, {"beta_s", m.beta_s},
              {"gamma_n_per_s", m.gamma_n_per_s}, {"alpha_per_s", m.alpha_per_s},
              {"spin_drag", m.spin_drag}};
}

dem::MaterialSI depositional_material_defaults() {
  dem::MaterialSI m;
  m.kn_N_m = 100;
  m.kt_N_m = 66;
  m.gamma_n_per_s = 5.784e4;
  m.alpha_per_s = 10;
  return m;
}

dem::SystemConfig read_system_config(Config& c, int threads_override, bool force) {
  dem::SystemConfig sc;
  sc.material = read_material(c, depositional_material_defaults());
  sc.contact = read_contact(c);
  sc.dt_s = 1e-6;
  read_solver(c, sc);
  if (threads_override != 0) {  // 0: not given
    check_threads(threads_override, "--threads");
    sc.threads = threads_override;
  }
  if (force) sc.allow_large_dt = true;
  const auto g = c.numbers("gravity_m_s2", {0, 0, -9.81});
  if (g.size() != 3) throw dem::InputError(c.source() + ": 'gravity_m_s2' needs three numbers");
  sc.gravity_m_s2 = dem::Vec3(g[0], g[1], g[2]);
  return sc;
}

}  // namespace sedrock::app

namespace sedrock::app {

dem::RunHooks stage_hooks(const std::string& stage, const std::string& figure, long progress_every,
                          long checkpoint_every, double checkpoint_wall_s, const std::string& checkpoint_path) {
  dem::RunHooks hooks;
  hooks.progress_every = progress_every;
  hooks.progress = [stage, figure](const dem::Progress& p) {
    print_progress(stage, p.step, figure, p.figure, p.target, p.elapsed_s, p.eta_s);
  };
  hooks.periodic_every = checkpoint_every;
  hooks.periodic_every_wall_s = checkpoint_wall_s;
  hooks.periodic = [checkpoint_path](dem::System& s) { s.save_checkpoint(checkpoint_path); };
  return hooks;
}

}  // namespace sedrock::app
