// Stress-strain metrics of the compression test.
#include "sedrock/analysis/stress_strain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sedrock/analysis/least_squares.hpp"

namespace sedrock::analysis {

CompressionMetrics compression_metrics(const std::vector<double>& e1, const std::vector<double>& elat,
                                       const std::vector<double>& q, const std::vector<double>& s1, int peak_index) {
  const std::size_t n = e1.size();
  if (n == 0 || elat.size() != n || q.size() != n || s1.size() != n)
    throw std::invalid_argument("compression_metrics: empty or mismatched sample arrays");
  CompressionMetrics m;
  m.peak_found = peak_index >= 0 && std::size_t(peak_index) < n;
  int pk = peak_index;
  if (!m.peak_found) pk = int(std::max_element(q.begin(), q.end()) - q.begin());
  m.peak_index = pk;
  m.peak_deviator_pa = q[std::size_t(pk)];
  m.peak_sigma1_pa = s1[std::size_t(pk)];
  m.strain_at_peak = e1[std::size_t(pk)];
  std::vector<double> x, yq, yl;
  for (int k = 0; k <= pk; ++k) {
    const double r = q[std::size_t(k)] / m.peak_deviator_pa;
    if (r >= 0.25 && r <= 0.5) {
      x.push_back(e1[std::size_t(k)]);
      yq.push_back(q[std::size_t(k)]);
      yl.push_back(elat[std::size_t(k)]);
    }
  }
  if (x.size() < 2) throw std::invalid_argument("compression_metrics: fewer than 2 samples with 0.25 <= q/q_peak <= 0.5");
  const LineFit fe = fit_line(x, yq);
  const LineFit fl = fit_line(x, yl);
  m.youngs_modulus_pa = fe.slope;
  m.youngs_r2 = fe.r_squared;
  m.poisson_ratio = -fl.slope;
  m.fit_points = int(x.size());
  return m;
}

double strain_at_broken_fraction(const std::vector<double>& e1, const std::vector<double>& broken, double total,
                                 double fraction) {
  if (!(total > 0)) return -1;
  for (std::size_t k = 0; k < e1.size() && k < broken.size(); ++k)
    if (broken[k] / total >= fraction) return e1[k];
  return -1;
}

double broken_fraction_at(const std::vector<double>& e1, const std::vector<double>& broken, double total, double strain) {
  if (!(total > 0) || e1.empty() || strain > e1.back()) return -1;
  double f = 0;
  for (std::size_t k = 0; k < e1.size() && k < broken.size(); ++k)
    if (e1[k] <= strain) f = broken[k] / total;
  return f;
}

double value_at_strain(const std::vector<double>& e1, const std::vector<double>& v, double e) {
  if (e1.size() != v.size()) throw std::invalid_argument("value_at_strain: strain and value differ in length");
  if (e1.empty() || e > e1.back() * (1 + 1e-9)) return std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < e1.size(); ++i) {
    if (e1[i] < e) continue;
    if (i == 0 || e1[i] == e1[i - 1]) return v[i];
    const double t = (e - e1[i - 1]) / (e1[i] - e1[i - 1]);
    return v[i - 1] + t * (v[i] - v[i - 1]);
  }
  return v.back();
}

std::vector<double> sigma_bar_at_paper_strains(const std::vector<double>& e1, const std::vector<double>& s1) {
  if (e1.size() != s1.size()) throw std::invalid_argument("sigma_bar_at_paper_strains: strain and stress differ in length");
  const double peak = s1.empty() ? 0 : *std::max_element(s1.begin(), s1.end());
  if (!(peak > 0)) throw std::invalid_argument("sigma_bar_at_paper_strains: sigma1 is nowhere positive");
  std::vector<double> out;
  for (double e : kPaperStrains) out.push_back(value_at_strain(e1, s1, e) / peak);
  return out;
}

double principal_axis_angle_deg(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3 || y.size() != n) throw std::invalid_argument("principal_axis_angle_deg: needs at least 3 points");
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= double(n);
  my /= double(n);
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    syy += (y[k] - my) * (y[k] - my);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  // Major axis direction θ from the x axis: tan 2θ = 2 sxy / (sxx − syy).
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const double from_y = std::abs(90.0 - std::abs(theta * 180.0 / M_PI));
  return std::min(from_y, 180.0 - from_y);
}

}  // namespace sedrock::analysis
