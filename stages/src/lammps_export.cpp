// The sedimentation and wall compaction written as LAMMPS jobs (lammps_job.hpp, docs/lammps.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/dem/sedimentation.hpp"
#include "sedrock/stages/lammps_job.hpp"
#include "sedrock/version.hpp"

namespace sedrock::app {

namespace {

/// The shortest of 15 to 17 significant digits that reads back as the same double: every number
/// survives the trip through the deck, and 0.6 stays 0.6.
std::string num(double v) {
  char b[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}

/// LAMMPS ids start at 1: the offset that maps the pack's ids (sedrock's start at 0) onto them.
std::int64_t id_offset(const dem::Pack& pack) {
  std::int64_t lo = 1;
  for (const auto& g : pack.grains) lo = std::min(lo, g.id);
  return 1 - lo;
}

[[noreturn]] void cannot(const std::string& key, const std::string& why) {
  throw dem::InputError("'" + key + "': " + why + "; the LAMMPS job cannot express it (docs/lammps.md)");
}

bool is_hertz(const dem::SystemConfig& sc) { return sc.contact.model == dem::HertzMindlinLaw::name; }

/// LAMMPS's `damping tsuji` takes e and turns it into α with a polynomial that does not give e
/// back; the e to write is the one whose polynomial α is the α sedrock solved for the restitution.
double lammps_restitution_for(double e) {
  const double alpha = dem::HertzMindlinLaw::damping_for_restitution(e);
  if (alpha <= dem::HertzMindlinLaw::lammps_tsuji_damping(1.0)) return 1.0;
  double lo = 0, hi = 1;  // the polynomial falls from 1.27 at e = 0 to 3e-4 at e = 1
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (dem::HertzMindlinLaw::lammps_tsuji_damping(mid) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// The `granular` model words of a Hertz-Mindlin contact with Young's modulus `e_pa`, Poisson
/// ratio `nu` and friction `mu` (pair_coeff and the wall fixes share them).
std::string hertz_words(const dem::SystemConfig& sc, double e_pa, double nu, double mu) {
  const auto& ls = sc.contact;
  return "hertz/material " + num(e_pa) + " " + num(lammps_restitution_for(dem::HertzMindlinLaw::key(ls, "restitution"))) +
         " " + num(nu) + " tangential mindlin_rescale NULL " +
         num(dem::HertzMindlinLaw::key(ls, "tangential_damping_ratio")) + " " + num(mu) + " damping tsuji";
}

/// The wall's words: Debian's LAMMPS (29 Sep 2021) takes a wall's normal modulus as E/(2(1-ν))
/// (measured: docs/contact-laws.md), so the E written is the one that gives sedrock's grain-wall E*.
std::string hertz_wall_words(const dem::SystemConfig& sc, double mu) {
  const auto& ls = sc.contact;
  const double nu = dem::HertzMindlinLaw::poisson(ls);
  const double e_star = dem::HertzMindlinLaw::effective_modulus(dem::HertzMindlinLaw::youngs(ls), nu,
                                                                dem::HertzMindlinLaw::wall_youngs(ls),
                                                                dem::HertzMindlinLaw::wall_poisson(ls));
  return hertz_words(sc, 2 * (1 - nu) * e_star, nu, mu);
}

/// Refuse what the LAMMPS job and Debian's LAMMPS cannot do; return the stated differences.
std::vector<std::string> check_material(const dem::SystemConfig& sc) {
  const dem::MaterialSI& m = sc.material;
  const bool hertz = is_hertz(sc);
  if (sc.contact.model != dem::LinearLaw::name && !hertz)
    cannot("contact.model", "= " + sc.contact.model + ": the linear and the hertz_mindlin laws are exported");
  if (m.cohesion_N != 0)
    cannot("material.cohesion_N", "= " + dem::format_g(m.cohesion_N) + " N: gran/hooke/history has no cohesion in its Coulomb limit");
  if (m.beta_s != 0)
    cannot("material.beta_s", "= " + dem::format_g(m.beta_s) + " s: gran/hooke/history's dashpot is mass-proportional (m_eff γn), not stiffness-proportional");
  if (m.local_damping != 0) cannot("material.local_damping", "LAMMPS has no local (PFC) damping");
  if (!(m.kn_N_m > 0) || !(m.kt_N_m >= 0)) cannot("material.kn_N_m", "needs kn > 0 and kt >= 0");
  std::vector<std::string> d;
  if (hertz) {
    d.push_back("hertz_mindlin as pair_style granular hertz/material ... tangential mindlin_rescale NULL xt mu damping "
                "tsuji: the restitution written is " + dem::format_g(lammps_restitution_for(dem::HertzMindlinLaw::key(sc.contact, "restitution"))) +
                ", whose LAMMPS polynomial gives the damping sedrock solves for e = " +
                dem::format_g(dem::HertzMindlinLaw::key(sc.contact, "restitution")) + "; the previous contact radius of the "
                "rescaling is stored by LAMMPS, reconstructed from the normal velocity by sedrock (O(dt^2)).");
    d.push_back("the walls: fix wall/gran granular with E written so that LAMMPS's wall modulus E/(2(1-nu)) is sedrock's "
                "grain-wall E*; the tangential stiffness of Debian's wall/gran granular is not Mindlin's 8 G* a "
                "(docs/contact-laws.md), so the walls' tangential springs differ.");
  }
  if (m.alpha_per_s > 0 && m.spin_drag)
    d.push_back("the drag -alpha m v acts on the translation only (fix addforce): Debian's LAMMPS (29 Sep 2021) has no "
                "fix for a drag -alpha I w on the spin proportional to each grain's inertia. For the same job run sedrock with "
                "'material.spin_drag = false'.");
  if (!hertz)
    d.push_back("the Coulomb limit is mu times the whole normal force (spring and dashpot) in LAMMPS, mu times the spring "
                "force in sedrock; the tangential history is projected on the tangent plane in LAMMPS, rotated keeping "
                "its length in sedrock.");
  if (m.alpha_per_s > 0)
    d.push_back("the drag is a force on the half-step velocity in LAMMPS, integrated implicitly (Crank-Nicolson) in "
                "sedrock: they differ by O(alpha dt) = " + dem::format_g(m.alpha_per_s * sc.dt_s) + " relative.");
  return d;
}

/// The grains as a LAMMPS data file (atom_style sphere: id type diameter density x y z).
std::string data_file(const dem::Pack& pack, const dem::Box& box, double density, const std::string& what) {
  double zmax = box.hi[2];
  for (const auto& g : pack.grains) zmax = std::max(zmax, g.z + g.r);
  std::ostringstream o;
  o << "LAMMPS data file written by sedrock-lammps export " << kVersion << " (SI units): " << what << "\n\n";
  o << pack.grains.size() << " atoms\n1 atom types\n\n";
  o << num(box.lo[0]) << ' ' << num(box.hi[0]) << " xlo xhi\n";
  o << num(box.lo[1]) << ' ' << num(box.hi[1]) << " ylo yhi\n";
  // z: the floor up to above the highest grain (the boundary is shrink-wrapped there anyway).
  o << num(box.lo[2]) << ' ' << num(zmax + 0.1 * (zmax - box.lo[2])) << " zlo zhi\n\n";
  o << "Atoms # sphere\n\n";
  const std::int64_t offset = id_offset(pack);
  for (const auto& g : pack.grains) {
    o << g.id + offset << " 1 " << num(2 * g.r) << ' ' << num(density) << ' ' << num(g.x) << ' ' << num(g.y) << ' ' << num(g.z) << '\n';
  }
  return o.str();
}

/// The deck's common head: units, box, the law, gravity, drag, integrator.
std::string deck_head(const dem::SystemConfig& sc, const dem::Pack& pack, const std::string& title,
                      const std::vector<std::string>& differences, const std::string& source) {
  const dem::MaterialSI& m = sc.material;
  double rmax = 0;
  for (const auto& g : pack.grains) rmax = std::max(rmax, g.r);
  const double skin = sc.skin_m > 0 ? sc.skin_m : 0.3 * rmax;
  std::ostringstream o;
  o << "# " << title << "\n# written by sedrock-lammps export " << kVersion << " from " << source << "\n";
  o << "# run in this folder:  lmp -in in.lammps   or   mpirun -np N lmp -in in.lammps\n";
  o << "# then:  sedrock-lammps import --dump final.dump --config <the same config> --out DIR\n";
  o << "# Where this job differs from sedrock's own run:\n";
  for (const auto& d : differences) o << "#  - " << d << "\n";
  const bool px = pack.periodic[0], py = pack.periodic[1];
  o << "units          si\natom_style     sphere\ndimension      3\n";
  o << "boundary       " << (px ? "p" : "f") << ' ' << (py ? "p" : "f") << " m\n";
  o << "newton         off\ncomm_modify    vel yes\n";
  o << "processors     * * 1          # never split z: the pack fills the lower part of the box\n";
  o << "read_data      data.lammps\n";
  o << "neighbor       " << num(skin) << " bin\nneigh_modify   delay 0 every 1 check yes\n";
  o << "variable       kn equal " << num(m.kn_N_m) << "        # N/m\n";
  o << "variable       kt equal " << num(m.kt_N_m) << "        # N/m\n";
  o << "variable       gn equal " << num(m.gamma_n_per_s) << "        # 1/s: F = -m_eff gn v_n\n";
  o << "variable       mu equal " << num(m.friction) << "\n";
  if (is_hertz(sc)) {
    o << "pair_style     granular\npair_coeff     * * "
      << hertz_words(sc, dem::HertzMindlinLaw::youngs(sc.contact), dem::HertzMindlinLaw::poisson(sc.contact), m.friction)
      << "\n";
  } else {
    o << "pair_style     gran/hooke/history ${kn} ${kt} ${gn} 0.0 ${mu} 0\npair_coeff     * *\n";
  }
  o << "timestep       " << num(sc.dt_s) << "\n";
  const double g = sc.gravity_m_s2.norm();
  if (g > 0) {
    const dem::Vec3 u = sc.gravity_m_s2 / g;
    o << "fix            grav all gravity " << num(g) << " vector " << num(u.x()) << ' ' << num(u.y()) << ' ' << num(u.z())
      << "\n";
  }
  o << "fix            integ all nve/sphere\n";
  if (m.alpha_per_s > 0) {
    o << "# the drag -alpha m v on every grain (mass: each atom's own)\n";
    for (const char* c : {"x", "y", "z"})
      o << "variable       drag" << c << " atom -" << num(m.alpha_per_s) << "*mass*v" << c << "\n";
    o << "fix            drag all addforce v_dragx v_dragy v_dragz\n";
  }
  return o.str();
}

/// The wall/gran model words of the job's law with friction `mu`.
std::string wall_law(const dem::SystemConfig& sc, double mu) {
  if (is_hertz(sc)) return "granular " + hertz_wall_words(sc, mu);
  return "hooke/history ${kn} ${kt} ${gn} 0.0 " + num(mu) + " 0";
}

/// A wall/gran line for a plane (axis x, y or z) with its own friction.
std::string wall_fix(const dem::SystemConfig& sc, const std::string& id, const std::string& axis, const std::string& lo,
                     const std::string& hi, double mu) {
  return "fix            " + id + " all wall/gran " + wall_law(sc, mu) + " " + axis + "plane " + lo + ' ' + hi + "\n";
}

/// The stopping measures, as sedrock's (docs/lammps.md, "Stopping"): the mean (or largest)
/// unbalanced force over the grains against the mean (or largest) contact force over the
/// grain-grain contacts, and the grains that touch no other grain.
std::string stop_measures(const std::string& measure) {
  const std::string red = measure == "max" ? "max" : "ave";
  std::ostringstream o;
  o << "compute        fatom all property/atom fx fy fz\n";
  o << "variable       funb atom sqrt(c_fatom[1]^2+c_fatom[2]^2+c_fatom[3]^2)\n";
  o << "compute        funb all reduce " << red << " v_funb\n";
  o << "compute        fpair all pair/local force cutoff radius\n";
  o << "compute        fcon all reduce " << red << " c_fpair\n";
  o << "compute        ncon all contact/atom\n";
  o << "variable       alone atom c_ncon<0.5\n";
  o << "compute        nalone all reduce sum v_alone\n";
  o << "variable       ratio equal c_funb/(c_fcon+1e-300)\n";
  return o.str();
}

/// One line of final.walls, printed by the job. LAMMPS quotes it in '...', so the text holds no '.
std::string record_line(const std::string& text, bool first = false) {
  if (text.find('\'') != std::string::npos) throw std::logic_error("record_line: a quote in '" + text + "'");
  return "print          '" + text + "' " + (first ? "file" : "append") + " final.walls screen no\n";
}

std::string box_toml(const dem::Box& b) {
  return "[" + num(b.lo[0]) + ", " + num(b.hi[0]) + ", " + num(b.lo[1]) + ", " + num(b.hi[1]) + ", " + num(b.lo[2]) + ", " +
         num(b.hi[2]) + "]";
}

std::string periodic_toml(const std::array<bool, 3>& p) {
  return std::string("[") + (p[0] ? "1" : "0") + ", " + (p[1] ? "1" : "0") + ", " + (p[2] ? "1" : "0") + "]";
}

void write_job(const std::string& dir, const std::string& data, const std::string& deck, const LammpsExport& e,
               const std::string& source) {
  std::filesystem::create_directories(dir);
  dem::write_file_atomic(dir + "/data.lammps", data);
  dem::write_file_atomic(dir + "/in.lammps", deck);
  Json j{{"app", "sedrock-lammps export"}, {"version", kVersion}, {"stage", e.stage}, {"config", source},
         {"grains", e.grains}, {"max_steps", e.max_steps}, {"differences", e.differences},
         {"run", "mpirun -np N lmp -in in.lammps"}};
  dem::write_file_atomic(dir + "/export.json", j.dump(2) + "\n");
  std::cerr << "sedrock-lammps export: " << e.stage << " of " << e.grains << " grains written to " << dir
            << "/in.lammps (at most " << e.max_steps << " steps). Where the job differs from sedrock's run:\n";
  for (const auto& d : e.differences) std::cerr << "  - " << d << "\n";
}

}  // namespace

LammpsExport export_sediment_lammps(const SedimentPlan& plan, const std::string& dir) {
  const dem::SedimentSetup& setup = plan.setup;
  if (plan.placement != "random")
    cannot("pack.placement", "= " + plan.placement + ": the drop is sedrock's own insertion; export the random placement");
  LammpsExport e;
  e.stage = "sediment";
  e.differences = check_material(plan.system);
  e.differences.push_back(
      "the stopping rule counts the grain-grain contacts only (sedrock's mean contact force includes the walls' contacts, "
      "and its floating grains are those touching nothing, LAMMPS's those touching no other grain).");
  // The grains placed exactly as sedrock-sediment places them: same seed, same draws.
  dem::Pack placed;
  (void)dem::make_sediment_system(setup, plan.system, placed);
  placed.periodic = {setup.periodic_sides, setup.periodic_sides, false};
  e.grains = long(placed.grains.size());
  const dem::SettleOptions& so = plan.settle;
  e.max_steps = so.max_steps;
  const std::string source = plan.config_file.empty() ? "(defaults)" : plan.config_file;
  std::ostringstream o;
  o << deck_head(plan.system, placed, "sedrock sedimentation (sedrock-sediment's job) as a LAMMPS job", e.differences, source);
  const double mu = plan.system.material.friction;
  const dem::Box& b = setup.box;
  o << "# the walls: the sides (none across a periodic axis) and the floor; no lid\n";
  if (!setup.periodic_sides) {
    o << wall_fix(plan.system, "wallx", "x", num(b.lo[0]), num(b.hi[0]), mu);
    o << wall_fix(plan.system, "wally", "y", num(b.lo[1]), num(b.hi[1]), mu);
  }
  o << wall_fix(plan.system, "floor", "z", num(b.lo[2]), "NULL", mu);
  o << "# settled when the ratio is below " << num(so.criterion) << " (settle.criterion, measure " << plan.measure
    << "), checked every " << so.check_every << " steps,\n# after at least " << so.min_steps
    << " steps, with at most " << num(so.max_floating_fraction) << " of the grains touching no other grain\n";
  o << stop_measures(plan.measure);
  o << "variable       settled equal (step>=" << so.min_steps << ")*(v_ratio<" << num(so.criterion) << ")*(c_nalone<="
    << num(so.max_floating_fraction) << "*atoms)\n";
  o << "fix            stop all halt " << so.check_every << " v_settled > 0.5 error continue\n";
  o << "thermo_style   custom step atoms ke v_ratio c_nalone cpu\nthermo_modify  norm no\n";
  o << "thermo         " << std::max(so.check_every, plan.progress_every > 0 ? plan.progress_every : so.check_every) << "\n";
  o << "run            " << so.max_steps << "\n";
  o << "write_dump     all custom final.dump id x y z radius vx vy vz modify sort id format float %.17g\n";
  o << record_line("# sedrock-lammps: the walls at the end of the LAMMPS job (SI units; read by sedrock-lammps import)", true);
  o << record_line("stage = \"sediment\"");
  o << record_line("exported_by = \"sedrock-lammps export " + std::string(kVersion) + "\"");
  o << record_line("seed = " + std::to_string(setup.seed));
  o << record_line("id_offset = " + std::to_string(id_offset(placed)) + "   # LAMMPS id = sedrock id + id_offset");
  o << record_line("grains = " + std::to_string(e.grains));
  o << record_line("box_m = " + box_toml(b) + "   # side walls x0 x1 y0 y1 (or the period), floor z0; z1 the box top");
  o << record_line("periodic = " + periodic_toml(placed.periodic));
  o << record_line("step = $(step)");
  o << record_line("settled = $(v_settled)");
  o << record_line("unbalanced_force_ratio = $(v_ratio:%.17g)");
  write_job(dir, data_file(placed, b, plan.system.material.density_kg_m3,
                           "sedimentation, " + std::to_string(e.grains) + " grains, seed " + std::to_string(setup.seed)),
            o.str(), e, source);
  return e;
}

LammpsExport export_compact_lammps(const CompactPlan& p, const std::string& pack_path, const std::string& dir) {
  const dem::CompactionPlan& plan = p.plan;
  if (p.method != "wall") cannot("compact.method", "= " + p.method + ": the vertical shift is no DEM run");
  if (p.axes != "z") cannot("compact.axes", "= " + p.axes + ": the job compacts along z with one platen");
  if (plan.h0_rule == dem::H0Rule::Seated)
    cannot("compact.h0_rule", "= seated: the job's platen cannot measure its seating stress on the way down");
  const dem::Pack input = dem::read_pack_csv(pack_path);
  if (input.dimension != 3) throw dem::InputError("'--pack': the LAMMPS job needs a 3D pack");
  if (input.periodic[2]) cannot("--pack", "periodic along z: the compaction axis must have walls");
  LammpsExport e;
  e.stage = "compact";
  e.grains = long(input.grains.size());
  e.differences = check_material(p.system);
  // The platen's start, speed and travel exactly as dem::make_compaction_system and dem::compact.
  const dem::Box& b = input.box;
  const double top = dem::pack_top(input);
  const double h0_top = top - b.lo[2];
  const double h0_half = dem::pack_top_half_density(input, plan.h0_bin_m) - b.lo[2];
  const double h0 = plan.h0_rule == dem::H0Rule::HalfDensity ? h0_half : h0_top;
  const double speed = plan.strain_rate_per_s * h0;  // m/s
  const double travel = top - (b.lo[2] + (1 - plan.target_reduction) * h0);
  if (!(travel > 0)) cannot("compact.reduction", "the platen starts below the target height");
  const long steps = long(std::ceil(travel / (speed * p.system.dt_s) - 1e-9));
  if (steps > plan.max_steps)
    cannot("compact.max_steps", std::to_string(plan.max_steps) + " steps end before the target reduction (" +
                                    std::to_string(steps) + " needed)");
  e.max_steps = steps + plan.relax_steps;
  const std::string source = p.config_file.empty() ? "(defaults)" : p.config_file;
  const dem::MaterialSI& m = p.system.material;
  auto mu_of = [&](double v) { return v >= 0 ? v : m.friction; };
  std::ostringstream o;
  o << deck_head(p.system, input, "sedrock wall compaction (sedrock-compact's job) as a LAMMPS job", e.differences, source);
  o << "# the walls: the sides (none across a periodic axis), the floor, and the platen moving down\n";
  if (!input.periodic[0]) o << wall_fix(p.system, "wallx", "x", num(b.lo[0]), num(b.hi[0]), mu_of(p.friction.sides));
  if (!input.periodic[1]) o << wall_fix(p.system, "wally", "y", num(b.lo[1]), num(b.hi[1]), mu_of(p.friction.sides));
  o << wall_fix(p.system, "floor", "z", num(b.lo[2]), "NULL", mu_of(p.friction.floor));
  o << "# the platen: from the top grain (z = " << num(top) << " m) down at strain rate " << num(plan.strain_rate_per_s)
    << " 1/s of H0 = " << num(h0) << " m (h0_rule " << dem::h0_rule_name(plan.h0_rule) << "),\n# "
    << steps << " steps to the reduction " << num(plan.target_reduction) << ", then " << plan.relax_steps << " at rest\n";
  o << "variable       platen_speed equal " << num(speed) << "\n";
  o << "variable       platen_steps equal " << steps << "\n";
  o << "variable       platen_dz equal -v_platen_speed*dt*((step<v_platen_steps)*step+(step>=v_platen_steps)*v_platen_steps)\n";
  o << "variable       platen_z equal " << num(top) << "+v_platen_dz\n";
  o << "region         platen plane 0 0 " << num(top) << " 0 0 -1 side in move NULL NULL v_platen_dz units box\n";
  o << "fix            platen all wall/gran/region " << wall_law(p.system, mu_of(p.friction.platen)) << " region platen\n";
  o << stop_measures("mean");
  o << "thermo_style   custom step atoms ke v_platen_z v_ratio cpu\nthermo_modify  norm no\n";
  o << "thermo         " << (p.progress_every > 0 ? p.progress_every : 10000) << "\n";
  o << "run            " << steps << "\n";
  if (plan.relax_steps > 0) o << "run            " << plan.relax_steps << "\n";
  o << "write_dump     all custom final.dump id x y z radius vx vy vz modify sort id format float %.17g\n";
  o << record_line("# sedrock-lammps: the walls at the end of the LAMMPS job (SI units; read by sedrock-lammps import)", true);
  o << record_line("stage = \"compact\"");
  o << record_line("exported_by = \"sedrock-lammps export " + std::string(kVersion) + "\"");
  o << record_line("grains = " + std::to_string(e.grains));
  o << record_line("input_pack = \"input_pack.csv\"");
  o << record_line("id_offset = " + std::to_string(id_offset(input)) + "   # LAMMPS id = sedrock id + id_offset");
  o << record_line("box_m = " + box_toml(b) + "   # the box of the input pack");
  o << record_line("periodic = " + periodic_toml(input.periodic));
  o << record_line("h0_m = " + num(h0));
  o << record_line("h0_top_m = " + num(h0_top));
  o << record_line("h0_half_density_m = " + num(h0_half));
  o << record_line("platen_start_m = " + num(top));
  o << record_line("platen_z_m = $(v_platen_z:%.17g)");
  o << record_line("step = $(step)");
  o << record_line("unbalanced_force_ratio = $(v_ratio:%.17g)");
  std::filesystem::create_directories(dir);
  dem::write_pack_csv(dir + "/input_pack.csv", input, "the pack the LAMMPS compaction starts from (" + pack_path + ")");
  write_job(dir, data_file(input, b, m.density_kg_m3, "wall compaction of " + pack_path), o.str(), e, source);
  return e;
}

}  // namespace sedrock::app
