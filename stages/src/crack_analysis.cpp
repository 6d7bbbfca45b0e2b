// sedrock-cracks: specimen, box series, loading curve, states, fits (see crack_analysis.hpp).
#include "sedrock/stages/crack_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include "sedrock/analysis/stress_strain.hpp"
#include "sedrock/dem/errors.hpp"

namespace sedrock::cracks {

namespace {

std::string num(double v, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

bool inside(double v, double lo, double hi) {
  const double slack = 1e-9 * std::max(hi - lo, std::abs(lo) + std::abs(hi));
  return v >= lo - slack && v <= hi + slack;
}

/// The 2D segment of a crack: through x, perpendicular to n, of length `length_m`.
voxel::Segment2 segment_of(const dem::Crack& c) {
  const double tx = -c.normal.y(), ty = c.normal.x(), h = 0.5 * c.length_m;
  const double tl = std::hypot(tx, ty);
  // A 2D normal is in-plane and unit, so tl = 1; guard against a record mixing in nz.
  const double ux = tl > 0 ? tx / tl : 1, uy = tl > 0 ? ty / tl : 0;
  return {{c.x_m.x() - h * ux, c.x_m.y() - h * uy}, {c.x_m.x() + h * ux, c.x_m.y() + h * uy}};
}

voxel::Disc3 disc_of(const dem::Crack& c) {
  return {{c.x_m.x(), c.x_m.y(), c.x_m.z()}, {c.normal.x(), c.normal.y(), c.normal.z()}, 0.5 * c.length_m};
}

}  // namespace

double Specimen::width() const {
  double w = std::min(box.extent(0), box.extent(1));
  if (dimension == 3) w = std::min(w, box.extent(2));
  return w;
}

std::vector<long> data_row_lines(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<long> out;
  std::string raw;
  long lineno = 0;
  bool header = false;
  while (std::getline(f, raw)) {
    ++lineno;
    const auto a = raw.find_first_not_of(" \t\r");
    if (a == std::string::npos || raw[a] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    out.push_back(lineno);
  }
  return out;
}

Specimen specimen_of(const dem::CrackRecord& rec, const std::vector<long>& row_lines, const std::string& source) {
  Specimen s;
  s.dimension = rec.dimension;
  s.from_record = rec.has_box;
  const char* axis_name[3] = {"x", "y", "z"};
  if (rec.has_box) {
    s.box.lo = rec.box.lo;
    s.box.hi = rec.box.hi;
    for (int a = 0; a < s.dimension; ++a)
      if (!(s.box.extent(a) > 0))
        throw dem::InputError(source + ": '# box' has no extent along " + axis_name[a]);
  } else {
    for (int a = 0; a < 3; ++a) {
      s.box.lo[a] = std::numeric_limits<double>::infinity();
      s.box.hi[a] = -std::numeric_limits<double>::infinity();
    }
    for (const auto& c : rec.cracks) {
      if (s.dimension == 2) {
        const auto g = segment_of(c);
        for (int a = 0; a < 2; ++a) {
          s.box.lo[a] = std::min({s.box.lo[a], g.a[a], g.b[a]});
          s.box.hi[a] = std::max({s.box.hi[a], g.a[a], g.b[a]});
        }
      } else {
        for (int a = 0; a < 3; ++a) {
          const double h = 0.5 * c.length_m * std::sqrt(std::max(0.0, 1 - c.normal[a] * c.normal[a]));
          s.box.lo[a] = std::min(s.box.lo[a], c.x_m[a] - h);
          s.box.hi[a] = std::max(s.box.hi[a], c.x_m[a] + h);
        }
      }
    }
    if (s.dimension == 2) s.box.lo[2] = s.box.hi[2] = 0;
    for (int a = 0; a < s.dimension; ++a)
      if (!(s.box.extent(a) > 0))
        throw dem::InputError(source + ": the cracks' bounding box (no '# box' line) has no extent along " +
                              std::string(axis_name[a]) + "; give the specimen as '# box x0 x1 y0 y1 z0 z1'");
  }
  for (std::size_t k = 0; k < rec.cracks.size(); ++k) {
    const auto& c = rec.cracks[k];
    for (int a = 0; a < s.dimension; ++a) {
      if (inside(c.x_m[a], s.box.lo[a], s.box.hi[a])) continue;
      std::string at = "(" + num(c.x_m.x()) + ", " + num(c.x_m.y()) + (s.dimension == 3 ? ", " + num(c.x_m.z()) : "") + ")";
      std::string box = "[" + num(s.box.lo[0]) + ", " + num(s.box.hi[0]) + "] x [" + num(s.box.lo[1]) + ", " +
                        num(s.box.hi[1]) + "]" +
                        (s.dimension == 3 ? " x [" + num(s.box.lo[2]) + ", " + num(s.box.hi[2]) + "]" : "");
      const std::string line = k < row_lines.size() ? " line " + std::to_string(row_lines[k]) : "";
      throw dem::InputError(source + line + ": crack id " + std::to_string(c.id) + " at " + at +
                            " m lies outside the specimen " + box + " m (columns 'x_m', 'y_m'" +
                            (s.dimension == 3 ? ", 'z_m'" : "") + "; the specimen is the '# box' line)");
    }
  }
  return s;
}

std::vector<double> box_series(const Specimen& sp, const dem::CrackRecord& rec, const BoxOptions& o) {
  if (!(o.factor > 1) || !std::isfinite(o.factor))
    throw dem::InputError("'--box-factor' must be a number > 1 (got " + num(o.factor) + ")");
  if (o.offsets < 1 || o.offsets > 64) throw dem::InputError("'--offsets' must be between 1 and 64");
  if (o.box_min_m && !(*o.box_min_m > 0 && std::isfinite(*o.box_min_m)))
    throw dem::InputError("'--box-min' must be a finite positive length (m), got " + num(*o.box_min_m));
  if (o.box_max_m && !(*o.box_max_m > 0 && std::isfinite(*o.box_max_m)))
    throw dem::InputError("'--box-max' must be a finite positive length (m), got " + num(*o.box_max_m));
  double mean_length = 0;
  for (const auto& c : rec.cracks) mean_length += c.length_m;
  mean_length /= std::max<std::size_t>(1, rec.cracks.size());
  const double a_max = o.box_max_m.value_or(sp.width() / 8);
  const double a_min = o.box_min_m.value_or(mean_length);
  const std::string from_max = o.box_max_m ? "'--box-max'" : "the default largest box (width/8)";
  const std::string from_min = o.box_min_m ? "'--box-min'" : "the default smallest box (the mean crack length)";
  if (a_min > a_max)
    throw dem::InputError(from_min + " = " + num(a_min) + " m is larger than " + from_max + " = " + num(a_max) +
                          " m: the smallest box must not exceed the largest ('--box-min', '--box-max')");
  // The number of sizes is known before any is made: a range too wide for its factor is refused
  // naming all three settings, not found by a loop that never ends.
  const double n_sizes = std::floor(std::log(a_max / a_min) / std::log(o.factor) + 1e-9) + 1;
  if (!(n_sizes <= 60))
    throw dem::InputError("the box range from " + from_max + " = " + num(a_max) + " m down to " + from_min + " = " +
                          num(a_min) + " m by '--box-factor' " + num(o.factor) + " needs " + num(n_sizes) +
                          " box sizes, more than 60");
  // The work before it starts: at each size and offset, every crack tests the boxes of its own
  // bounding box, about (1 + L/a)^d of them (L the mean crack length); the smallest size dominates.
  const int d = sp.dimension;
  const double grids = std::pow(double(o.offsets), d);
  const double tests = grids * n_sizes * double(rec.cracks.size()) * std::pow(1 + mean_length / a_min, d);
  if (!(tests <= 1e10))
    throw dem::InputError(from_min + " = " + num(a_min) + " m is too small for these cracks: one state would take about " +
                          num(tests) + " box tests (more than 1e10, hours); raise '--box-min' (the mean crack length is " +
                          num(mean_length) + " m) or lower '--offsets'");
  std::vector<double> s;
  for (int k = 0; k < int(n_sizes) + 1; ++k) {
    const double a = a_max / std::pow(o.factor, k);
    if (a < a_min * (1 - 1e-9)) break;
    s.push_back(a);
  }
  if (s.size() < 3)
    throw dem::InputError("the box range from " + num(a_max) + " m down to " + num(a_min) + " m by a factor " +
                          num(o.factor) + " holds " + std::to_string(s.size()) +
                          " size(s); at least three are needed (set '--box-min', '--box-max' or '--box-factor')");
  return s;
}

std::optional<double> LoadCurve::stress_at(double e) const {
  const double v = analysis::value_at_strain(strain, sigma1_pa, e);
  if (std::isnan(v)) return std::nullopt;  // past its end: unknown, not flat
  return v;
}

LoadCurve load_curve_of(const dem::StressStrainTable& t, const std::string& source) {
  LoadCurve c;
  const int is = t.column("step"), ie = t.column("axial_strain"), iq = t.column("sigma1_pa"), ib = t.column("broken_bonds");
  if (t.rows.size() < 2)
    throw dem::InputError(source + ": a loading curve needs at least two rows, the file has " + std::to_string(t.rows.size()));
  for (const auto& r : t.rows) {
    const double e = r[std::size_t(ie)];
    if (!c.strain.empty() && e < c.strain.back())
      throw dem::InputError(source + ": column 'axial_strain' runs backwards (" + num(c.strain.back()) + " then " + num(e) +
                            " at data row " + std::to_string(c.strain.size() + 1) + "); a loading curve's strain never decreases");
    c.step.push_back(r[std::size_t(is)]);
    c.strain.push_back(r[std::size_t(ie)]);
    c.sigma1_pa.push_back(r[std::size_t(iq)]);
    if (ib >= 0) c.broken_bonds.push_back(r[std::size_t(ib)]);
  }
  const auto pk = std::max_element(c.sigma1_pa.begin(), c.sigma1_pa.end()) - c.sigma1_pa.begin();
  c.peak_stress_pa = c.sigma1_pa[std::size_t(pk)];
  c.peak_strain = c.strain[std::size_t(pk)];
  c.end_strain = *std::max_element(c.strain.begin(), c.strain.end());
  if (!(c.end_strain > c.strain.front()))
    throw dem::InputError(source + ": column 'axial_strain' never increases (every row at " + num(c.strain.front()) +
                          "): the file holds no loading");
  if (!(c.peak_stress_pa > 0))
    throw dem::InputError(source + ": column 'sigma1_pa' is nowhere positive (compression is positive)");
  return c;
}

dem::CrackRecord null_record(const dem::CrackRecord& rec, const Specimen& sp, std::uint64_t seed) {
  dem::CrackRecord out = rec;
  std::mt19937_64 rng(seed);
  // Uniform in [0, 1) from the top 53 bits: the same numbers with every standard library.
  auto u = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (auto& c : out.cracks) {
    for (int a = 0; a < sp.dimension; ++a)
      c.x_m[a] = sp.box.lo[std::size_t(a)] + u() * (sp.box.hi[std::size_t(a)] - sp.box.lo[std::size_t(a)]);
    if (sp.dimension == 2) {
      const double t = M_PI * u();
      c.normal = dem::Vec3(std::cos(t), std::sin(t), 0.0);
    } else {
      const double z = 2 * u() - 1, phi = 2 * M_PI * u(), s = std::sqrt(std::max(0.0, 1 - z * z));
      c.normal = dem::Vec3(s * std::cos(phi), s * std::sin(phi), z);
    }
  }
  return out;
}

StateResult analyse_state(const dem::CrackRecord& rec, const Specimen& sp, const std::vector<double>& series,
                          const BoxOptions& o, const StrainState& st, long bonds, const std::optional<LoadCurve>& curve) {
  StateResult r;
  r.state = st;
  std::vector<voxel::Segment2> segs;
  std::vector<voxel::Disc3> discs;
  std::vector<std::array<double, 3>> centres;
  for (const auto& c : rec.cracks) {
    if (!(c.axial_strain <= st.strain)) continue;
    ++r.broken_bonds;
    if (o.count == CountMode::Centres) centres.push_back({c.x_m.x(), c.x_m.y(), c.x_m.z()});
    else if (sp.dimension == 2) segs.push_back(segment_of(c));
    else discs.push_back(disc_of(c));
  }
  if (bonds > 0) r.dp = analysis::damage_parameter(static_cast<double>(r.broken_bonds), static_cast<double>(bonds));
  if (curve) {
    r.stress_pa = curve->stress_at(st.strain);
    if (r.stress_pa) r.sigma_bar = *r.stress_pa / curve->peak_stress_pa;
    r.post_peak = st.strain > curve->peak_strain;
  }
  if (r.broken_bonds == 0) {
    r.note = "no cracks at this strain";
    return r;
  }
  voxel::CrackBoxCountOptions vo;
  vo.box_sizes_m = series;
  vo.offsets = o.offsets;
  vo.statistic = o.statistic;
  if (o.count == CountMode::Centres) r.counts = voxel::box_count_points(centres, sp.box, sp.dimension, vo);
  else if (sp.dimension == 2) r.counts = voxel::box_count_segments_2(segs, sp.box, vo);
  else r.counts = voxel::box_count_discs_3(discs, sp.box, vo);
  std::vector<double> a, n;
  for (const auto& b : r.counts) {
    const bool use = b.count > 0 && (o.keep_saturated || b.occupied_fraction() <= 0.5);
    r.fitted.push_back(use);
    if (use) {
      a.push_back(b.box_size_m);
      n.push_back(b.count);
    }
  }
  if (a.size() < 3) {
    r.note = "only " + std::to_string(a.size()) + " of " + std::to_string(series.size()) +
             " box sizes have at most half of the boxes occupied (3 needed); lower '--box-min' or use '--keep-saturated'";
    return r;
  }
  r.fit = analysis::fit_box_counting(a, n);
  return r;
}

std::vector<EquationFit> fit_equations(const std::vector<StateResult>& states, const std::optional<LoadCurve>& curve) {
  // States with a D, by strain, one per strain.
  std::map<double, const StateResult*> by_strain;
  for (const auto& s : states)
    if (s.fit && s.state.set != "broken") by_strain.emplace(s.state.strain, &s);  // states of equal strain, as the paper's
  std::vector<EquationFit> out(3);
  const char* names[3] = {"eq17", "eq18", "eq19"};
  for (int k = 0; k < 3; ++k) {
    auto& e = out[std::size_t(k)];
    e.name = names[k];
    e.x_name = k == 0 ? "100*strain" : "sigma_bar";
    for (int j = 0; j < 3; ++j) e.paper[j] = kPaperEq[k][j];
    if (k > 0 && !curve) {
      e.note = "needs --stress-strain";
      continue;
    }
    for (const auto& [strain, s] : by_strain) {
      if (k == 1 && strain > curve->peak_strain) continue;  // the peak state is in both
      if (k == 2 && strain < curve->peak_strain) continue;
      e.x.push_back(k == 0 ? 100 * strain : *s->sigma_bar);
      e.d.push_back(s->fit->dimension);
    }
    std::vector<double> distinct = e.x;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (distinct.size() < 3) {
      e.note = "fewer than three states with a D (" + std::to_string(distinct.size()) + ")";
      continue;
    }
    e.fit = analysis::fit_quadratic(e.x, e.d);
    e.x_min = distinct.front();
    e.x_max = distinct.back();
    for (int i = 0; i <= 200; ++i) {
      const double x = e.x_min + (e.x_max - e.x_min) * i / 200.0;
      const double paper = (e.paper[0] * x + e.paper[1]) * x + e.paper[2];
      e.max_difference = std::max(e.max_difference, std::abs((*e.fit)(x)-paper));
    }
  }
  return out;
}

std::optional<double> spearman_d_strain(const std::vector<StateResult>& states, long min_cracks, int* used) {
  std::map<double, double> d;
  for (const auto& s : states)
    if (s.fit && s.broken_bonds >= min_cracks) d.emplace(s.state.strain, s.fit->dimension);
  if (used) *used = static_cast<int>(d.size());
  if (d.size() < 3) return std::nullopt;
  std::vector<double> x, y;
  for (const auto& [e, v] : d) {
    x.push_back(e);
    y.push_back(v);
  }
  try {
    return analysis::spearman_rank_correlation(x, y);
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // D constant over the states
  }
}

std::optional<double> d_crosses_one(const std::vector<StateResult>& states) {
  std::map<double, double> d;
  for (const auto& s : states)
    if (s.fit) d.emplace(s.state.strain, s.fit->dimension);
  for (auto it = d.begin(); it != d.end(); ++it) {
    const auto nx = std::next(it);
    if (nx == d.end()) break;
    if (it->second < 1 && nx->second >= 1)
      return it->first + (1 - it->second) / (nx->second - it->second) * (nx->first - it->first);
  }
  return std::nullopt;
}

BondCheck check_broken_bonds(const dem::CrackRecord& rec, const LoadCurve& curve) {
  BondCheck b;
  if (curve.broken_bonds.empty()) return b;
  std::vector<long> steps;
  for (const auto& c : rec.cracks) steps.push_back(c.step);
  std::sort(steps.begin(), steps.end());
  for (std::size_t i = 0; i < curve.step.size(); ++i) {
    ++b.rows;
    const long n = static_cast<long>(std::upper_bound(steps.begin(), steps.end(), static_cast<long>(curve.step[i])) -
                                     steps.begin());
    if (n != static_cast<long>(curve.broken_bonds[i])) {
      if (b.mismatches++ == 0) {
        b.first_step = static_cast<long>(curve.step[i]);
        b.first_column = static_cast<long>(curve.broken_bonds[i]);
        b.first_record = n;
      }
    }
  }
  return b;
}

}  // namespace sedrock::cracks
