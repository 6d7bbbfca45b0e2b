// Figures of sedrock-cracks through stages/include/sedrock/stages/plot.hpp.
#include "sedrock/stages/crack_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "sedrock/stages/plot.hpp"

namespace sedrock::cracks {

namespace {

using app::Colour;
using app::Marker;
using app::Plot;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string state_label(const StateResult& s) {
  std::string l = "ε=" + fmt("%.3f", 100 * s.state.strain) + "%";
  if (s.fit) l += " D=" + fmt("%.2f", s.fit->dimension);
  else l += " (no D)";
  return l;
}

/// A vertical error bar as a series without a legend entry.
void error_bar(Plot& p, double x, double y, double e, Colour c) {
  if (!(e > 0)) return;
  auto& s = p.add_series("", {x, x}, {y - e, y + e});
  s.colour = c;
  s.line_width = 1.5;
}

void add_curve(Plot& p, const std::string& label, double a, double b, double c, double x0, double x1, Colour col,
               double width) {
  std::vector<double> x, y;
  for (int i = 0; i <= 100; ++i) {
    const double v = x0 + (x1 - x0) * i / 100.0;
    x.push_back(v);
    y.push_back((a * v + b) * v + c);
  }
  auto& s = p.add_series(label, x, y);
  s.colour = col;
  s.line_width = width;
}

std::string coeffs(double a, double b, double c) {
  auto term = [](double v, bool first) {
    std::string s = fmt("%.2f", std::abs(v));
    return (v < 0 ? (first ? "-" : " - ") : (first ? "" : " + ")) + s;
  };
  return term(a, true) + "x²" + term(b, false) + "x" + term(c, false);
}

/// log N against log 1/a (Figs. 18-19) for the given states.
bool boxcount_figure(const std::string& path, const std::string& title, const std::vector<const StateResult*>& states) {
  Plot p(900, 650);
  p.title(title).x_label("1/a (1/mm)").y_label("N(a), boxes holding cracks");
  p.x_axis(app::AxisScale::Log10).y_axis(app::AxisScale::Log10);
  int k = 0;
  for (const StateResult* s : states) {
    if (s->counts.empty()) continue;
    const Colour col = app::colours::palette(std::size_t(k++));
    std::vector<double> xf, yf, xs, ys;
    for (std::size_t i = 0; i < s->counts.size(); ++i) {
      if (!(s->counts[i].count > 0)) continue;
      (s->fitted[i] ? xf : xs).push_back(1e-3 / s->counts[i].box_size_m);
      (s->fitted[i] ? yf : ys).push_back(s->counts[i].count);
    }
    auto& m = p.add_series(state_label(*s), xf, yf);
    m.colour = col;
    m.draw_line = false;
    m.marker = Marker::Disc;
    if (!xs.empty()) {  // saturated sizes, not fitted: open circles
      auto& o = p.add_series("", xs, ys);
      o.colour = col;
      o.draw_line = false;
      o.marker = Marker::Circle;
    }
    if (s->fit && !xf.empty())
      add_box_count_fit(p, *s->fit, *std::min_element(xf.begin(), xf.end()), *std::max_element(xf.begin(), xf.end()), col);
  }
  if (k == 0) return false;
  p.write(path);
  return true;
}

}  // namespace

void add_box_count_fit(Plot& p, const analysis::BoxCountingFit& fit, double lo, double hi, Colour col) {
  std::vector<double> lx{lo, hi}, ly;
  for (double x : lx) ly.push_back(std::exp(fit.intercept) * std::pow(1e3 * x, fit.dimension));
  auto& f = p.add_series("", lx, ly);
  f.colour = col;
  f.line_width = 1.5;
}

namespace {

/// The states of each set, in strain order.
using StateSets = std::map<std::string, std::vector<const StateResult*>>;

/// Figs. 18-19: the box counts of each set of states, split at the peak when it is known.
void write_box_count_figures(const std::string& out, const FigureInputs& in, const StateSets& sets,
                             std::vector<std::string>& written) {
  const bool have_peak = in.curve.has_value();
  const double peak = have_peak ? in.curve->peak_strain : 0;
  for (const auto& [set, v] : sets) {
    const std::string what = set == "paper"  ? "states at the paper's strains"
                             : set == "peak" ? "states at the paper's fractions of this peak"
                             : set == "all"  ? "the whole record"
                                             : "requested states";
    std::vector<const StateResult*> pre, post;
    for (auto* s : v) {
      if (!have_peak || s->state.strain <= peak) pre.push_back(s);
      if (have_peak && s->state.strain >= peak) post.push_back(s);
    }
    if (have_peak && !pre.empty() && !post.empty()) {
      const std::string f1 = "boxcount_" + set + "_pre_peak.png", f2 = "boxcount_" + set + "_post_peak.png";
      if (boxcount_figure(out + "/" + f1, "Fig. 18: pre-peak, " + what, pre)) written.push_back(f1);
      if (boxcount_figure(out + "/" + f2, "Fig. 19: post-peak, " + what, post)) written.push_back(f2);
    } else {
      const std::string f = "boxcount_" + set + ".png";
      if (boxcount_figure(out + "/" + f, "Figs. 18-19: box counts, " + what, v)) written.push_back(f);
    }
  }

}

/// Fig. 20: D against axial strain, with Eq. 17 (ours and the paper's) and the paper's points.
void write_d_strain_figure(const std::string& out, const FigureInputs& in, const StateSets& sets,
                           std::vector<std::string>& written) {
  const bool have_peak = in.curve.has_value();
  const double peak = have_peak ? in.curve->peak_strain : 0;
  Plot p(900, 650);
  p.title("Fig. 20: fractal dimension against axial strain").x_label("axial strain 100ε (%)").y_label("D");
  auto& pp = p.add_series("paper (Figs. 18-19)", std::vector<double>(kPaperStrains.begin(), kPaperStrains.end()), kPaperD);
  for (double& x : pp.x) x *= 100;
  pp.colour = app::colours::grey;
  pp.draw_line = false;
  pp.marker = Marker::Square;
  std::size_t k = 1;
  for (auto& [set, v] : sets) {
    std::vector<double> x, y;
    for (auto* s : v)
      if (s->fit) {
        x.push_back(100 * s->state.strain);
        y.push_back(s->fit->dimension);
      }
    if (x.empty()) continue;
    const Colour col = app::colours::palette(k);
    for (auto* s : v)
      if (s->fit) error_bar(p, 100 * s->state.strain, s->fit->dimension, s->fit->dimension_stderr, col);
    auto& m = p.add_series("this record, " + set + " states", x, y);
    m.colour = col;
    m.draw_line = false;
    // Different shapes: the "paper" and "peak" sets coincide when the peak is at 0.614%.
    m.marker = k == 1 ? Marker::Disc : k == 2 ? Marker::Circle : Marker::Triangle;
    m.marker_size = k == 1 ? 4 : 6;
    ++k;
  }
  const auto& e17 = in.fits[0];
  if (e17.fit) {
    add_curve(p, "Eq. 17 fit: " + coeffs(e17.fit->a, e17.fit->b, e17.fit->c), e17.fit->a, e17.fit->b, e17.fit->c,
              e17.x_min, e17.x_max, app::colours::red, 2);
    add_curve(p, "Eq. 17 paper: " + coeffs(e17.paper[0], e17.paper[1], e17.paper[2]), e17.paper[0], e17.paper[1],
              e17.paper[2], e17.x_min, e17.x_max, app::colours::light_grey, 3);
  }
  p.hline(1.0, "D = 1");
  if (have_peak) p.vline(100 * peak, "peak");
  p.write(out + "/D_vs_strain.png");
  written.push_back("D_vs_strain.png");
}

/// Fig. 21: D against σ̄ = σ1/σ1,peak before and after the peak, with Eqs. 18-19 (needs the peak).
void write_d_stress_figure(const std::string& out, const FigureInputs& in, std::vector<std::string>& written) {
  const double peak = in.curve->peak_strain;
  Plot p(900, 650);
  p.title("Fig. 21: fractal dimension against normalised axial stress").x_label("σ1/σ1,peak").y_label("D");
  std::vector<double> xa, ya, xb, yb;
  for (const auto& s : in.states)
    if (s.fit && s.sigma_bar) {
      if (s.state.strain <= peak) {  // the peak state belongs to both branches
        xa.push_back(*s.sigma_bar);
        ya.push_back(s.fit->dimension);
      }
      if (s.state.strain >= peak) {
        xb.push_back(*s.sigma_bar);
        yb.push_back(s.fit->dimension);
      }
    }
  auto& a = p.add_series("pre-peak", xa, ya);
  a.draw_line = false;
  a.marker = Marker::Disc;
  a.colour = app::colours::blue;
  auto& b = p.add_series("post-peak", xb, yb);
  b.draw_line = false;
  b.marker = Marker::Triangle;
  b.colour = app::colours::red;
  for (int k = 1; k <= 2; ++k) {
    const auto& e = in.fits[std::size_t(k)];
    if (!e.fit) continue;
    const Colour col = k == 1 ? app::colours::blue : app::colours::red;
    const Colour pale = k == 1 ? Colour{166, 206, 227} : Colour{251, 180, 174};
    add_curve(p, "Eq. " + std::to_string(17 + k) + " fit: " + coeffs(e.fit->a, e.fit->b, e.fit->c), e.fit->a, e.fit->b,
              e.fit->c, e.x_min, e.x_max, col, 2);
    add_curve(p, "Eq. " + std::to_string(17 + k) + " paper: " + coeffs(e.paper[0], e.paper[1], e.paper[2]),
              e.paper[0], e.paper[1], e.paper[2], e.x_min, e.x_max, pale, 3);
  }
  if (!xa.empty() || !xb.empty()) {
    p.write(out + "/D_vs_stress.png");
    written.push_back("D_vs_stress.png");
  }
}

/// Fig. 22: DP (or the broken-bond count) against axial strain.
void write_damage_figure(const std::string& out, const FigureInputs& in, std::vector<std::string>& written) {
  const bool have_peak = in.curve.has_value();
  const double peak = have_peak ? in.curve->peak_strain : 0;
  const bool dp = in.bonds > 0;
  const double scale = dp ? 100.0 / static_cast<double>(in.bonds) : 1.0;
  Plot p(900, 650);
  p.title(dp ? "Fig. 22: damage parameter DP = nf/n against axial strain" : "broken bonds against axial strain")
      .x_label("axial strain 100ε (%)")
      .y_label(dp ? "DP (%)" : "broken bonds");
  std::vector<double> strains;
  for (const auto& c : in.record.cracks) strains.push_back(c.axial_strain);
  std::sort(strains.begin(), strains.end());
  std::vector<double> x{0}, y{0};
  for (std::size_t i = 0; i < strains.size(); ++i) {
    x.push_back(100 * strains[i]);
    y.push_back(scale * static_cast<double>(i + 1));
  }
  auto& r = p.add_series("crack record", x, y);
  r.colour = app::colours::blue;
  if (in.curve && !in.curve->broken_bonds.empty()) {
    std::vector<double> cx, cy;
    const std::size_t every = std::max<std::size_t>(1, in.curve->strain.size() / 60);  // markers, not a smear
    for (std::size_t i = 0; i < in.curve->strain.size(); i += every) {
      cx.push_back(100 * in.curve->strain[i]);
      cy.push_back(scale * in.curve->broken_bonds[i]);
    }
    auto& c = p.add_series("stress_strain.csv broken_bonds", cx, cy);
    c.colour = app::colours::orange;
    c.draw_line = false;
    c.marker = Marker::Plus;
    c.marker_size = 3;
  }
  std::vector<double> sx, sy;
  for (const auto& s : in.states) {
    sx.push_back(100 * s.state.strain);
    sy.push_back(scale * static_cast<double>(s.broken_bonds));
  }
  auto& st = p.add_series("states", sx, sy);
  st.draw_line = false;
  st.marker = Marker::Disc;
  st.colour = app::colours::black;
  if (dp) {
    auto& pp = p.add_series("paper: about 7.5% at 0.714%", {0.714}, {7.5});
    pp.draw_line = false;
    pp.marker = Marker::Square;
    pp.marker_size = 5;
    pp.colour = app::colours::grey;
  }
  if (have_peak) p.vline(100 * peak, "peak");
  p.write(out + "/DP_vs_strain.png");
  written.push_back("DP_vs_strain.png");
}

/// The loading curve with the states on it (needs the curve).
void write_loading_figure(const std::string& out, const FigureInputs& in, std::vector<std::string>& written) {
  const double peak = in.curve->peak_strain;
  Plot p(900, 650);
  p.title("axial stress against axial strain").x_label("axial strain 100ε (%)").y_label("σ1 (MPa)");
  std::vector<double> x, y;
  for (std::size_t i = 0; i < in.curve->strain.size(); ++i) {
    x.push_back(100 * in.curve->strain[i]);
    y.push_back(1e-6 * in.curve->sigma1_pa[i]);
  }
  p.add_series("stress_strain.csv", x, y).colour = app::colours::blue;
  std::vector<double> sx, sy;
  for (const auto& s : in.states)
    if (s.stress_pa) {
      sx.push_back(100 * s.state.strain);
      sy.push_back(1e-6 * *s.stress_pa);
    }
  auto& st = p.add_series("states", sx, sy);
  st.draw_line = false;
  st.marker = Marker::Disc;
  st.colour = app::colours::black;
  p.vline(100 * peak, "peak");
  p.write(out + "/stress_strain.png");
  written.push_back("stress_strain.png");
}

/// Fig. 17: crack maps at four states (2D): those of the main set nearest the paper's 0.407%,
/// 0.557%, 0.614% (peak) and 0.714%.
void write_crack_maps(const std::string& out, const FigureInputs& in, const StateSets& sets,
                      std::vector<std::string>& written) {
  const bool have_peak = in.curve.has_value();
  const double peak = have_peak ? in.curve->peak_strain : 0;
  std::vector<const StateResult*> v;
  for (const char* set : {"peak", "paper", "user", "all"})
    if (sets.count(set)) {
      v = sets.at(set);
      break;
    }
  std::vector<const StateResult*> pick;
  if (v.size() >= 10 && (v.front()->state.set == "paper" || v.front()->state.set == "peak")) {
    for (int idx : {0, 3, 5, 9})
      for (auto* s : v)
        if (s->state.paper_index == idx) pick.push_back(s);
  }
  if (pick.empty()) {
    const std::size_t n = std::min<std::size_t>(4, v.size());
    for (std::size_t i = 0; i < n; ++i) pick.push_back(v[n == 1 ? v.size() - 1 : i * (v.size() - 1) / (n - 1)]);
  }
  const auto& b = in.specimen.box;
  const int panel_w = 300, gap = 20, top = 50, bottom = 90;
  const double aspect = b.extent(1) / b.extent(0);
  const int panel_h = std::clamp(static_cast<int>(panel_w * aspect), 150, 900);
  app::Canvas c(static_cast<int>(pick.size()) * (panel_w + gap) + gap, top + panel_h + bottom);
  double px_per_m = 0;
  for (std::size_t i = 0; i < pick.size(); ++i) {
    const StateResult& s = *pick[i];
    std::vector<app::MapSegment> segs;
    for (const auto& cr : in.record.cracks) {
      if (!(cr.axial_strain <= s.state.strain)) continue;
      const double h = 0.5 * cr.length_m, tx = -cr.normal.y(), ty = cr.normal.x();
      segs.push_back({cr.x_m.x() - h * tx, cr.x_m.y() - h * ty, cr.x_m.x() + h * tx, cr.x_m.y() + h * ty,
                      cr.mode == dem::CrackMode::Tension ? app::colours::red : app::colours::blue});
    }
    const int x0 = gap + static_cast<int>(i) * (panel_w + gap);
    px_per_m = app::draw_segment_map(c, x0, top, x0 + panel_w, top + panel_h, {b.lo[0], b.hi[0], b.lo[1], b.hi[1]}, segs, 1.5);
    const std::string label = "(" + std::string(1, static_cast<char>('a' + i)) + ") " +
                              fmt("%.3f", 100 * s.state.strain) + "%" +
                              (have_peak && std::abs(s.state.strain - peak) < 1e-12 ? " peak" : "");
    c.text(x0 + panel_w / 2, 12, label, app::colours::black, 2, app::HAlign::Centre);
    c.text(x0 + panel_w / 2, top + panel_h + 10, std::to_string(segs.size()) + " cracks", app::colours::black, 2,
           app::HAlign::Centre);
  }
  const std::vector<app::LegendEntry> legend{{"tension", app::colours::red}, {"shear", app::colours::blue}};
  app::draw_legend(c, gap, top + panel_h + 40, legend, 1.5);
  app::draw_scale_bar(c, 2 * gap + app::legend_size(legend, 1.5)[0], top + panel_h + 52, px_per_m, panel_w / 2.0, 1.5);
  c.write(out + "/crack_maps.png");
  written.push_back("crack_maps.png");
}

}  // namespace

std::vector<std::string> write_figures(const std::string& out, const FigureInputs& in) {
  std::vector<std::string> written;
  StateSets sets;
  for (const auto& s : in.states) sets[s.state.set].push_back(&s);
  for (auto& [set, v] : sets)
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->state.strain < b->state.strain; });
  write_box_count_figures(out, in, sets, written);
  write_d_strain_figure(out, in, sets, written);
  if (in.curve) write_d_stress_figure(out, in, written);
  write_damage_figure(out, in, written);
  if (in.curve) write_loading_figure(out, in, written);
  if (in.specimen.dimension == 2 && !in.states.empty()) write_crack_maps(out, in, sets, written);
  return written;
}

}  // namespace sedrock::cracks
