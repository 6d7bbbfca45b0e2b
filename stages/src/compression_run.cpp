// The whole compression test of sedrock-biaxial as one call (shared with sedrock-calibrate).
// sedrock-biaxial: the paper's Sec. IV compression test (Figs. 13-17). A bonded specimen of disks
// (2D, biaxial) or spheres (--dim 3, triaxial) is made as PFC makes it, confined by servoed walls at
// P3, then loaded by the platens at a constant strain rate while the lateral walls keep P3; every
// broken bond is a micro-crack. Outputs in --out: stress_strain.csv, cracks.csv, specimen.csv,
// bonds.csv, initial.vtp / final.vtp (grains and bonds), PNG pictures, summary.json.
//
//   sedrock-biaxial --out DIR [--config configs/paper/fig13-17-biaxial.toml] [--scale S] [--rate 1/s]
//                   [--seed N] [--threads N] [--confining-stress PA] [--max-strain E] [--damping local|viscous]
//                   [--no-break] [--specimen PACK.csv] [--dim 2|3] [--resume] [--force]
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "sedrock/stages/compression_options.hpp"
#include "sedrock/stages/compression_outputs.hpp"
#include "sedrock/stages/compression_run.hpp"
#include "sedrock/analysis/crack_clusters.hpp"
#include "sedrock/analysis/shear_band.hpp"
#include "sedrock/analysis/stress_strain.hpp"
#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;
using app::Json;

namespace {

std::string producer(int nd) { return nd == 2 ? "sedrock-biaxial/2d" : "sedrock-biaxial/3d"; }

// The loading time to a peak near 0.6% over the wave transit time H0/c: refused below 20 (without
// --force), a warning below 100.
double quasi_static_ratio(const app::RunSpec& spec, double t_wave) {
  const double ratio = 0.006 / spec.test.strain_rate_per_s / t_wave;
  if (ratio < 20 && !spec.force)
    throw dem::InputError("'--rate' " + std::to_string(spec.test.strain_rate_per_s) +
                          " 1/s is far too fast: the loading time to a peak near 0.6% is only " + std::to_string(ratio) +
                          " wave transit times H0/c (need >= 20; --force runs anyway)");
  if (ratio < 100)
    std::cerr << "warning: the loading time to a peak is only " << ratio
              << " wave transit times; inertia may raise the peak (halve --rate to check)\n";
  return ratio;
}

// A sampling interval the loading never reaches (issue 21, class 2): at least 20 samples before
// the end strain (the explicit one, or the automatic end's least, 'min_end_strain'). Checked with
// the rate, before the genesis.
void check_sampling(const app::RunSpec& spec) {
  const auto& t = spec.test;
  const double end_strain = t.max_strain > 0 ? t.max_strain : t.min_end_strain;
  const double steps_to_end = end_strain / (t.strain_rate_per_s * spec.system.dt_s);
  if (!(double(t.sample_every) <= steps_to_end / 20))
    throw dem::InputError("'test.sample_every' = " + std::to_string(t.sample_every) + " steps: the loading reaches axial strain " +
                          std::to_string(end_strain) + " in about " + std::to_string(std::lround(steps_to_end)) +
                          " steps, and its curve needs at least 20 samples (at most " +
                          std::to_string(std::max(1L, std::lround(steps_to_end / 20))) + " steps apart)");
}

// The coalescence of the cracks (Fig. 17 text) measured on the cracks themselves: the largest
// cluster of cracks touching through a shared grain, every 0.25% of the bonds broken, beside the
// largest cluster of as many bonds drawn at random from those intact at the start of loading (20
// draws a state); the onset is the first state from which on the record's exceeds every draw.
Json crack_cluster_json(const dem::System& sys, const dem::CompressionTest& test, std::uint64_t seed,
                        const std::string& png) {
  std::vector<analysis::GrainPair> cracks, bonds;
  std::vector<double> strains;
  std::vector<char> cracked(sys.bond_count(), 0);
  for (const auto& c : test.cracks()) {
    cracks.emplace_back(c.grain_a, c.grain_b);
    strains.push_back(c.axial_strain);
    if (c.event.bond >= 0 && std::size_t(c.event.bond) < cracked.size()) cracked[std::size_t(c.event.bond)] = 1;
  }
  for (std::size_t b = 0; b < sys.bond_count(); ++b)
    if (sys.bonds().intact(b) || cracked[b]) bonds.emplace_back(sys.bond_grain_id(int(b), 0), sys.bond_grain_id(int(b), 1));
  const double step = 0.0025;
  const int draws = 20;
  const auto curve = analysis::crack_cluster_curve(cracks, strains, bonds, step, draws, seed);
  Json f = Json::array(), e = Json::array(), big = Json::array(), med = Json::array(), mx = Json::array();
  for (const auto& p : curve) {
    f.push_back(p.broken_fraction);
    e.push_back(p.strain);
    big.push_back(p.largest);
    med.push_back(p.null_median);
    mx.push_back(p.null_max);
  }
  const auto onset = analysis::coalescence_onset(curve);
  if (!png.empty() && !curve.empty()) app::plot_crack_clusters(png, curve, onset);
  return Json{{"touching", "two broken bonds of one grain"},
              {"step", step},
              {"null_draws", draws},
              {"null_seed", seed},
              {"broken_fraction", f},
              {"strain", e},
              {"largest", big},
              {"null_median", med},
              {"null_max", mx},
              {"onset_broken_fraction", onset ? Json(curve[*onset].broken_fraction) : Json(nullptr)},
              {"onset_strain", onset ? Json(curve[*onset].strain) : Json(nullptr)},
              {"onset_rule", "the first state from which on the largest cluster exceeds the largest of every random draw"}};
}

// σ̄ = σ1/max σ1 at the paper's ten strains (issue 19's Fig. 15 points): {"strain": [...],
// "sigma_bar": [...]}, null past the record's end.
Json sigma_bar_json(const std::vector<double>& e1, const std::vector<double>& s1) {
  Json strain = Json::array(), bar = Json::array();
  const std::vector<double> v = analysis::sigma_bar_at_paper_strains(e1, s1);
  for (std::size_t k = 0; k < v.size(); ++k) {
    strain.push_back(analysis::kPaperStrains[k]);
    bar.push_back(std::isnan(v[k]) ? Json(nullptr) : Json(v[k]));
  }
  return Json{{"strain", strain}, {"sigma_bar", bar}};
}

}  // namespace

namespace sedrock::app {

namespace {

using app::RunSpec;

/// Every check of the run's plan that needs no file, before the output folder is taken (issue 21,
/// class 3): the quasi-static and sampling checks, the test's plan, the genesis's and the bonds'.
void check_plan(const RunSpec& spec) {
  if (!spec.resume) {
    const double h = spec.specimen.size_m[std::size_t(spec.dimension - 1)];
    quasi_static_ratio(spec, app::wave_transit_time_s(spec, h, spec.dimension == 2 ? 0.16 : 0.40));
    check_sampling(spec);
  }
  // Every stage's own checks before the output folder is taken (issue 21, class 3): the test's
  // plan, and the genesis's and the bonds' where this run makes them.
  dem::check_compression_plan(spec.test);
  if (spec.redraw_strengths && spec.genesis_path.empty() && !spec.resume)
    throw dem::InputError("'bonds.redraw' draws a saved specimen's strengths again: it needs '--genesis'");
  if (!spec.resume && spec.genesis_path.empty()) {
    if (spec.specimen_path.empty()) dem::check_specimen_plan(spec.specimen, spec.system);
    else dem::System::validate_config(spec.system);
    dem::check_bond_plan(spec.bonding_gap_m, spec.strengths);
  }
}

/// A specimen the user gave (--genesis or --specimen), read and checked before the output folder
/// is taken (issue 21, class 3): a bad file leaves nothing written. --genesis also fills `genesis`
/// from the genesis.json beside it.
std::optional<dem::System> read_given_specimen(const RunSpec& spec, Json& genesis) {
  std::optional<dem::System> given;
  if (!spec.resume && !spec.genesis_path.empty()) {
    // The bonded specimen of an earlier run, its genesis.json beside it: the same grains, bonds
    // and strengths, tested under this run's settings.
    const std::string gj = (std::filesystem::path(spec.genesis_path).parent_path() / "genesis.json").string();
    std::ifstream g(gj);
    if (!g) throw dem::InputError("'--genesis': no genesis.json beside '" + spec.genesis_path + "'");
    try {
      genesis = Json::parse(g);
    } catch (const std::exception& e) {
      throw dem::InputError("'--genesis': '" + gj + "' is not valid JSON: " + e.what());
    }
    for (const char* key : {"n_grains", "n_bonds", "bonds_per_grain", "porosity"})
      if (!genesis.contains(key)) throw dem::InputError("'--genesis': '" + gj + "' has no '" + key + "'");
    given.emplace(dem::System::load_checkpoint(spec.genesis_path, producer(spec.dimension) + "-genesis"));
    genesis["from"] = spec.genesis_path;
  } else if (!spec.resume && !spec.specimen_path.empty()) {
    const dem::Pack pack = dem::read_pack_csv(spec.specimen_path);
    if (pack.dimension != spec.dimension)
      throw dem::InputError("'--specimen': a " + std::to_string(pack.dimension) + "D pack for a " + std::to_string(spec.dimension) +
                            "D test");
    given.emplace(dem::specimen_from_pack(pack, spec.system, spec.max_specimen_overlap));
  }
  return given;
}

/// The checkpoint of an interrupted run in --out, and its genesis.json into `genesis`.
dem::System resumed_system(const RunSpec& spec, const std::string& ckpt, Json& genesis) {
  const int nd = spec.dimension;
  if (!std::filesystem::exists(ckpt)) throw dem::InputError("'--resume': no checkpoint.bin in '" + spec.out + "'");
  std::ifstream g(spec.out + "/genesis.json");
  if (!g) throw dem::InputError("'--resume': no genesis.json in '" + spec.out + "'");
  genesis = Json::parse(g);
  dem::System s = dem::System::load_checkpoint(ckpt, producer(nd));
  std::cerr << "resuming from " << ckpt << " at step " << s.step_count() << "\n";
  return s;
}

/// Test settings on a bonded specimen: friction, damping, breakable bonds, threads, producer.
void prepare_for_test(const RunSpec& spec, dem::System& s) {
  const int nd = spec.dimension;
  s.set_bonds_unbreakable(spec.no_break);
  s.set_grain_friction(spec.system.material.friction);
  // Frictionless lateral walls (PFC); the platens (the walls of the loading axis) at
  // 'test.platen_friction', 0 by default.
  for (int w = 0; w < s.wall_count(); ++w)
    s.set_wall_friction(w, w / 2 == nd - 1 ? spec.platen_friction : 0.0);
  if (spec.damping == app::DampingMode::Local) s.set_damping(spec.local_damping, 0.0);
  else s.set_damping(0.0, spec.alpha_bar / s.scales().time_s());
  s.set_threads(spec.system.threads);
  s.set_producer(producer(nd));
}

/// The bonded specimen of an earlier run (--genesis), prepared for this run's test, its strengths
/// drawn again if asked; genesis.json written into --out.
dem::System tested_genesis(const RunSpec& spec, dem::System s, Json& genesis) {
  prepare_for_test(spec, s);
  if (spec.redraw_strengths) {
    // The genesis's own draw (install_bonds below) with this run's [bonds]: the same seed and
    // distribution give the same strengths again.
    const long redraws = dem::redraw_bond_strengths(s, spec.strengths, spec.seed + 7919);
    genesis["strengths_redrawn"] = {{"seed", spec.seed + 7919}, {"strength_redraws", redraws}};
    std::cerr << "bond strengths drawn again from [bonds] (seed " << spec.seed << ")\n";
  }
  std::ostringstream o;
  o << genesis.dump(2) << "\n";
  dem::write_file_atomic(spec.out + "/genesis.json", o.str());
  std::cerr << "specimen from " << spec.genesis_path << ": " << s.size() << " grains, " << s.bond_count()
            << " bonds\n";
  return s;
}

/// A new specimen (made, or the --specimen pack), bonded; genesis.bin (before any test setting)
/// and genesis.json written into --out.
dem::System new_specimen(const RunSpec& spec, std::optional<dem::System>& given, const dem::RunHooks& hooks, Json& genesis) {
  const int nd = spec.dimension;
  dem::SpecimenReport rep;
  dem::System s = [&]() {
    if (given) return std::move(*given);
    dem::RunHooks h = hooks;
    h.progress = [](const dem::Progress& p) {
      app::print_progress("specimen", p.step, "mean wall stress (Pa)", p.figure, p.target, p.elapsed_s, p.eta_s);
    };
    return dem::make_specimen(spec.specimen, spec.system, rep, h);
  }();
  const dem::Box box = app::box_from_walls(s);
  double solid = 0, bulk = 1;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = s.radius_m(int(i));
    solid += nd == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
  }
  for (int a = 0; a < nd; ++a) bulk *= box.extent(a);
  dem::BondReport br;
  br = dem::install_bonds(s, spec.bonding_gap_m, spec.strengths, spec.seed + 7919);
  // The bonded specimen before any test setting, for later tests on the same specimen (--genesis).
  s.set_producer(producer(nd) + "-genesis");
  s.save_checkpoint(spec.out + "/genesis.bin");
  prepare_for_test(spec, s);
  genesis = Json{{"n_grains", s.size()},
                 {"n_bonds", br.bonds},
                 {"bonds_per_grain", br.bonds_per_grain},
                 {"bonded_in_contact", br.bonded_in_contact},
                 {"bonded_across_gap", br.bonded_across_gap},
                 {"strength_redraws", br.strength_redraws},
                 {"porosity", 1 - solid / bulk},
                 {"specimen_steps", rep.steps},
                 {"radius_factor", rep.radius_factor},
                 {"seating_stress_pa", rep.seating_stress_pa},
                 {"seating_reached", rep.seating_reached},
                 {"jam_cycles", rep.jam_cycles},
                 {"reseat_cycles", rep.reseat_cycles},
                 {"floaters_after_growth", rep.floaters_after_growth},
                 {"floaters_initial", rep.floaters_initial},
                 {"floaters_final", rep.floaters_final},
                 {"floater_rounds", rep.floater_rounds},
                 {"box_m", {box.lo[0], box.hi[0], box.lo[1], box.hi[1], box.lo[2], box.hi[2]}}};
  std::ostringstream g;
  g << genesis.dump(2) << "\n";
  dem::write_file_atomic(spec.out + "/genesis.json", g.str());
  std::cerr << "specimen: " << s.size() << " grains, " << br.bonds << " bonds (" << br.bonds_per_grain
            << " per grain), porosity " << 1 - solid / bulk << "\n";
  return s;
}

}  // namespace

namespace {

/// What the loading gave: the curves, E, ν and the peak, and the post-peak cracks' band.
struct LoadingResults {
  /// Per sample: axial strain, lateral strain, q (Pa), σ1 (Pa), broken bonds.
  std::array<std::vector<double>, 5> series;
  analysis::CompressionMetrics m;
  double nb = 0;        ///< bonds at the start of loading
  double eps_peak = 0;  ///< axial strain at the peak
  long after_95 = 0;    ///< breaks at or after 0.95 of the peak strain
  std::vector<double> cx, cy;  ///< post-peak crack points: x and the loading axis (m)
  analysis::ShearBand band;
  Json axis = nullptr, cloud_axis = nullptr;
};

/// The test's measures from its samples and cracks; `start` is the specimen at the start of loading.
LoadingResults measure_loading(const RunSpec& spec, const dem::CompressionTest& test, const dem::Pack& start) {
  const int nd = spec.dimension;
  const auto& S = test.samples();
  LoadingResults r;
  auto& [e1, el, q, s1, br] = r.series;
  for (const auto& s : S) {
    e1.push_back(s.axial_strain);
    el.push_back(s.lateral_strain);
    q.push_back(s.q_pa);
    s1.push_back(s.sigma1_pa);
    br.push_back(double(s.broken));
  }
  r.m = analysis::compression_metrics(e1, el, q, s1, test.peak_index());
  if (!r.m.peak_found) std::cerr << "warning: no peak (q never fell 5% below its maximum); E and the peak use the largest q\n";
  if (spec.max_strain_given && !r.m.peak_found) std::cerr << "warning: --max-strain ended the test before the peak\n";
  r.nb = double(test.bonds_at_loading_start());
  const double eps_peak = r.eps_peak = r.m.strain_at_peak;
  // Principal axis of the post-peak cracks (the shear band's inclination from the load axis).
  auto& cx = r.cx;
  auto& cy = r.cy;
  for (const auto& c : test.cracks())
    if (c.axial_strain > eps_peak) {
      cx.push_back(c.event.point_m.x());
      cy.push_back(c.event.point_m[nd - 1]);
    }
  for (const auto& c : test.cracks()) r.after_95 += c.axial_strain >= 0.95 * eps_peak;
  const dem::Box b0 = start.box;
  // The band's inclination: the strip, 5 mean grain diameters wide, with the largest excess of
  // post-peak cracks over a uniform cloud (analysis/shear_band.hpp), in the specimen's box at the
  // start of loading (its x and loading axes).
  const double dmean = spec.specimen.r_min_m + spec.specimen.r_max_m;
  const analysis::Rect band_box{b0.lo[0], b0.hi[0], b0.lo[std::size_t(nd - 1)], b0.hi[std::size_t(nd - 1)]};
  r.band =
      cx.size() >= 3 ? analysis::find_shear_band(cx, cy, band_box, 5 * dmean) : analysis::ShearBand{};
  r.axis = cx.size() >= 3 ? Json(r.band.angle_from_load_deg) : Json(nullptr);
  r.cloud_axis = cx.size() >= 3 ? Json(analysis::principal_axis_angle_deg(cx, cy)) : Json(nullptr);
  return r;
}

/// The packs, tables, snapshot and pictures of the loaded specimen.
void write_loading_files(const RunSpec& spec, dem::System& sys, const dem::CompressionTest& test, const LoadingResults& r,
                         const dem::Pack& start) {
  const int nd = spec.dimension;
  const double eps_peak = r.eps_peak;
  const auto& S = test.samples();
  const dem::Box b0 = start.box;
  const dem::Box b1 = app::box_from_walls(sys);
  const dem::Pack end = sys.to_pack(b1);
  dem::write_pack_csv(spec.out + "/final.csv", end, "sedrock-biaxial specimen at the end of loading");
  app::write_stress_strain_csv(spec.out + "/stress_strain.csv", S);
  app::write_cracks(spec.out + "/cracks.csv", test, b0, nd);
  app::write_bonds_csv(spec.out + "/bonds.csv", sys);
  app::write_snapshot(spec.out + "/final.vtp", sys, b1);
  if (nd == 2) {
    app::plot_stress_strain(spec.out + "/stress_strain.png", test, r.m.peak_found ? eps_peak : -1);
    const double paper[4] = {0.00407, 0.00557, 0.00614, 0.00714};
    for (double e : paper)
      if (e <= S.back().axial_strain) {
        std::ostringstream n, t;
        n << spec.out << "/cracks_" << e * 100 << "pct.png";
        t << "Cracks at axial strain " << e * 100 << "% (Fig. 17)";
        app::plot_crack_map(n.str(), test, b0, e, t.str());
      }
    const double frac[4] = {0.663, 0.907, 1.0, 1.163};
    for (double f : frac)
      if (f * eps_peak <= S.back().axial_strain) {
        std::ostringstream n, t;
        n << spec.out << "/cracks_peak" << f << ".png";
        t << "Cracks at " << f << " x strain at peak (" << f * eps_peak * 100 << "%)";
        app::plot_crack_map(n.str(), test, b0, f * eps_peak, t.str());
      }
    app::plot_shear_band(spec.out + "/shear_band.png", start, end, b0, b1, test, eps_peak);
  } else {
    app::plot_stress_strain(spec.out + "/stress_strain.png", test, r.m.peak_found ? eps_peak : -1);
  }
}

/// The run's summary.json (keys: docs/file-formats.md).
Json loading_summary(const RunSpec& spec, const dem::System& sys, const dem::CompressionTest& test, const LoadingResults& r,
                     const Json& genesis, double porosity, double ratio, double t_wave, double seconds) {
  const int nd = spec.dimension;
  const double rho = spec.system.material.density_kg_m3;
  const double dbar = spec.specimen.r_min_m + spec.specimen.r_max_m;
  const double inertial = spec.test.strain_rate_per_s * dbar * std::sqrt(rho / spec.test.confining_stress_pa);
  const auto& S = test.samples();
  const auto& [e1, el, q, s1, br] = r.series;
  const double nb = r.nb, eps_peak = r.eps_peak;
  const auto& cx = r.cx;
  const long peak_broken = S[std::size_t(r.m.peak_index)].broken;
  return Json{
      {"app", "sedrock-biaxial"},
      {"dimension", nd},
      {"n_grains", genesis.at("n_grains")},
      {"n_bonds", genesis.at("n_bonds")},
      {"bonds_per_grain", genesis.at("bonds_per_grain")},
      {nd == 2 ? "porosity_2d" : "porosity_3d", porosity},
      {"n_bonds_at_loading", test.bonds_at_loading_start()},
      {"bonds_broken_confining", test.bonds_broken_confining()},
      {"bonds_cemented_after_confining", test.bonds_cemented_after_confining()},
      {"confining_stress_pa", spec.test.confining_stress_pa},
      {"confining_stress_max_deviation", test.confining_max_deviation()},
      {"youngs_modulus_pa", r.m.youngs_modulus_pa},
      {"youngs_fit_r2", r.m.youngs_r2},
      {"poisson_ratio", r.m.poisson_ratio},
      {"peak_found", r.m.peak_found},
      {"peak_stress_pa", r.m.peak_sigma1_pa},
      {"peak_deviator_pa", r.m.peak_deviator_pa},
      {"strain_at_peak", eps_peak},
      {"broken_bonds_at_peak", peak_broken},
      {"broken_fraction_at_peak", nb > 0 ? double(peak_broken) / nb : 0.0},
      {"broken_fraction_final", nb > 0 ? double(S.back().broken) / nb : 0.0},
      {"strain_at_2.5pct_broken", analysis::strain_at_broken_fraction(e1, br, nb, 0.025)},
      {"broken_fraction_at_0.714pct", analysis::broken_fraction_at(e1, br, nb, 0.00714)},
      {"broken_fraction_at_1.16_peak", analysis::broken_fraction_at(e1, br, nb, 1.16 * eps_peak)},
      {"sigma_bar_at_paper_strains", sigma_bar_json(e1, s1)},
      {"crack_clusters", crack_cluster_json(sys, test, spec.seed + 104729, spec.out + "/crack_clusters.png")},
      {"breaks_at_or_after_0.95_peak_fraction", test.cracks().empty() ? 0.0 : double(r.after_95) / double(test.cracks().size())},
      {"postpeak_crack_axis_from_load_deg", r.axis},
      {"postpeak_band_cracks", cx.size() >= 3 ? Json(r.band.points_in_band) : Json(nullptr)},
      {"postpeak_band_cracks_if_uniform", cx.size() >= 3 ? Json(r.band.expected_uniform) : Json(nullptr)},
      {"postpeak_crack_cloud_principal_axis_deg", r.cloud_axis},
      {"final_axial_strain", S.back().axial_strain},
      {"strain_rate_per_s", spec.test.strain_rate_per_s},
      {"inertial_number", inertial},
      {"loading_to_wave_time_ratio", ratio},
      {"wave_transit_time_s", t_wave},
      {"damping", spec.damping == app::DampingMode::Local ? "local" : "viscous"},
      {"steps", sys.step_count()},
      {"threads", spec.system.threads},
      {"wall_seconds", seconds},
      {"seed", spec.seed},
      {"specimen", genesis},
      {"config", app::run_spec_json(spec)}};
}

}  // namespace

Json run_compression(const RunSpec& spec) {
  app::Stopwatch clock;
  check_plan(spec);
  const int nd = spec.dimension;
  Json genesis;
  std::optional<dem::System> given = read_given_specimen(spec, genesis);
  app::make_output_dir(spec.out, spec.resume);
  const std::string ckpt = spec.out + "/checkpoint.bin";
  dem::RunHooks hooks;
  hooks.progress_every = spec.progress_every;
  dem::System sys = spec.resume                  ? resumed_system(spec, ckpt, genesis)
                    : !spec.genesis_path.empty() ? tested_genesis(spec, std::move(*given), genesis)
                                                 : new_specimen(spec, given, hooks, genesis);
  const double porosity = genesis.at("porosity").get<double>();

  // ---- quasi-static check: loading time to a peak near 0.6% against the wave transit time ----
  // (checked before any work on the nominal specimen, then again on the one that was made)
  const dem::Box box_now = app::box_from_walls(sys);
  const double t_wave = app::wave_transit_time_s(spec, box_now.extent(nd - 1), porosity);
  const double ratio = quasi_static_ratio(spec, t_wave);
  // ---- the test ----
  dem::CompressionTest test(sys, spec.test);
  if (spec.resume) test.restore_state();
  hooks.periodic_every = spec.checkpoint_every;
  hooks.periodic_every_wall_s = spec.checkpoint_every_wall_s;
  hooks.periodic = [&](dem::System& s) { s.save_checkpoint(ckpt); };
  if (test.phase() == dem::TestPhase::Confining) {
    dem::RunHooks h = hooks;
    h.progress = [](const dem::Progress& p) {
      app::print_progress("confine", p.step, "max |sigma - P3|/P3", p.figure, p.target, p.elapsed_s, p.eta_s);
    };
    if (!test.confine(h))
      std::cerr << "warning: the walls did not settle within 'confine_tolerance' of P3; loading anyway\n";
    const dem::Box b0 = app::box_from_walls(sys);
    dem::Pack start = sys.to_pack(b0);
    start.seed = std::int64_t(spec.seed);
    dem::write_pack_csv(spec.out + "/specimen.csv", start, "sedrock-biaxial specimen at the start of loading");
    app::write_snapshot(spec.out + "/initial.vtp", sys, b0);
    if (nd == 2) app::plot_specimen(spec.out + "/specimen.png", sys, b0);
    test.store_state();
    sys.save_checkpoint(ckpt);
  }
  {
    dem::RunHooks h = hooks;
    h.progress = [](const dem::Progress& p) {
      app::print_progress("load", p.step, "axial strain", p.figure, p.target, p.elapsed_s, p.eta_s);
    };
    test.load(h);
  }
  sys.save_checkpoint(ckpt);


  const dem::Pack start = dem::read_pack_csv(spec.out + "/specimen.csv");
  const LoadingResults r = measure_loading(spec, test, start);
  write_loading_files(spec, sys, test, r, start);
  const Json summary = loading_summary(spec, sys, test, r, genesis, porosity, ratio, t_wave, clock.seconds());
  app::write_summary(spec.out, summary);
  std::cerr << "biaxial: E " << r.m.youngs_modulus_pa << " Pa, nu " << r.m.poisson_ratio << ", peak sigma1 " << r.m.peak_sigma1_pa
            << " Pa at strain " << r.eps_peak << ", broken at peak " << summary.at("broken_bonds_at_peak").get<long>() << " of " << r.nb
            << ", final " << test.samples().back().broken << "\n";
  return summary;
}

}  // namespace sedrock::app
