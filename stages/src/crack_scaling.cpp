// The wide box count and its scaling range (crack_scaling.hpp).
#include "sedrock/stages/crack_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/stages/crack_figures.hpp"
#include "sedrock/stages/plot.hpp"

namespace sedrock::cracks {

namespace {

using app::Json;

std::string num(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

double mean_crack_length(const dem::CrackRecord& rec) {
  double s = 0;
  for (const auto& c : rec.cracks) s += c.length_m;
  return rec.cracks.empty() ? 0 : s / double(rec.cracks.size());
}

Json opt_json(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

}  // namespace

std::vector<double> scaling_series(const Specimen& sp, const dem::CrackRecord& rec, const ScalingOptions& o) {
  if (!(o.factor > 1) || !std::isfinite(o.factor) || o.factor > 4)
    throw dem::InputError("'scaling_box_factor' must lie in (1, 4] (got " + num(o.factor) + ")");
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance) || o.tolerance > 1)
    throw dem::InputError("'scaling_tolerance' must lie in (0, 1] (got " + num(o.tolerance) + ")");
  if (!(o.min_decades > 0) || !std::isfinite(o.min_decades) || o.min_decades > 6)
    throw dem::InputError("'scaling_min_decades' must lie in (0, 6] (got " + num(o.min_decades) + ")");
  for (const auto& [v, key] : {std::pair{o.box_min_m, "scaling_box_min_m"}, std::pair{o.box_max_m, "scaling_box_max_m"}})
    if (v && !(*v > 0 && std::isfinite(*v)))
      throw dem::InputError(std::string("'") + key + "' must be a finite positive length (m), got " + num(*v));
  const double mean_length = mean_crack_length(rec);
  const double a_max = o.box_max_m.value_or(sp.width() / 5);
  const double a_min = o.box_min_m.value_or(mean_length / 4);
  if (!(a_min < a_max))
    throw dem::InputError("the wide count's smallest box ('scaling_box_min_m', default a quarter of the mean crack length) = " +
                          num(a_min) + " m is not below its largest ('scaling_box_max_m', default a fifth of the width) = " +
                          num(a_max) + " m");
  const double n_sizes = std::floor(std::log(a_max / a_min) / std::log(o.factor) + 1e-9) + 1;
  if (!(n_sizes <= 60))
    throw dem::InputError("the wide count from " + num(a_max) + " m to " + num(a_min) + " m by 'scaling_box_factor' " +
                          num(o.factor) + " needs " + num(n_sizes) + " sizes, more than 60");
  std::vector<double> s;
  for (int k = 0; k < int(n_sizes); ++k) s.push_back(a_max / std::pow(o.factor, k));
  if (s.size() < 3)
    throw dem::InputError("the wide count holds only " + std::to_string(s.size()) +
                          " box sizes (3 needed): widen 'scaling_box_min_m' .. 'scaling_box_max_m'");
  return s;
}

ScalingResult analyse_scaling(const dem::CrackRecord& rec, const Specimen& sp, const std::vector<double>& series,
                              const BoxOptions& boxes, const StrainState& state, const std::optional<LoadCurve>& curve,
                              const ScalingOptions& o) {
  BoxOptions b = boxes;
  b.keep_saturated = true;  // every size counted; saturation decides `usable` below
  const StateResult counted = analyse_state(rec, sp, series, b, state, 0, curve);
  ScalingResult r;
  r.box_sizes_m = series;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const double n = k < counted.counts.size() ? counted.counts[k].count : 0;
    const double occ = k < counted.counts.size() ? counted.counts[k].occupied_fraction() : 0;
    r.counts.push_back(n);
    r.occupied_fraction.push_back(occ);
    r.usable.push_back(n > 0 && occ <= 0.5);
  }
  for (std::size_t k = 0; k + 1 < series.size(); ++k) {
    const double n0 = r.counts[k], n1 = r.counts[k + 1];
    r.local_slopes.push_back(n0 > 0 && n1 > 0 ? std::optional<double>(std::log(n1 / n0) / std::log(series[k] / series[k + 1]))
                                              : std::nullopt);
  }
  if (counted.broken_bonds == 0) {
    r.note = "no cracks at this strain";
    return r;
  }
  r.range = analysis::find_scaling_range(series, r.counts, r.usable, o.tolerance, o.min_decades);
  if (!r.range)
    r.note = "no run of unsaturated sizes spanning " + num(o.min_decades, 3) + " decades has every local slope within " +
             num(o.tolerance, 3) + " of its D: no power law";
  return r;
}

Json scaling_json(const ScalingResult& real, const ScalingResult& null) {
  Json slopes = Json::array();
  for (const auto& s : real.local_slopes) slopes.push_back(opt_json(s));
  const auto& rg = real.range;
  return Json{{"D", rg ? Json(rg->fit.dimension) : Json(nullptr)},
              {"D_error", rg ? Json(rg->fit.dimension_stderr) : Json(nullptr)},
              {"range_m", rg ? Json{rg->a_large, rg->a_small} : Json(nullptr)},
              {"decades", rg ? Json(rg->decades) : Json(nullptr)},
              {"max_local_slope_deviation", rg ? Json(rg->max_deviation) : Json(nullptr)},
              {"D_null", null.range ? Json(null.range->fit.dimension) : Json(nullptr)},
              {"null_range_m", null.range ? Json{null.range->a_large, null.range->a_small} : Json(nullptr)},
              {"counts", real.counts},
              {"usable", real.usable},
              {"local_slopes", slopes},
              {"note", real.note}};
}

void write_scaling_csv(const std::string& out, const std::vector<StateResult>& states,
                       const std::vector<ScalingResult>& real, const std::vector<ScalingResult>& null) {
  std::ostringstream t;
  t << "# sedrock-cracks wide box count (issue 19): one row per state and box size; local_slope_to_next between this size "
       "and the next smaller; in_range: inside the state's scaling range\n";
  t << "state,set,strain,box_size_m,N,occupied_fraction,usable,local_slope_to_next,in_range,N_null\n";
  for (std::size_t i = 0; i < states.size() && i < real.size(); ++i) {
    const auto& r = real[i];
    for (std::size_t k = 0; k < r.box_sizes_m.size(); ++k) {
      const bool in = r.range && k >= r.range->first && k <= r.range->last;
      t << i << ',' << states[i].state.set << ',' << num(states[i].state.strain, 10) << ',' << num(r.box_sizes_m[k], 10)
        << ',' << num(r.counts[k], 10) << ',' << num(r.occupied_fraction[k], 6) << ',' << (r.usable[k] ? 1 : 0) << ','
        << (k < r.local_slopes.size() && r.local_slopes[k] ? num(*r.local_slopes[k], 8) : "") << ',' << (in ? 1 : 0)
        << ',' << (i < null.size() ? num(null[i].counts[k], 10) : "") << "\n";
    }
  }
  dem::write_file_atomic(out + "/scaling.csv", t.str());
}

namespace {

using app::Colour;
using app::Marker;
using app::Plot;

std::string state_label(const StateResult& s, const ScalingResult& r) {
  std::string l = "ε=" + num(100 * s.state.strain, 3) + "%";
  if (s.state.set == "broken" && s.dp) l = "DP=" + num(100 * *s.dp, 2) + "% " + l;
  if (r.range) l += " D=" + num(r.range->fit.dimension, 3) + " over " + num(r.range->decades, 2) + " dec.";
  else l += " (no range)";
  return l;
}

// Local slopes against the box size (at the geometric middle of each pair of sizes), the range heavy.
bool slopes_figure(const std::string& path, const std::string& title, const std::vector<std::size_t>& idx,
                   const std::vector<StateResult>& states, const std::vector<ScalingResult>& real) {
  Plot p(900, 650);
  p.title(title).x_label("box size a (mm)").y_label("local slope d ln N / d ln(1/a)");
  p.x_axis(app::AxisScale::Log10).y_range(0, 2.25);  // 0 (isolated points) to 2 (a filled plane), room for labels
  int k = 0;
  for (std::size_t i : idx) {
    const auto& r = real[i];
    std::vector<double> x, y, xr, yr;
    for (std::size_t j = 0; j < r.local_slopes.size(); ++j) {
      if (!r.local_slopes[j]) continue;
      const double a = 1e3 * std::sqrt(r.box_sizes_m[j] * r.box_sizes_m[j + 1]);
      x.push_back(a);
      y.push_back(*r.local_slopes[j]);
      if (r.range && j >= r.range->first && j + 1 <= r.range->last) {
        xr.push_back(a);
        yr.push_back(*r.local_slopes[j]);
      }
    }
    if (x.empty()) continue;
    const Colour col = app::colours::palette(std::size_t(k++));
    auto& s = p.add_series(state_label(states[i], r), x, y);
    s.colour = col;
    s.line_width = 1.0;
    s.marker = Marker::Circle;
    s.marker_size = 3;
    if (!xr.empty()) {
      auto& h = p.add_series("", xr, yr);
      h.colour = col;
      h.line_width = 3.5;
      h.marker = Marker::Disc;
    }
  }
  if (k == 0) return false;
  p.hline(1.0, "1: lines", app::colours::grey).hline(2.0, "2: filling the plane", app::colours::grey);
  p.write(path);
  return true;
}

// N against 1/a over the wide series: filled inside the range, the fit over it.
bool counts_figure(const std::string& path, const std::string& title, const std::vector<std::size_t>& idx,
                   const std::vector<StateResult>& states, const std::vector<ScalingResult>& real) {
  Plot p(900, 650);
  p.title(title).x_label("1/a (1/mm)").y_label("N(a), boxes holding cracks");
  p.x_axis(app::AxisScale::Log10).y_axis(app::AxisScale::Log10);
  int k = 0;
  for (std::size_t i : idx) {
    const auto& r = real[i];
    std::vector<double> xi, yi, xo, yo;
    for (std::size_t j = 0; j < r.counts.size(); ++j) {
      if (!(r.counts[j] > 0)) continue;
      const bool in = r.range && j >= r.range->first && j <= r.range->last;
      (in ? xi : xo).push_back(1e-3 / r.box_sizes_m[j]);
      (in ? yi : yo).push_back(r.counts[j]);
    }
    if (xi.empty() && xo.empty()) continue;
    const Colour col = app::colours::palette(std::size_t(k++));
    auto& s = p.add_series(state_label(states[i], r), xi, yi);
    s.colour = col;
    s.draw_line = false;
    s.marker = Marker::Disc;
    auto& o = p.add_series("", xo, yo);
    o.colour = col;
    o.draw_line = false;
    o.marker = Marker::Circle;
    if (r.range) add_box_count_fit(p, r.range->fit, 1e-3 / r.range->a_large, 1e-3 / r.range->a_small, col);
  }
  if (k == 0) return false;
  p.write(path);
  return true;
}

}  // namespace

std::vector<std::string> write_scaling_figures(const std::string& out, const std::vector<StateResult>& states,
                                               const std::vector<ScalingResult>& real, const std::optional<LoadCurve>& curve) {
  std::vector<std::string> written;
  std::map<std::string, std::vector<std::size_t>> sets;
  for (std::size_t i = 0; i < states.size() && i < real.size(); ++i) sets[states[i].state.set].push_back(i);
  for (auto& [set, v] : sets) {
    std::sort(v.begin(), v.end(), [&](std::size_t a, std::size_t b) { return states[a].state.strain < states[b].state.strain; });
    std::vector<std::pair<std::string, std::vector<std::size_t>>> parts;
    if (curve && set != "broken") {
      std::vector<std::size_t> pre, post;
      for (std::size_t i : v) {
        if (states[i].state.strain <= curve->peak_strain) pre.push_back(i);
        if (states[i].state.strain >= curve->peak_strain) post.push_back(i);
      }
      if (!pre.empty() && !post.empty()) parts = {{"_pre_peak", pre}, {"_post_peak", post}};
    }
    if (parts.empty()) parts = {{"", v}};
    for (const auto& [suffix, idx] : parts) {
      const std::string what = set + " states" + (suffix.empty() ? "" : suffix == "_pre_peak" ? ", pre-peak" : ", post-peak");
      const std::string f1 = "scaling_slopes_" + set + suffix + ".png", f2 = "scaling_counts_" + set + suffix + ".png";
      if (slopes_figure(out + "/" + f1, "Local slopes of the wide count, " + what, idx, states, real)) written.push_back(f1);
      if (counts_figure(out + "/" + f2, "Wide box count (Figs. 18-19), " + what, idx, states, real)) written.push_back(f2);
    }
  }
  return written;
}

}  // namespace sedrock::cracks
