// sedrock-cracks' config reader and run (run_cracks.hpp).
#include "sedrock/stages/run_cracks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <tuple>

#include "sedrock/stages/crack_analysis.hpp"
#include "sedrock/stages/crack_figures.hpp"
#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"

namespace sedrock::cracks {

using app::given_or;
using app::Json;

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

// Equal damage (issue 19): for each fraction f, the strain of the crack that brings the broken
// fraction to f (cracks in strain order), as the paper's states are equal strains; a fraction the
// record never reaches is skipped with a warning.
std::vector<StrainState> broken_fraction_states(const dem::CrackRecord& rec, long bonds, const std::vector<double>& fractions) {
  std::vector<double> strains;
  for (const auto& c : rec.cracks) strains.push_back(c.axial_strain);
  std::sort(strains.begin(), strains.end());
  std::vector<StrainState> out;
  for (double f : fractions) {
    const auto need = static_cast<std::size_t>(std::ceil(f * double(bonds) - 1e-9));
    if (need >= 1 && need <= strains.size()) {
      StrainState st{strains[need - 1], "broken", -1};
      st.broken_target = f;
      out.push_back(st);
    } else {
      std::cerr << "warning: the record never breaks " << g(100 * f, 4) << "% of its bonds; that state is skipped\n";
    }
  }
  return out;
}

}  // namespace

void read_cracks_config(app::Config& c, const std::set<std::string>& given, CracksOptions& o) {
  // Keys of the same meaning as the options; an option given on the command line wins. Every key
  // is read (and checked) whether or not its option overrides it (given_or evaluates both).
  o.cracks_path = given_or(given, "--cracks", o.cracks_path, c.string("cracks", o.cracks_path));
  o.ss_path = given_or(given, "--stress-strain", o.ss_path, c.string("stress_strain", o.ss_path));
  o.out = given_or(given, "--out", o.out, c.string("out", o.out));
  if (c.has("strains")) {
    std::ostringstream list;
    list.precision(17);
    for (double e : c.numbers("strains", {})) list << (list.tellp() > 0 ? "," : "") << e;
    if (list.str().empty()) throw dem::InputError(c.source() + ": config key 'strains' is an empty list");
    o.strains = given_or(given, "--strains", o.strains, list.str());
  }
  o.all = given_or(given, "--all", o.all, c.boolean("all", o.all));
  if (c.has("box_min_m")) {
    o.box_min = given_or(given, "--box-min", o.box_min, c.number("box_min_m", 0));
    o.have_box_min = true;
  }
  if (c.has("box_max_m")) {
    o.box_max = given_or(given, "--box-max", o.box_max, c.number("box_max_m", 0));
    o.have_box_max = true;
  }
  o.box_factor = given_or(given, "--box-factor", o.box_factor, c.number("box_factor", o.box_factor));
  o.offsets = given_or(given, "--offsets", o.offsets, int(c.integer("offsets", o.offsets)));
  o.stat = given_or(given, "--offset-stat", o.stat, c.string("offset_stat", o.stat));
  o.count = given_or(given, "--count", o.count, c.string("count", o.count));
  o.keep_saturated = given_or(given, "--keep-saturated", o.keep_saturated, c.boolean("keep_saturated", o.keep_saturated));
  const long null_seed = c.integer("null_seed", static_cast<long>(o.null_seed));
  if (null_seed < 0) throw dem::InputError(c.source() + ": config key 'null_seed' must be >= 0, got " + std::to_string(null_seed));
  o.null_seed = static_cast<std::uint64_t>(null_seed);
  auto& sc = o.scaling;
  sc.enabled = c.boolean("scaling", sc.enabled);
  if (c.has("scaling_box_min_m")) sc.box_min_m = c.number("scaling_box_min_m", 0);
  if (c.has("scaling_box_max_m")) sc.box_max_m = c.number("scaling_box_max_m", 0);
  sc.factor = c.number("scaling_box_factor", sc.factor);
  sc.tolerance = c.number("scaling_tolerance", sc.tolerance);
  sc.min_decades = c.number("scaling_min_decades", sc.min_decades);
  if (c.has("broken_fractions")) {
    o.broken_fractions = c.numbers("broken_fractions", {});
    for (double f : o.broken_fractions)
      if (!(f > 0 && f <= 1))
        throw dem::InputError(c.source() + ": config key 'broken_fractions' holds " + g(f) + ", not a fraction in (0, 1]");
  }
  c.reject_unknown();
}

namespace {

/// The box counting's options from the command line, checked (and the options that exclude each other).
BoxOptions box_options_of(const CracksOptions& opt) {
  BoxOptions bo;
  if (opt.count == "segments") bo.count = CountMode::Segments;
  else if (opt.count == "centres" || opt.count == "centers") bo.count = CountMode::Centres;
  else throw dem::InputError("'--count' must be segments or centres, not '" + opt.count + "'");
  if (opt.stat == "min") bo.statistic = voxel::OffsetStatistic::Minimum;
  else if (opt.stat == "mean") bo.statistic = voxel::OffsetStatistic::Mean;
  else throw dem::InputError("'--offset-stat' must be min or mean, not '" + opt.stat + "'");
  if (opt.have_box_min) bo.box_min_m = opt.box_min;
  if (opt.have_box_max) bo.box_max_m = opt.box_max;
  bo.factor = opt.box_factor;
  bo.offsets = opt.offsets;
  bo.keep_saturated = opt.keep_saturated;
  if (opt.bonds_given && opt.bonds <= 0) throw dem::InputError("'--bonds' must be a positive whole number");
  if (opt.strains_given && opt.strains.find_first_not_of(" \t,") == std::string::npos)
    throw dem::InputError("'--strains' is empty: give a comma-separated list of axial strains (fractions)");
  if (opt.all && !opt.strains.empty()) throw dem::InputError("'--all' and '--strains' exclude each other");
  return bo;
}

/// One run of sedrock-cracks: what it reads and computes, filled in order by run_cracks(); the
/// writers below read it.
struct CracksRun {
  explicit CracksRun(const CracksOptions& o) : opt(o), bo(box_options_of(o)) {}
  const CracksOptions& opt;
  BoxOptions bo;
  dem::CrackRecord rec;
  std::vector<long> row_lines;   ///< the file line of each crack
  Specimen sp;
  std::vector<double> series;    ///< box sizes (m)
  std::optional<LoadCurve> curve;
  long bonds = -1;               ///< bonds at the start of loading (-1: unknown)
  std::string bonds_source;
  double end_strain = 0;
  std::vector<StrainState> states;
  std::vector<StateResult> results, null_results;  ///< per state: the record's cracks, the null model's
  std::vector<double> wide;                        ///< the wide count's box sizes (issue 19)
  std::vector<ScalingResult> wide_results, wide_null;
  std::vector<EquationFit> fits;
  int spearman_states = 0;
  std::optional<double> rho, cross;
  std::optional<BondCheck> check;
  std::vector<std::string> figures;

  /// The record, the specimen, the box series, the loading curve and the bond count, checked.
  void read_inputs();
  /// The states to count: --all, --strains, or the paper's strains, the same fractions of the
  /// peak and the broken fractions.
  void choose_states();
  /// Box counts and D of every state, for the record and its null model; the wide count; the fits.
  void analyse();
  /// table.csv, local_slopes.csv, fits.csv.
  void write_tables() const;
  Json summary_json(double seconds) const;
  /// The report printed at the end.
  std::string report() const;

  std::optional<double> d_wide(const std::vector<ScalingResult>& v, std::size_t i) const {
    return i < v.size() && v[i].range ? std::optional<double>(v[i].range->fit.dimension) : std::nullopt;
  }
  std::optional<double> d_null(std::size_t i) const {
    return null_results[i].fit ? std::optional<double>(null_results[i].fit->dimension) : std::nullopt;
  }
  /// The largest and smallest box sizes (m) the fit of state `r` used, and how many.
  std::tuple<double, double, int> fitted_range(const StateResult& r) const {
    double amax = 0, amin = 0;
    int nf = 0;
    for (std::size_t k = 0; k < r.fitted.size(); ++k)
      if (r.fitted[k]) {
        if (nf++ == 0) amax = series[k];
        amin = series[k];
      }
    return {amax, amin, nf};
  }
  /// The shifted grids N(a) is taken over: offsets² (2D) or offsets³ (3D).
  int offset_grids() const {
    return sp.dimension == 3 ? opt.offsets * opt.offsets * opt.offsets : opt.offsets * opt.offsets;
  }
  /// ln(N(a_k+1)/N(a_k)) / ln(a_k/a_k+1) between neighbouring box sizes (null where a count is 0).
  Json local_slopes(const StateResult& r) const;
  Json state_table_json() const;
  Json fits_json() const;
  Json paper_comparison_json() const;
  /// D at the paper's final damage (7.5% broken, its Fig. 22), and DP at its last strain.
  Json d_at_paper_damage() const;
  Json dp_at_paper_end() const;
};

void CracksRun::read_inputs() {
  rec = dem::read_cracks_csv(opt.cracks_path);
  if (rec.cracks.empty()) throw dem::InputError("'--cracks' " + opt.cracks_path + ": the record holds no cracks");
  row_lines = data_row_lines(opt.cracks_path);
  for (std::size_t k = 0; k < rec.cracks.size(); ++k)
    if (!(rec.cracks[k].axial_strain >= 0))
      throw dem::InputError("'--cracks' " + opt.cracks_path + (k < row_lines.size() ? " line " + std::to_string(row_lines[k]) : "") +
                            ": crack " + std::to_string(rec.cracks[k].id) + " has axial_strain " + g(rec.cracks[k].axial_strain) +
                            ", before the loading began (strains are fractions from the start of loading, compression positive)");
  sp = specimen_of(rec, row_lines, opt.cracks_path);
  series = box_series(sp, rec, bo);
  if (!opt.ss_path.empty()) curve = load_curve_of(dem::read_stress_strain_csv(opt.ss_path), opt.ss_path);
  bonds = rec.n_bonds;
  bonds_source = rec.n_bonds >= 0 ? "# n_bonds" : "none";
  if (opt.bonds_given) {
    if (rec.n_bonds >= 0 && rec.n_bonds != opt.bonds)
      std::cerr << "warning: '--bonds' " << opt.bonds << " overrides the record's '# n_bonds " << rec.n_bonds << "'\n";
    bonds = opt.bonds;
    bonds_source = "--bonds";
  }
  if (bonds >= 0 && bonds < static_cast<long>(rec.cracks.size()))
    throw dem::InputError(std::string(bonds_source == "--bonds" ? "'--bonds' " : "'# n_bonds' ") + std::to_string(bonds) +
                          " is smaller than the record's " + std::to_string(rec.cracks.size()) + " broken bonds");
  if (bonds <= 0) std::cerr << "warning: no bond count ('# n_bonds' in the record or '--bonds'): DP is not computed\n";
  double last_crack = 0;
  for (const auto& c : rec.cracks) last_crack = std::max(last_crack, c.axial_strain);
  end_strain = curve ? std::max(curve->end_strain, last_crack) : last_crack;

}

void CracksRun::choose_states() {
  if (opt.all) {
    states.push_back({end_strain, "all", -1});
  } else if (!opt.strains.empty()) {
    for (double e : parse_strains(opt.strains)) {
      if (e > end_strain * (1 + 1e-9))
        throw dem::InputError("'--strains': " + g(e) + " lies beyond the record, which ends at axial strain " +
                              g(end_strain) + (curve ? " (stress_strain.csv)" : " (its last crack)"));
      states.push_back({e, "user", -1});
    }
  } else {
    for (int i = 0; i < 10; ++i) {
      if (kPaperStrains[std::size_t(i)] <= end_strain * (1 + 1e-9))
        states.push_back({kPaperStrains[std::size_t(i)], "paper", i});
      else
        std::cerr << "warning: the paper's strain " << kPaperStrains[std::size_t(i)]
                  << " lies beyond the record (it ends at " << g(end_strain) << "); skipped\n";
    }
    if (curve) {
      for (int i = 0; i < 10; ++i) {
        const double e = kPaperStrains[std::size_t(i)] / kPaperPeakStrain * curve->peak_strain;
        if (e <= end_strain * (1 + 1e-9)) states.push_back({e, "peak", i});
        else
          std::cerr << "warning: " << g(kPaperStrains[std::size_t(i)] / kPaperPeakStrain, 4)
                    << " of the peak strain (" << g(e) << ") lies beyond the record; skipped\n";
      }
    }
    if (bonds > 0)
      for (const auto& st : broken_fraction_states(rec, bonds, opt.broken_fractions)) states.push_back(st);
    if (states.empty())
      throw dem::InputError("no default state lies within the record (it ends at axial strain " + g(end_strain) +
                            "); use '--strains' or '--all'");
  }

}

void CracksRun::analyse() {
  for (const auto& st : states) results.push_back(analyse_state(rec, sp, series, bo, st, bonds, curve));
  // The null model: the same cracks at random places and orientations, the same boxes.
  const dem::CrackRecord null_rec = null_record(rec, sp, opt.null_seed);
  for (const auto& st : states) null_results.push_back(analyse_state(null_rec, sp, series, bo, st, bonds, curve));
  // The wide count (issue 19): every state over 1.5 decades or more, D over the range its local
  // slopes show; the null model by the same rule.
  if (opt.scaling.enabled) {
    wide = scaling_series(sp, rec, opt.scaling);
    for (const auto& st : states) {
      wide_results.push_back(analyse_scaling(rec, sp, wide, bo, st, curve, opt.scaling));
      wide_null.push_back(analyse_scaling(null_rec, sp, wide, bo, st, curve, opt.scaling));
    }
  }
  fits = fit_equations(results, curve);
  spearman_states = 0;
  rho = spearman_d_strain(results, 20, &spearman_states);
  cross = d_crosses_one(results);
  if (curve && !curve->broken_bonds.empty()) check = check_broken_bonds(rec, *curve);

}

Json CracksRun::local_slopes(const StateResult& r) const {
  Json s = Json::array();
  for (std::size_t k = 0; k + 1 < r.counts.size(); ++k) {
    const double n0 = r.counts[k].count, n1 = r.counts[k + 1].count;
    if (n0 > 0 && n1 > 0) s.push_back(std::log(n1 / n0) / std::log(series[k] / series[k + 1]));
    else s.push_back(nullptr);
  }
  return s;
}

void CracksRun::write_tables() const {
  {
    std::ostringstream t;
    t << "# sedrock-cracks table: one state a row; N_at_<a>mm = boxes met at box size a (all sizes of the series;"
         " D fitted over the unsaturated ones, see summary.json)\n";
    t << "state,set,strain,stress_pa,sigma_bar,broken_bonds,DP,D,D_error,r2,n_fitted,fit_a_max_m,fit_a_min_m,D_null,"
         "D_scaling,scaling_a_max_m,scaling_a_min_m,scaling_decades,D_scaling_null";
    for (double a : series) t << ",N_at_" << mm(a) << "mm";
    t << "\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      const auto [amax, amin, nf] = fitted_range(r);
      t << i << ',' << r.state.set << ',' << g(r.state.strain, 10) << ',' << opt_csv(r.stress_pa) << ','
        << opt_csv(r.sigma_bar) << ',' << r.broken_bonds << ',' << opt_csv(r.dp) << ','
        << (r.fit ? g(r.fit->dimension, 10) : "") << ',' << (r.fit ? g(r.fit->dimension_stderr, 10) : "") << ','
        << (r.fit ? g(r.fit->r_squared, 10) : "") << ',' << nf << ',' << (nf ? g(amax, 10) : "") << ','
        << (nf ? g(amin, 10) : "") << ',' << opt_csv(d_null(i));
      const auto* wr = i < wide_results.size() && wide_results[i].range ? &*wide_results[i].range : nullptr;
      t << ',' << opt_csv(d_wide(wide_results, i)) << ',' << (wr ? g(wr->a_large, 10) : "") << ','
        << (wr ? g(wr->a_small, 10) : "") << ',' << (wr ? g(wr->decades, 6) : "") << ',' << opt_csv(d_wide(wide_null, i));
      for (std::size_t k = 0; k < series.size(); ++k) t << ',' << (k < r.counts.size() ? g(r.counts[k].count, 10) : "");
      t << "\n";
    }
    dem::write_file_atomic(opt.out + "/table.csv", t.str());
  }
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
    dem::write_file_atomic(opt.out + "/local_slopes.csv", t.str());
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
    dem::write_file_atomic(opt.out + "/fits.csv", t.str());
  }
}

Json CracksRun::state_table_json() const {
  Json table = Json::array();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const StateResult& r = results[i];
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
                     {"D_null", opt_json(d_null(i))},
                     {"D_minus_null", r.fit && d_null(i) ? Json(r.fit->dimension - *d_null(i)) : Json(nullptr)},
                     {"r2", r.fit ? Json(r.fit->r_squared) : Json(nullptr)},
                     {"box_sizes_m", sizes},
                     {"counts", counts},
                     {"all_counts", all_counts},
                     {"local_slopes", local_slopes(r)},
                     {"broken_fraction_target", r.state.broken_target > 0 ? Json(r.state.broken_target) : Json(nullptr)},
                     {"scaling", i < wide_results.size() ? scaling_json(wide_results[i], wide_null[i]) : Json(nullptr)},
                     {"note", r.note}});
  }
  return table;
}

Json CracksRun::fits_json() const {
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
  return jf;
}

Json CracksRun::paper_comparison_json() const {
  Json comparison = Json::array();
  for (int i = 0; i < 10; ++i) {
    Json row{{"paper_strain", kPaperStrains[std::size_t(i)]}, {"paper_D", kPaperD[std::size_t(i)]},
             {"D_at_paper_strain", nullptr}, {"D_at_same_fraction_of_peak", nullptr}};
    for (const auto& r : results)
      if (r.state.paper_index == i && r.fit)
        row[r.state.set == "paper" ? "D_at_paper_strain" : "D_at_same_fraction_of_peak"] = r.fit->dimension;
    comparison.push_back(row);
  }
  return comparison;
}

Json CracksRun::d_at_paper_damage() const {
  // At equal damage: the paper's last state (0.714%, D = 1.38) is where about 7.5% of its bonds
  // had broken (its Fig. 22), the one broken fraction the paper gives with a D.
  Json at_paper_damage = nullptr;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    if (r.state.set == "broken" && std::abs(r.state.broken_target - 0.075) < 1e-12)
      at_paper_damage = {{"broken_fraction", 0.075},
                         {"strain", r.state.strain},
                         {"D", r.fit ? Json(r.fit->dimension) : Json(nullptr)},
                         {"D_scaling", opt_json(d_wide(wide_results, i))},
                         {"paper_D", kPaperD[9]},
                         {"paper_state", "0.714%, where about 7.5% of the paper's bonds had broken (Fig. 22)"}};
  }
  return at_paper_damage;
}

Json CracksRun::dp_at_paper_end() const {
  Json dp714 = nullptr;
  for (const auto& r : results)
    if (r.state.set == "paper" && r.state.paper_index == 9 && r.dp) dp714 = {{"DP", *r.dp}, {"paper_DP", 0.075}};
  return dp714;
}

Json CracksRun::summary_json(double seconds) const {
  const double width = sp.width();
  const int grids = offset_grids();
  return Json{
      {"app", "sedrock-cracks"},
      {"input_cracks", opt.cracks_path},
      {"input_stress_strain", opt.ss_path.empty() ? Json(nullptr) : Json(opt.ss_path)},
      {"dimension", sp.dimension},
      {"specimen_m", {sp.box.lo[0], sp.box.hi[0], sp.box.lo[1], sp.box.hi[1], sp.box.lo[2], sp.box.hi[2]}},
      {"specimen_from", sp.from_record ? "# box" : "bounding box of the cracks"},
      {"n_cracks", rec.cracks.size()},
      {"n_bonds", bonds > 0 ? Json(bonds) : Json(nullptr)},
      {"n_bonds_from", bonds_source},
      {"count", bo.count == CountMode::Segments ? (sp.dimension == 2 ? "segments" : "discs") : "centres"},
      {"offsets", opt.offsets},
      {"offset_grids", grids},
      {"offset_statistic", opt.stat},
      {"box_sizes_m", series},
      {"box_factor", opt.box_factor},
      {"box_range_default", {{"max", !bo.box_max_m}, {"min", !bo.box_min_m}}},
      {"width_m", width},
      {"keep_saturated", opt.keep_saturated},
      {"null_model", {{"seed", opt.null_seed},
                      {"what", "the same cracks (strain, length, mode) at centres uniform in the specimen box and "
                               "uniformly random orientations, counted with the same boxes"}}},
      {"peak", curve ? Json{{"strain", curve->peak_strain}, {"stress_pa", curve->peak_stress_pa}} : Json(nullptr)},
      {"end_strain", end_strain},
      {"table", state_table_json()},
      {"fits", fits_json()},
      {"spearman_D_strain", rho ? Json{{"rho", *rho}, {"states", spearman_states}, {"min_cracks", 20}} : Json(nullptr)},
      {"D_crosses_1",
       cross ? Json{{"strain", *cross},
                    {"relative_to_peak", curve ? (*cross <= curve->peak_strain ? "before" : "after") : "unknown"}}
             : Json(nullptr)},
      {"paper_comparison", paper_comparison_json()},
      {"DP_at_0.714pct", dp_at_paper_end()},
      {"D_at_paper_final_damage", d_at_paper_damage()},
      {"broken_fractions", opt.broken_fractions},
      {"scaling", opt.scaling.enabled
                      ? Json{{"box_sizes_m", wide},
                             {"decades_counted", std::log10(wide.front() / wide.back())},
                             {"box_factor", opt.scaling.factor},
                             {"tolerance", opt.scaling.tolerance},
                             {"min_decades", opt.scaling.min_decades},
                             {"rule", "the widest run of consecutive sizes, each with N > 0 and at most half of the boxes "
                                      "occupied, whose local slopes all lie within the tolerance of the D fitted over it"}}
                      : Json(nullptr)},
      {"broken_bonds_check", check ? Json{{"rows", check->rows},
                                          {"mismatches", check->mismatches},
                                          {"first_mismatch_step", check->first_step},
                                          {"first_mismatch_column", check->first_column},
                                          {"first_mismatch_record", check->first_record}}
                                   : Json(nullptr)},
      {"figures", figures},
      {"wall_seconds", seconds},
      {"seed", nullptr},  // no random draws
      {"config", {{"strains", opt.strains}, {"all", opt.all}, {"box_min_m", opt_json(bo.box_min_m)},
                  {"box_max_m", opt_json(bo.box_max_m)}, {"bonds", opt.bonds_given ? Json(opt.bonds) : Json(nullptr)}}}};
}

std::string CracksRun::report() const {
  const int grids = offset_grids();
  std::ostringstream o;
  o << "sedrock-cracks: " << rec.cracks.size() << " cracks (" << sp.dimension << "D), specimen "
    << mm(sp.box.extent(0)) << " x " << mm(sp.box.extent(1)) << (sp.dimension == 3 ? " x " + mm(sp.box.extent(2)) : "")
    << " mm (" << (sp.from_record ? "# box" : "bounding box") << "), bonds " << (bonds > 0 ? std::to_string(bonds) : "unknown")
    << "\n  counting " << (bo.count == CountMode::Segments ? (sp.dimension == 2 ? "segments" : "discs") : "centres")
    << ", N(a) = " << opt.stat << " over " << grids << " grid offsets, box sizes " << mm(series.front()) << " .. "
    << mm(series.back()) << " mm by a factor " << g(opt.box_factor) << " (" << series.size() << " sizes"
    << (opt.keep_saturated ? "" : "; sizes with more than half of the boxes occupied are not fitted") << ")\n";
  if (curve) o << "  peak: sigma1 = " << g(1e-6 * curve->peak_stress_pa, 5) << " MPa at strain " << g(100 * curve->peak_strain, 4) << "%\n";
  o << "  state  set    strain%  cracks   DP%     sigma/peak  D      +-      R2     fitted a (mm)\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    char line[256];
    const auto [amax, amin, nf] = fitted_range(r);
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
  if (opt.scaling.enabled) {
    o << "  wide count " << mm(wide.front()) << " .. " << mm(wide.back()) << " mm (" << g(std::log10(wide.front() / wide.back()), 3)
      << " decades), D over the range the local slopes show (within " << g(opt.scaling.tolerance, 3) << "):";
    int shown = 0;
    for (std::size_t i = 0; i < results.size(); ++i)
      if (results[i].state.set == "paper" || results[i].state.set == "broken") {
        const auto& w = wide_results[i];
        o << (shown++ % 4 == 0 ? "\n   " : "") << " " << results[i].state.set << " " << g(100 * results[i].state.strain, 3) << "%: "
          << (w.range ? g(w.range->fit.dimension, 3) + " (" + mm(w.range->a_large) + ".." + mm(w.range->a_small) + " mm)" : "none");
      }
    o << "\n";
  }
  o << "  wrote table.csv, local_slopes.csv, fits.csv, " << (opt.scaling.enabled ? "scaling.csv, " : "") << "summary.json and " << figures.size() << " figures to " << opt.out << "\n";
  return o.str();
}

}  // namespace

Json run_cracks(const CracksOptions& opt) {
  if (opt.cracks_path.empty()) throw dem::InputError("'--cracks' (config key 'cracks') is required: the crack record");
  app::Stopwatch clock;
  CracksRun run(opt);
  run.read_inputs();
  run.choose_states();
  run.analyse();
  app::make_output_dir(opt.out);
  run.write_tables();
  run.figures = write_figures(opt.out, {run.rec, run.sp, run.results, run.fits, run.curve, run.bonds});
  if (opt.scaling.enabled) {
    write_scaling_csv(opt.out, run.results, run.wide_results, run.wide_null);
    for (auto& f : write_scaling_figures(opt.out, run.results, run.wide_results, run.curve)) run.figures.push_back(f);
  }

  const Json summary = run.summary_json(clock.seconds());
  app::write_summary(opt.out, summary);
  std::cout << run.report();
  if (run.check && run.check->mismatches)
    std::cerr << "warning: the broken_bonds column disagrees with the crack record on " << run.check->mismatches << " rows\n";
  return summary;
}

}  // namespace sedrock::cracks
