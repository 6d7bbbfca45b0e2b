// sedrock-cracks: micro-crack fractal dimension and damage of a compression test (Sec. IV,
// Figs. 17-22, Eq. 17-20). Reads the crack record (cracks.csv) and optionally the loading curve
// (stress_strain.csv); for each state (the cracks up to an axial strain) counts the boxes the
// cracks meet over a geometric series of box sizes, fits D, and reports DP = nf/n, D(ε), D(σ̄)
// and the paper's quadratic fits. Method and choices: docs/cracks.md.
//
//   sedrock-cracks --cracks FILE [--config FILE] [--stress-strain FILE] [--bonds N] [--out DIR]
//                  [--strains LIST | --all] [--box-min M] [--box-max M] [--box-factor F]
//                  [--offsets M] [--offset-stat min|mean] [--count segments|centres] [--keep-saturated]
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_options.hpp"
#include "config.hpp"
#include "crack_analysis.hpp"
#include "figures.hpp"
#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "summary.hpp"

using namespace sedrock;
using app::Json;
using cracks::StateResult;

namespace {

std::string g(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

Json opt_json(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

std::string opt_csv(const std::optional<double>& v) { return v ? g(*v, 10) : ""; }

std::string mm(double m) { return g(1e3 * m, 4); }

std::vector<double> parse_strains(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    const auto a = tok.find_first_not_of(" \t"), b = tok.find_last_not_of(" \t");
    const std::string t = a == std::string::npos ? "" : tok.substr(a, b - a + 1);
    const double v = app::parse_number(t, "--strains");
    if (v < 0) throw dem::InputError("'--strains': " + t + " is negative (strains are fractions, compression positive)");
    out.push_back(v);
  }
  if (out.empty()) throw dem::InputError("'--strains' needs a comma-separated list of axial strains (fractions)");
  return out;
}

int body(int argc, char** argv) {
  CLI::App cli{"sedrock-cracks: fractal dimension and damage of a micro-crack record (Sec. IV, Eq. 17-20)"};
  std::string cracks_path, ss_path, out = "out/cracks", strains_cli, count_cli = "segments", stat_cli = "min";
  long bonds_cli = 0;
  double box_min = 0, box_max = 0, box_factor = 2;
  int offsets = 4;
  bool all = false, keep_saturated = false;
  cli.add_option("--cracks", cracks_path, "crack record (cracks.csv)")->required();
  cli.add_option("--stress-strain", ss_path, "loading curve (stress_strain.csv): stress axis, peak, σ̄ fits");
  cli.add_option("--bonds", bonds_cli, "bonds at the start of loading (overrides '# n_bonds')");
  cli.add_option("--out", out, "output folder");
  cli.add_option("--strains", strains_cli, "states as axial strains (fractions), comma-separated");
  cli.add_flag("--all", all, "one state: the whole record");
  cli.add_option("--box-min", box_min, "smallest box (m); default the mean crack length");
  cli.add_option("--box-max", box_max, "largest box (m); default the specimen's smallest extent / 8");
  cli.add_option("--box-factor", box_factor, "ratio of neighbouring box sizes (> 1)");
  cli.add_option("--offsets", offsets, "grid offsets per axis (m x m grids in 2D, m^3 in 3D)");
  cli.add_option("--offset-stat", stat_cli, "min (default) or mean of N over the offsets");
  cli.add_option("--count", count_cli, "segments (default: boxes the cracks meet) or centres (boxes holding a centre)");
  cli.add_flag("--keep-saturated", keep_saturated, "also fit sizes at which more than half of the boxes are occupied");
  std::string config_path;
  cli.add_option("--config", config_path, "TOML config: the options above as keys (docs/config-reference.md); the command line wins")
      ->check(CLI::ExistingFile);
  if (const auto rc = app::parse_command_line(cli, argc, argv)) {
    return *rc;
  }
  bool have_box_min = cli.count("--box-min") > 0, have_box_max = cli.count("--box-max") > 0;
  if (!config_path.empty()) {
    // Keys of the same meaning as the options; an option given on the command line wins. Every
    // key is read (and checked) whether or not its option overrides it (given_or evaluates both).
    app::Config c = app::Config::load(config_path);
    ss_path = app::given_or(cli, "--stress-strain", ss_path, c.string("stress_strain", ss_path));
    out = app::given_or(cli, "--out", out, c.string("out", out));
    if (c.has("strains")) {
      std::ostringstream o;
      o.precision(17);
      for (double e : c.numbers("strains", {})) o << (o.tellp() > 0 ? "," : "") << e;
      if (o.str().empty()) throw dem::InputError(c.source() + ": config key 'strains' is an empty list");
      strains_cli = app::given_or(cli, "--strains", strains_cli, o.str());
    }
    all = app::given_or(cli, "--all", all, c.boolean("all", all));
    if (c.has("box_min_m")) {
      box_min = app::given_or(cli, "--box-min", box_min, c.number("box_min_m", 0));
      have_box_min = true;
    }
    if (c.has("box_max_m")) {
      box_max = app::given_or(cli, "--box-max", box_max, c.number("box_max_m", 0));
      have_box_max = true;
    }
    box_factor = app::given_or(cli, "--box-factor", box_factor, c.number("box_factor", box_factor));
    offsets = app::given_or(cli, "--offsets", offsets, int(c.integer("offsets", offsets)));
    stat_cli = app::given_or(cli, "--offset-stat", stat_cli, c.string("offset_stat", stat_cli));
    count_cli = app::given_or(cli, "--count", count_cli, c.string("count", count_cli));
    keep_saturated = app::given_or(cli, "--keep-saturated", keep_saturated, c.boolean("keep_saturated", keep_saturated));
    c.reject_unknown();
  }
  app::Stopwatch clock;
  cracks::BoxOptions bo;
  if (count_cli == "segments") bo.count = cracks::CountMode::Segments;
  else if (count_cli == "centres" || count_cli == "centers") bo.count = cracks::CountMode::Centres;
  else throw dem::InputError("'--count' must be segments or centres, not '" + count_cli + "'");
  if (stat_cli == "min") bo.statistic = voxel::OffsetStatistic::Minimum;
  else if (stat_cli == "mean") bo.statistic = voxel::OffsetStatistic::Mean;
  else throw dem::InputError("'--offset-stat' must be min or mean, not '" + stat_cli + "'");
  if (have_box_min) bo.box_min_m = box_min;
  if (have_box_max) bo.box_max_m = box_max;
  bo.factor = box_factor;
  bo.offsets = offsets;
  bo.keep_saturated = keep_saturated;
  if (cli.count("--bonds") && bonds_cli <= 0) throw dem::InputError("'--bonds' must be a positive whole number");
  if (cli.count("--strains") && strains_cli.find_first_not_of(" \t,") == std::string::npos)
    throw dem::InputError("'--strains' is empty: give a comma-separated list of axial strains (fractions)");
  if (all && !strains_cli.empty()) throw dem::InputError("'--all' and '--strains' exclude each other");

  // Inputs.
  const dem::CrackRecord rec = dem::read_cracks_csv(cracks_path);
  if (rec.cracks.empty()) throw dem::InputError("'--cracks' " + cracks_path + ": the record holds no cracks");
  const std::vector<long> row_lines = cracks::data_row_lines(cracks_path);
  for (std::size_t k = 0; k < rec.cracks.size(); ++k)
    if (!(rec.cracks[k].axial_strain >= 0))
      throw dem::InputError("'--cracks' " + cracks_path + (k < row_lines.size() ? " line " + std::to_string(row_lines[k]) : "") +
                            ": crack " + std::to_string(rec.cracks[k].id) + " has axial_strain " + g(rec.cracks[k].axial_strain) +
                            ", before the loading began (strains are fractions from the start of loading, compression positive)");
  const cracks::Specimen sp = cracks::specimen_of(rec, row_lines, cracks_path);
  const std::vector<double> series = cracks::box_series(sp, rec, bo);
  std::optional<cracks::LoadCurve> curve;
  if (!ss_path.empty()) curve = cracks::load_curve_of(dem::read_stress_strain_csv(ss_path), ss_path);
  long bonds = rec.n_bonds;
  std::string bonds_source = rec.n_bonds >= 0 ? "# n_bonds" : "none";
  if (cli.count("--bonds")) {
    if (rec.n_bonds >= 0 && rec.n_bonds != bonds_cli)
      std::cerr << "warning: '--bonds' " << bonds_cli << " overrides the record's '# n_bonds " << rec.n_bonds << "'\n";
    bonds = bonds_cli;
    bonds_source = "--bonds";
  }
  if (bonds >= 0 && bonds < static_cast<long>(rec.cracks.size()))
    throw dem::InputError(std::string(bonds_source == "--bonds" ? "'--bonds' " : "'# n_bonds' ") + std::to_string(bonds) +
                          " is smaller than the record's " + std::to_string(rec.cracks.size()) + " broken bonds");
  if (bonds <= 0) std::cerr << "warning: no bond count ('# n_bonds' in the record or '--bonds'): DP is not computed\n";
  double last_crack = 0;
  for (const auto& c : rec.cracks) last_crack = std::max(last_crack, c.axial_strain);
  const double end_strain = curve ? std::max(curve->end_strain, last_crack) : last_crack;

  // States.
  std::vector<cracks::StrainState> states;
  if (all) {
    states.push_back({end_strain, "all", -1});
  } else if (!strains_cli.empty()) {
    for (double e : parse_strains(strains_cli)) {
      if (e > end_strain * (1 + 1e-9))
        throw dem::InputError("'--strains': " + g(e) + " lies beyond the record, which ends at axial strain " +
                              g(end_strain) + (curve ? " (stress_strain.csv)" : " (its last crack)"));
      states.push_back({e, "user", -1});
    }
  } else {
    for (int i = 0; i < 10; ++i) {
      if (cracks::kPaperStrains[std::size_t(i)] <= end_strain * (1 + 1e-9))
        states.push_back({cracks::kPaperStrains[std::size_t(i)], "paper", i});
      else
        std::cerr << "warning: the paper's strain " << cracks::kPaperStrains[std::size_t(i)]
                  << " lies beyond the record (it ends at " << g(end_strain) << "); skipped\n";
    }
    if (curve) {
      for (int i = 0; i < 10; ++i) {
        const double e = cracks::kPaperStrains[std::size_t(i)] / cracks::kPaperPeakStrain * curve->peak_strain;
        if (e <= end_strain * (1 + 1e-9)) states.push_back({e, "peak", i});
        else
          std::cerr << "warning: " << g(cracks::kPaperStrains[std::size_t(i)] / cracks::kPaperPeakStrain, 4)
                    << " of the peak strain (" << g(e) << ") lies beyond the record; skipped\n";
      }
    }
    if (states.empty())
      throw dem::InputError("no default state lies within the record (it ends at axial strain " + g(end_strain) +
                            "); use '--strains' or '--all'");
  }

  std::vector<StateResult> results;
  for (const auto& st : states) results.push_back(cracks::analyse_state(rec, sp, series, bo, st, bonds, curve));
  const auto fits = cracks::fit_equations(results, curve);
  int spearman_states = 0;
  const auto rho = cracks::spearman_d_strain(results, 20, &spearman_states);
  const auto cross = cracks::d_crosses_one(results);
  std::optional<cracks::BondCheck> check;
  if (curve && !curve->broken_bonds.empty()) check = cracks::check_broken_bonds(rec, *curve);

  // Outputs.
  app::make_output_dir(out);
  {
    std::ostringstream t;
    t << "# sedrock-cracks table: one state a row; N_at_<a>mm = boxes met at box size a (all sizes of the series;"
         " D fitted over the unsaturated ones, see summary.json)\n";
    t << "state,set,strain,stress_pa,sigma_bar,broken_bonds,DP,D,D_error,r2,n_fitted,fit_a_max_m,fit_a_min_m";
    for (double a : series) t << ",N_at_" << mm(a) << "mm";
    t << "\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      double amax = 0, amin = 0;
      int nf = 0;
      for (std::size_t k = 0; k < r.fitted.size(); ++k)
        if (r.fitted[k]) {
          if (nf++ == 0) amax = series[k];
          amin = series[k];
        }
      t << i << ',' << r.state.set << ',' << g(r.state.strain, 10) << ',' << opt_csv(r.stress_pa) << ','
        << opt_csv(r.sigma_bar) << ',' << r.broken_bonds << ',' << opt_csv(r.dp) << ','
        << (r.fit ? g(r.fit->dimension, 10) : "") << ',' << (r.fit ? g(r.fit->dimension_stderr, 10) : "") << ','
        << (r.fit ? g(r.fit->r_squared, 10) : "") << ',' << nf << ',' << (nf ? g(amax, 10) : "") << ','
        << (nf ? g(amin, 10) : "");
      for (std::size_t k = 0; k < series.size(); ++k) t << ',' << (k < r.counts.size() ? g(r.counts[k].count, 10) : "");
      t << "\n";
    }
    dem::write_file_atomic(out + "/table.csv", t.str());
  }
  auto local_slopes = [&](const StateResult& r) {
    Json s = Json::array();
    for (std::size_t k = 0; k + 1 < r.counts.size(); ++k) {
      const double n0 = r.counts[k].count, n1 = r.counts[k + 1].count;
      if (n0 > 0 && n1 > 0) s.push_back(std::log(n1 / n0) / std::log(series[k] / series[k + 1]));
      else s.push_back(nullptr);
    }
    return s;
  };
  {
    std::ostringstream t;
    t << "# local slopes ln(N(a_k+1)/N(a_k)) / ln(a_k/a_k+1) between neighbouring box sizes (mm)\nstate,set,strain";
    for (std::size_t k = 0; k + 1 < series.size(); ++k) t << ",slope_" << mm(series[k]) << "_" << mm(series[k + 1]);
    t << "\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      t << i << ',' << results[i].state.set << ',' << g(results[i].state.strain, 10);
      const Json s = local_slopes(results[i]);
      for (std::size_t k = 0; k + 1 < series.size(); ++k)
        t << ',' << (k < s.size() && s[k].is_number() ? g(s[k].get<double>(), 8) : "");
      t << "\n";
    }
    dem::write_file_atomic(out + "/local_slopes.csv", t.str());
  }
  {
    std::ostringstream t;
    t << "equation,x,n,a,a_error,b,b_error,c,c_error,r2,x_min,x_max,paper_a,paper_b,paper_c,max_difference_from_paper,note\n";
    for (const auto& e : fits) {
      t << e.name << ',' << e.x_name << ',' << e.x.size();
      auto err = [&](double v) { return e.fit->n > 3 ? g(v, 10) : std::string(); };
      if (e.fit)
        t << ',' << g(e.fit->a, 10) << ',' << err(e.fit->a_stderr) << ',' << g(e.fit->b, 10) << ','
          << err(e.fit->b_stderr) << ',' << g(e.fit->c, 10) << ',' << err(e.fit->c_stderr) << ','
          << g(e.fit->r_squared, 10) << ',' << g(e.x_min, 10) << ',' << g(e.x_max, 10);
      else
        t << ",,,,,,,,,";
      t << ',' << e.paper[0] << ',' << e.paper[1] << ',' << e.paper[2] << ',' << (e.fit ? g(e.max_difference, 6) : "")
        << ',' << e.note << "\n";
    }
    dem::write_file_atomic(out + "/fits.csv", t.str());
  }
  const auto figures = cracks::write_figures(out, {rec, sp, results, fits, curve, bonds});

  Json table = Json::array();
  for (const auto& r : results) {
    Json sizes = Json::array(), counts = Json::array(), all_counts = Json::array();
    for (std::size_t k = 0; k < r.counts.size(); ++k) {
      all_counts.push_back(r.counts[k].count);
      if (r.fitted[k]) {
        sizes.push_back(series[k]);
        counts.push_back(r.counts[k].count);
      }
    }
    table.push_back({{"strain", r.state.strain},
                     {"set", r.state.set},
                     {"paper_index", r.state.paper_index >= 0 ? Json(r.state.paper_index) : Json(nullptr)},
                     {"stress_pa", opt_json(r.stress_pa)},
                     {"sigma_bar", opt_json(r.sigma_bar)},
                     {"broken_bonds", r.broken_bonds},
                     {"DP", opt_json(r.dp)},
                     {"D", r.fit ? Json(r.fit->dimension) : Json(nullptr)},
                     {"D_error", r.fit ? Json(r.fit->dimension_stderr) : Json(nullptr)},
                     {"r2", r.fit ? Json(r.fit->r_squared) : Json(nullptr)},
                     {"box_sizes_m", sizes},
                     {"counts", counts},
                     {"all_counts", all_counts},
                     {"local_slopes", local_slopes(r)},
                     {"note", r.note}});
  }
  Json jf = Json::object();
  for (const auto& e : fits) {
    Json j{{"x", e.x_name}, {"n", e.x.size()}};
    if (e.fit) {
      j["a"] = e.fit->a;
      j["b"] = e.fit->b;
      j["c"] = e.fit->c;
      const bool errors = e.fit->n > 3;  // three points leave no residual freedom: no errors
      j["a_error"] = errors ? Json(e.fit->a_stderr) : Json(nullptr);
      j["b_error"] = errors ? Json(e.fit->b_stderr) : Json(nullptr);
      j["c_error"] = errors ? Json(e.fit->c_stderr) : Json(nullptr);
      j["r2"] = e.fit->r_squared;
      j["x_range"] = {e.x_min, e.x_max};
      j["max_difference_from_paper"] = e.max_difference;
    } else {
      j["a"] = j["b"] = j["c"] = nullptr;
    }
    j["paper"] = {{"a", e.paper[0]}, {"b", e.paper[1]}, {"c", e.paper[2]}};
    j["note"] = e.note;
    jf[e.name] = j;
  }
  Json comparison = Json::array();
  for (int i = 0; i < 10; ++i) {
    Json row{{"paper_strain", cracks::kPaperStrains[std::size_t(i)]}, {"paper_D", cracks::kPaperD[std::size_t(i)]},
             {"D_at_paper_strain", nullptr}, {"D_at_same_fraction_of_peak", nullptr}};
    for (const auto& r : results)
      if (r.state.paper_index == i && r.fit)
        row[r.state.set == "paper" ? "D_at_paper_strain" : "D_at_same_fraction_of_peak"] = r.fit->dimension;
    comparison.push_back(row);
  }
  Json dp714 = nullptr;
  for (const auto& r : results)
    if (r.state.set == "paper" && r.state.paper_index == 9 && r.dp) dp714 = {{"DP", *r.dp}, {"paper_DP", 0.075}};
  const double width = sp.width();
  const int grids = sp.dimension == 3 ? offsets * offsets * offsets : offsets * offsets;
  Json summary{
      {"app", "sedrock-cracks"},
      {"input_cracks", cracks_path},
      {"input_stress_strain", ss_path.empty() ? Json(nullptr) : Json(ss_path)},
      {"dimension", sp.dimension},
      {"specimen_m", {sp.box.lo[0], sp.box.hi[0], sp.box.lo[1], sp.box.hi[1], sp.box.lo[2], sp.box.hi[2]}},
      {"specimen_from", sp.from_record ? "# box" : "bounding box of the cracks"},
      {"n_cracks", rec.cracks.size()},
      {"n_bonds", bonds > 0 ? Json(bonds) : Json(nullptr)},
      {"n_bonds_from", bonds_source},
      {"count", bo.count == cracks::CountMode::Segments ? (sp.dimension == 2 ? "segments" : "discs") : "centres"},
      {"offsets", offsets},
      {"offset_grids", grids},
      {"offset_statistic", stat_cli},
      {"box_sizes_m", series},
      {"box_factor", box_factor},
      {"box_range_default", {{"max", !bo.box_max_m}, {"min", !bo.box_min_m}}},
      {"width_m", width},
      {"keep_saturated", keep_saturated},
      {"peak", curve ? Json{{"strain", curve->peak_strain}, {"stress_pa", curve->peak_stress_pa}} : Json(nullptr)},
      {"end_strain", end_strain},
      {"table", table},
      {"fits", jf},
      {"spearman_D_strain", rho ? Json{{"rho", *rho}, {"states", spearman_states}, {"min_cracks", 20}} : Json(nullptr)},
      {"D_crosses_1",
       cross ? Json{{"strain", *cross},
                    {"relative_to_peak", curve ? (*cross <= curve->peak_strain ? "before" : "after") : "unknown"}}
             : Json(nullptr)},
      {"paper_comparison", comparison},
      {"DP_at_0.714pct", dp714},
      {"broken_bonds_check", check ? Json{{"rows", check->rows},
                                          {"mismatches", check->mismatches},
                                          {"first_mismatch_step", check->first_step},
                                          {"first_mismatch_column", check->first_column},
                                          {"first_mismatch_record", check->first_record}}
                                   : Json(nullptr)},
      {"figures", figures},
      {"wall_seconds", clock.seconds()},
      {"seed", nullptr},  // no random draws
      {"config", {{"strains", strains_cli}, {"all", all}, {"box_min_m", opt_json(bo.box_min_m)},
                  {"box_max_m", opt_json(bo.box_max_m)}, {"bonds", cli.count("--bonds") ? Json(bonds_cli) : Json(nullptr)}}}};
  app::write_summary(out, summary);

  // Report.
  std::ostringstream o;
  o << "sedrock-cracks: " << rec.cracks.size() << " cracks (" << sp.dimension << "D), specimen "
    << mm(sp.box.extent(0)) << " x " << mm(sp.box.extent(1)) << (sp.dimension == 3 ? " x " + mm(sp.box.extent(2)) : "")
    << " mm (" << (sp.from_record ? "# box" : "bounding box") << "), bonds " << (bonds > 0 ? std::to_string(bonds) : "unknown")
    << "\n  counting " << (bo.count == cracks::CountMode::Segments ? (sp.dimension == 2 ? "segments" : "discs") : "centres")
    << ", N(a) = " << stat_cli << " over " << grids << " grid offsets, box sizes " << mm(series.front()) << " .. "
    << mm(series.back()) << " mm by a factor " << g(box_factor) << " (" << series.size() << " sizes"
    << (keep_saturated ? "" : "; sizes with more than half of the boxes occupied are not fitted") << ")\n";
  if (curve) o << "  peak: sigma1 = " << g(1e-6 * curve->peak_stress_pa, 5) << " MPa at strain " << g(100 * curve->peak_strain, 4) << "%\n";
  o << "  state  set    strain%  cracks   DP%     sigma/peak  D      +-      R2     fitted a (mm)\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    char line[256];
    double amax = 0, amin = 0;
    int nf = 0;
    for (std::size_t k = 0; k < r.fitted.size(); ++k)
      if (r.fitted[k]) {
        if (nf++ == 0) amax = series[k];
        amin = series[k];
      }
    std::snprintf(line, sizeof line, "  %5zu  %-5s  %7.4f  %6ld  %6s  %10s  %5s  %6s  %5s  %s", i, r.state.set.c_str(),
                  100 * r.state.strain, r.broken_bonds, r.dp ? g(100 * *r.dp, 3).c_str() : "-",
                  r.sigma_bar ? g(*r.sigma_bar, 4).c_str() : "-", r.fit ? g(r.fit->dimension, 3).c_str() : "-",
                  r.fit ? g(r.fit->dimension_stderr, 2).c_str() : "-", r.fit ? g(r.fit->r_squared, 3).c_str() : "-",
                  r.fit ? (mm(amax) + " .. " + mm(amin) + " (" + std::to_string(nf) + ")").c_str() : r.note.c_str());
    o << line << "\n";
  }
  for (const auto& e : fits) {
    o << "  " << e.name << " (D against " << e.x_name << "): ";
    auto pm = [&](double v) { return e.fit->n > 3 ? " (+-" + g(v, 2) + ")" : std::string(); };
    if (e.fit)
      o << "D = " << g(e.fit->a, 4) << pm(e.fit->a_stderr) << " x^2 + " << g(e.fit->b, 4) << pm(e.fit->b_stderr)
        << " x + " << g(e.fit->c, 4) << pm(e.fit->c_stderr) << ", R2 " << g(e.fit->r_squared, 3) << ", " << e.x.size()
        << " states, x in [" << g(e.x_min, 4) << ", " << g(e.x_max, 4) << "]; paper " << e.paper[0] << ", "
        << e.paper[1] << ", " << e.paper[2] << ": max difference " << g(e.max_difference, 3) << "\n";
    else
      o << "no fit (" << e.note << ")\n";
  }
  o << "  Spearman rho(D, strain) over " << spearman_states << " states with >= 20 cracks: "
    << (rho ? g(*rho, 3) : std::string("n/a")) << "\n";
  o << "  D crosses 1 at strain " << (cross ? g(100 * *cross, 4) + "%" : std::string("n/a"))
    << (cross && curve ? (*cross <= curve->peak_strain ? " (before the peak)" : " (after the peak)") : "") << "\n";
  if (check)
    o << "  broken_bonds column against the record (cracks with step <= the row's step): " << check->rows << " rows, "
      << check->mismatches << " mismatches"
      << (check->mismatches ? " (first at step " + std::to_string(check->first_step) + ": column " +
                                  std::to_string(check->first_column) + ", record " + std::to_string(check->first_record) + ")"
                            : "")
      << "\n";
  o << "  wrote table.csv, local_slopes.csv, fits.csv, summary.json and " << figures.size() << " figures to " << out << "\n";
  std::cout << o.str();
  if (check && check->mismatches)
    std::cerr << "warning: the broken_bonds column disagrees with the crack record on " << check->mismatches << " rows\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-cracks", argc, argv, body); }
