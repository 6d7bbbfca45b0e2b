// Reading sedrock-biaxial's config and command line.
#include "sedrock/stages/compression_options.hpp"

#include <cmath>
#include <set>
#include <iostream>

#include "sedrock/stages/dem_config.hpp"
#include "sedrock/stages/resources.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/stiffness_rules.hpp"
#include "sedrock/stages/value_checks.hpp"

namespace sedrock::app {

namespace {

// The sections of sedrock-biaxial's config, read in this order (the first bad key is reported).

/// The dimension, the seed and the scale (with their flags).
void read_run_basics(Config& c, const BiaxialFlags& f, RunSpec& spec) {
  const auto& given = f.given;
  { const int cfg_dim = int(c.integer("dimension", 2)); spec.dimension = given_or(given, "--dim", f.dim, cfg_dim); }
  if (spec.dimension != 2 && spec.dimension != 3) throw dem::InputError("'dimension' must be 2 or 3");
  const long cfg_seed = c.integer("seed", 1);
  if (!given.count("--seed") && cfg_seed < 0) throw dem::InputError("'seed' must be >= 0, got " + std::to_string(cfg_seed));
  spec.seed = std::uint64_t(given_or<long long>(given, "--seed", f.seed, cfg_seed));
  { const double cfg = c.number("specimen.scale", 1.0); spec.scale = given_or(given, "--scale", f.scale, cfg); }
  require_positive(spec.scale, "specimen.scale");

}

void read_specimen_section(Config& c, RunSpec& spec) {
  const int nd = spec.dimension;
  // [specimen] — the paper's 40 mm × 60 mm box of 12,130 disks (3D: a 4 × 4 × 6 mm box by default).
  auto& sp = spec.specimen;
  sp.dimension = nd;
  const double w = c.number("specimen.width_m", nd == 2 ? 0.040 : 0.004);
  const double d = c.number("specimen.depth_m", 0.004);
  const double h = c.number("specimen.height_m", nd == 2 ? 0.060 : 0.006);
  require_positive(w, "specimen.width_m");
  require_positive(h, "specimen.height_m");
  if (nd == 3) require_positive(d, "specimen.depth_m");
  sp.size_m = nd == 2 ? std::array<double, 3>{w * spec.scale, h * spec.scale, 0.0}
                      : std::array<double, 3>{w * spec.scale, d * spec.scale, h * spec.scale};
  const long n0 = c.integer("specimen.n_grains", nd == 2 ? 12130 : 0);
  sp.r_min_m = c.number("specimen.r_min_m", 0.20e-3);
  sp.r_max_m = c.number("specimen.r_max_m", 0.26e-3);
  require_positive(sp.r_min_m, "specimen.r_min_m");
  require_positive(sp.r_max_m, "specimen.r_max_m");
  if (sp.r_min_m > sp.r_max_m) throw dem::InputError("'specimen.r_min_m' > 'specimen.r_max_m'");
  if (n0 < 0) throw dem::InputError("'specimen.n_grains' must be >= 0 (0: from the solid fraction)");
  double n_grains = 0;  // in double first: a box of a kilometre holds more grains than a long
  if (n0 > 0) {
    n_grains = double(n0) * std::pow(spec.scale, nd);
  } else {
    // From the solid fraction at the drawn sizes (radii uniform in [r_min, r_max]): 3D 0.62 of
    // the box volume; 2D 0.84 of its area, the fraction the paper's 12,130 disks cover in 40 x 60 mm.
    auto mean_power = [&](int p) {  // <r^p> of the uniform draw (r_min = r_max: r^p)
      const double a = sp.r_min_m, b = sp.r_max_m;
      return b - a > 1e-12 * b ? (std::pow(b, p + 1) - std::pow(a, p + 1)) / ((p + 1) * (b - a)) : std::pow(b, p);
    };
    if (nd == 3)
      n_grains = 0.62 * sp.size_m[0] * sp.size_m[1] * sp.size_m[2] / (4.0 / 3.0 * M_PI * mean_power(3));
    else
      n_grains = 0.84 * sp.size_m[0] * sp.size_m[1] / (M_PI * mean_power(2));
  }
  check_grain_memory(n_grains, nd, 2 * nd, n0 > 0 ? "specimen.n_grains" : "specimen size (grains from the box)");
  sp.n_grains = std::lround(n_grains);
  sp.placement_solid_fraction = c.number("specimen.placement_solid_fraction", nd == 2 ? 0.40 : 0.30);
  sp.min_contacts = int(c.integer("specimen.min_contacts", 3));
  sp.floater_rounds = int(c.integer("specimen.floater_rounds", sp.floater_rounds));
  sp.floater_growth = c.number("specimen.floater_growth", 0.05);
  sp.max_steps = c.integer("specimen.max_steps", 3'000'000);
  // Jamming by cycles of radius change and relaxation (make_specimen validates, naming each key).
  sp.genesis_drag_per_s = c.number("specimen.genesis_drag_per_s", sp.genesis_drag_per_s);
  sp.jam_growth = c.number("specimen.jam_growth", sp.jam_growth);
  sp.relax_ratio = c.number("specimen.relax_ratio", sp.relax_ratio);
  sp.relax_max_steps = c.integer("specimen.relax_max_steps", sp.relax_max_steps);
  sp.jam_max_cycles = int(c.integer("specimen.jam_max_cycles", sp.jam_max_cycles));
  spec.bonding_gap_m = c.number("specimen.bonding_gap_m", 1e-6);
  require_nonneg(spec.bonding_gap_m, "specimen.bonding_gap_m");
  spec.max_specimen_overlap = c.number("specimen.max_overlap_fraction", 0.05);
  if (sp.min_contacts < 0 || sp.floater_rounds < 0) throw dem::InputError("'specimen.min_contacts' and 'floater_rounds' must be >= 0");
  require_positive(sp.floater_growth, "specimen.floater_growth");
  if (sp.max_steps < 1) throw dem::InputError("'specimen.max_steps' must be >= 1");

}

void read_material_section(Config& c, const BiaxialFlags& f, RunSpec& spec) {
  const int nd = spec.dimension;
  const auto& sp = spec.specimen;
  // [material] — grain ("ball") stiffnesses; a contact is the two in series.
  auto& m = spec.system.material;
  m.density_kg_m3 = c.number("material.density_kg_m3", 2646.0);
  spec.grain_kn_N_m = c.number("material.grain_kn_N_m", 8.0e10);
  spec.grain_kt_N_m = c.number("material.grain_kt_N_m", 5.3e10);
  m.friction = c.number("material.friction", 0.60);
  require_positive(m.density_kg_m3, "material.density_kg_m3");
  require_positive(spec.grain_kn_N_m, "material.grain_kn_N_m");
  require_positive(spec.grain_kt_N_m, "material.grain_kt_N_m");
  require_nonneg(m.friction, "material.friction");
  // The paper's 2D grain stiffnesses as contacts (2D: in series; 3D: the same contact modulus).
  const dem::ContactSprings springs =
      dem::contact_springs_from_2d_grains(nd, spec.grain_kn_N_m, spec.grain_kt_N_m, 0.5 * (sp.r_min_m + sp.r_max_m));
  m.kn_N_m = springs.kn_N_m;
  m.kt_N_m = springs.kt_N_m;
  const std::string cfg_damping = c.string("material.damping", "local");
  const std::string damping = !f.damping.empty() ? f.damping : cfg_damping;
  if (damping != "local" && damping != "viscous") throw dem::InputError("'material.damping' must be local or viscous");
  spec.damping = damping == "local" ? DampingMode::Local : DampingMode::Viscous;
  spec.local_damping = c.number("material.local_damping", 0.5);
  spec.alpha_bar = c.number("material.alpha_bar", 0.5);
  if (!(spec.local_damping >= 0 && spec.local_damping < 1)) throw dem::InputError("'material.local_damping' must lie in [0, 1)");
  require_nonneg(spec.alpha_bar, "material.alpha_bar");

}

void read_bonds_section(Config& c, RunSpec& spec) {
  // [bonds] — the paper's Gaussian strengths.
  auto& st = spec.strengths;
  st.normal_mean_pa = c.number("bonds.normal_strength_mean_pa", 110e6);
  st.normal_sd_pa = c.number("bonds.normal_strength_sd_pa", 35e6);
  st.shear_mean_pa = c.number("bonds.shear_strength_mean_pa", 130e6);
  st.shear_sd_pa = c.number("bonds.shear_strength_sd_pa", 20e6);
  require_positive(st.normal_mean_pa, "bonds.normal_strength_mean_pa");
  require_nonneg(st.normal_sd_pa, "bonds.normal_strength_sd_pa");
  require_positive(st.shear_mean_pa, "bonds.shear_strength_mean_pa");
  require_nonneg(st.shear_sd_pa, "bonds.shear_strength_sd_pa");
  spec.redraw_strengths = c.boolean("bonds.redraw", false);

}

void read_test_section(Config& c, const BiaxialFlags& f, RunSpec& spec) {
  const auto& given = f.given;
  auto& sp = spec.specimen;
  // [test]
  auto& t = spec.test;
  { const double cfg = c.number("test.confining_stress_pa", 28e6); t.confining_stress_pa = given_or(given, "--confining-stress", f.p3, cfg); }
  require_positive(t.confining_stress_pa, "test.confining_stress_pa");
  { const double cfg = c.number("test.strain_rate_per_s", 1.0); t.strain_rate_per_s = given_or(given, "--rate", f.rate, cfg); }
  require_positive(t.strain_rate_per_s, "test.strain_rate_per_s");
  const double ms = c.number("test.max_strain", 0.0);
  t.max_strain = given_or(given, "--max-strain", f.max_strain, ms);
  spec.max_strain_given = t.max_strain > 0;
  if (!std::isfinite(t.max_strain) || t.max_strain < 0 || t.max_strain >= 0.5)
    throw dem::InputError("'test.max_strain' must lie in [0, 0.5) (0: automatic)");
  t.servo_alpha = c.number("test.servo_alpha", 0.5);
  t.servo_max_speed_m_s = c.number("test.servo_max_speed_m_s", t.servo_max_speed_m_s);
  t.sample_every = c.integer("test.sample_every", 50);
  t.servo_integral_gain = c.number("test.servo_integral_gain", 0.1);
  t.confine_tolerance = c.number("test.confine_tolerance", 0.002);
  spec.platen_friction = c.number("test.platen_friction", 0.0);
  if (!std::isfinite(spec.platen_friction) || spec.platen_friction < 0 || spec.platen_friction > 10)
    throw dem::InputError("'test.platen_friction' must lie in [0, 10]");
  // Not given: 1% of P3. Given: used as given (a value <= 0 is refused, not replaced).
  sp.seating_stress_pa = c.number("specimen.seating_stress_pa", 0.01 * t.confining_stress_pa);
  require_positive(sp.seating_stress_pa, "specimen.seating_stress_pa");

}

void read_solver_section(Config& c, const BiaxialFlags& f, RunSpec& spec) {
  const auto& given = f.given;
  const int nd = spec.dimension;
  const auto& sp = spec.specimen;
  const auto& m = spec.system.material;
  const auto& t = spec.test;
  // [solver]
  auto& sc = spec.system;
  sc.dimension = nd;
  sc.gravity_m_s2 = dem::Vec3::Zero();
  const double mmin = nd == 2 ? m.density_kg_m3 * M_PI * sp.r_min_m * sp.r_min_m * sc.disk_thickness_m
                              : m.density_kg_m3 * 4.0 / 3.0 * M_PI * std::pow(sp.r_min_m, 3);
  // [contact]: the law of unbonded contacts (the bonds keep the linear springs above).
  sc.contact = read_contact(c);
  sc.dt_s = c.number("solver.dt_s", dem::compression_time_step_s(m, sc.contact, sp.r_min_m, mmin, m.kn_N_m));
  require_positive(sc.dt_s, "solver.dt_s");
  sc.skin_m = c.number("solver.skin_m", 0.2 * sp.r_max_m);
  require_nonneg(sc.skin_m, "solver.skin_m");
  { const int cfg = int(c.integer("solver.threads", 1)); sc.threads = given_or(given, "--threads", f.threads, cfg); }
  if (sc.threads < 1 || sc.threads > 256) throw dem::InputError("'solver.threads' must lie in 1..256");
  sc.allow_large_dt = spec.force;
  // Inputs that imply unbounded work, refused before the genesis (issue 21, class 2).
  {
    // A confining stress the linear contacts cannot carry: at P3 / E_c = 0.05 the overlaps are
    // already several per cent of a radius (E_c the contact modulus: kn per metre of thickness
    // in 2D, kn / 2R in 3D; the paper's 28 MPa is 3.5e-4 of it).
    const double rbar = 0.5 * (sp.r_min_m + sp.r_max_m);
    const double e_c = nd == 2 ? m.kn_N_m / sc.disk_thickness_m : m.kn_N_m / (2 * rbar);
    if (!(t.confining_stress_pa <= 0.05 * e_c))
      throw dem::InputError("'test.confining_stress_pa' (--confining-stress) = " + std::to_string(t.confining_stress_pa) +
                            " Pa is more than 5% of the contact modulus (" + std::to_string(e_c) +
                            " Pa): the grains would overlap by more than the linear contact law allows, and the servo "
                            "would never reach it");
  }
  if (spec.bonding_gap_m >= sc.skin_m && sc.skin_m > 0)
    throw dem::InputError("'specimen.bonding_gap_m' must be smaller than 'solver.skin_m'");

}

void read_output_section(Config& c, const BiaxialFlags& f, RunSpec& spec) {
  const auto& given = f.given;
  spec.checkpoint_every = given_or(given, "--checkpoint-every", f.checkpoint_every, c.integer("output.checkpoint_every", 200000));
  spec.checkpoint_every_wall_s = given_or(given, "--checkpoint-every-wall-s", f.checkpoint_wall, c.number("output.checkpoint_every_wall_s", 0.0));
  check_checkpoint_wall_s(spec.checkpoint_every_wall_s);
  spec.progress_every = c.integer("output.progress_every", 20000);
  if (spec.checkpoint_every < 0 || spec.progress_every < 0)
    throw dem::InputError("'output.checkpoint_every' and 'output.progress_every' must be >= 0");
}

}  // namespace

void read_run_spec_config(Config& c, const BiaxialFlags& f, RunSpec& spec) {
  read_run_basics(c, f, spec);
  read_specimen_section(c, spec);
  read_material_section(c, f, spec);
  read_bonds_section(c, spec);
  read_test_section(c, f, spec);
  read_solver_section(c, f, spec);
  read_output_section(c, f, spec);
  spec.specimen.seed = spec.seed;
  c.reject_unknown();
}

Json run_spec_json(const RunSpec& s) {
  const auto& sp = s.specimen;
  return Json{{"file", s.config_path},
              {"dimension", s.dimension},
              {"scale", s.scale},
              {"specimen", {{"size_m", sp.size_m}, {"n_grains", sp.n_grains}, {"r_min_m", sp.r_min_m},
                            {"r_max_m", sp.r_max_m}, {"seating_stress_pa", sp.seating_stress_pa},
                            {"bonding_gap_m", s.bonding_gap_m}, {"from_file", s.specimen_path}}},
              {"contact", contact_json(s.system.contact)},
              {"material", {{"density_kg_m3", s.system.material.density_kg_m3}, {"grain_kn_N_m", s.grain_kn_N_m},
                            {"grain_kt_N_m", s.grain_kt_N_m}, {"contact_kn_N_m", s.system.material.kn_N_m},
                            {"contact_kt_N_m", s.system.material.kt_N_m}, {"friction", s.system.material.friction},
                            {"local_damping", s.damping == DampingMode::Local ? s.local_damping : 0.0},
                            {"alpha_bar", s.damping == DampingMode::Viscous ? s.alpha_bar : 0.0}}},
              {"bonds", {{"normal_strength_mean_pa", s.strengths.normal_mean_pa},
                         {"normal_strength_sd_pa", s.strengths.normal_sd_pa},
                         {"shear_strength_mean_pa", s.strengths.shear_mean_pa},
                         {"shear_strength_sd_pa", s.strengths.shear_sd_pa}, {"unbreakable", s.no_break},
                         {"redrawn", s.redraw_strengths}}},
              {"test", {{"confining_stress_pa", s.test.confining_stress_pa}, {"strain_rate_per_s", s.test.strain_rate_per_s},
                        {"max_strain", s.test.max_strain}, {"servo_alpha", s.test.servo_alpha},
                        {"servo_max_speed_m_s", s.test.servo_max_speed_m_s},
                        {"servo_integral_gain", s.test.servo_integral_gain}, {"sample_every", s.test.sample_every},
                        {"platen_friction", s.platen_friction}}},
              {"solver", {{"dt_s", s.system.dt_s}, {"skin_m", s.system.skin_m}, {"threads", s.system.threads}}}};
}

double wave_transit_time_s(const RunSpec& s, double height_m, double porosity) {
  const double kn = s.system.material.kn_N_m;
  const double rbar = 0.5 * (s.specimen.r_min_m + s.specimen.r_max_m);
  const double e = s.dimension == 2 ? kn / s.system.disk_thickness_m : kn / (2 * rbar);
  const double rho_b = s.system.material.density_kg_m3 * (1 - porosity);
  return height_m / std::sqrt(e / rho_b);
}

}  // namespace sedrock::app
