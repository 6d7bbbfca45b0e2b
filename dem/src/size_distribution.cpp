// Sampling of grain size distributions by inverse transform or rejection.
#include "sedrock/dem/size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sedrock/dem/errors.hpp"

namespace sedrock::dem {

namespace {
void finite_pos(double v, const char* name) {
  if (!std::isfinite(v) || !(v > 0))
    throw InputError(std::string("size distribution: '") + name + "' must be finite and positive");
}

/// Table in number basis: cdf by number at each radius (converts a mass-basis table).
void number_basis(const SizeDistribution& d, std::vector<double>& cdf) {
  const auto& r = d.table_radius_m;
  cdf = d.table_cdf;
  if (d.table_basis == CurveBasis::Number) return;
  // Within bin k radii are uniform by number; the bin's mass share is w_k ∝ n_k <R³>_k.
  std::vector<double> nk(r.size(), 0.0);
  double tot = 0;
  for (std::size_t k = 1; k < r.size(); ++k) {
    const double a = r[k - 1], b = r[k];
    const double mean_r3 = (b - a) > 0 ? (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a)) : a * a * a;
    nk[k] = (d.table_cdf[k] - d.table_cdf[k - 1]) / mean_r3;
    tot += nk[k];
  }
  cdf[0] = 0;
  for (std::size_t k = 1; k < r.size(); ++k) cdf[k] = cdf[k - 1] + nk[k] / tot;
}
}  // namespace

void SizeDistribution::validate() const {
  finite_pos(r_min_m, "r_min_m");
  finite_pos(r_max_m, "r_max_m");
  if (r_min_m > r_max_m) throw InputError("size distribution: r_min_m > r_max_m");
  switch (law) {
    case SizeLaw::Uniform: break;
    case SizeLaw::Normal:
      finite_pos(mean_m, "mean_m");
      finite_pos(stddev_m, "stddev_m");
      break;
    case SizeLaw::LogNormal:
      finite_pos(median_m, "median_m");
      finite_pos(sigma_ln, "sigma_ln");
      break;
    case SizeLaw::Table: {
      if (table_radius_m.size() < 2 || table_radius_m.size() != table_cdf.size())
        throw InputError("size distribution: 'table_radius_m' and 'table_cdf' need >= 2 equal-length entries");
      for (std::size_t k = 0; k < table_radius_m.size(); ++k) {
        finite_pos(table_radius_m[k], "table_radius_m");
        if (!std::isfinite(table_cdf[k]) || table_cdf[k] < 0 || table_cdf[k] > 1)
          throw InputError("size distribution: 'table_cdf' values must lie in [0, 1]");
        if (k && (table_radius_m[k] <= table_radius_m[k - 1] || table_cdf[k] < table_cdf[k - 1]))
          throw InputError("size distribution: table must increase in radius and not decrease in cdf");
      }
      if (table_cdf.front() != 0 || table_cdf.back() != 1)
        throw InputError("size distribution: 'table_cdf' must start at 0 and end at 1");
      break;
    }
  }
}

double SizeDistribution::sample(Random& rng) const {
  switch (law) {
    case SizeLaw::Uniform: return rng.uniform(r_min_m, r_max_m);
    case SizeLaw::Normal:
    case SizeLaw::LogNormal:
      for (int tries = 0; tries < 100000; ++tries) {
        const double z = rng.normal();
        const double r = law == SizeLaw::Normal ? mean_m + stddev_m * z : median_m * std::exp(sigma_ln * z);
        if (r >= r_min_m && r <= r_max_m) return r;
      }
      throw InputError("size distribution: truncation [r_min_m, r_max_m] holds almost no probability");
    case SizeLaw::Table: {
      std::vector<double> cdf;
      number_basis(*this, cdf);
      const double u = rng.uniform();
      std::size_t k = std::size_t(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
      k = std::clamp<std::size_t>(k, 1, cdf.size() - 1);
      const double f = cdf[k] > cdf[k - 1] ? (u - cdf[k - 1]) / (cdf[k] - cdf[k - 1]) : 0.5;
      const double r = table_radius_m[k - 1] + f * (table_radius_m[k] - table_radius_m[k - 1]);
      return std::clamp(r, r_min_m, r_max_m);
    }
  }
  return r_min_m;
}

std::vector<double> SizeDistribution::sample(Random& rng, std::size_t n) const {
  std::vector<double> out(n);
  for (auto& r : out) r = sample(rng);
  return out;
}

double SizeDistribution::mean_r3() const {
  // Monte Carlo with a fixed seed is enough for volume estimates (1e-3 relative).
  Random rng(12345);
  double s = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double r = sample(rng);
    s += r * r * r;
  }
  return s / n;
}

std::string SizeDistribution::describe() const {
  std::ostringstream o;
  switch (law) {
    case SizeLaw::Uniform: o << "uniform R in [" << r_min_m << ", " << r_max_m << "] m"; break;
    case SizeLaw::Normal: o << "normal R, mean " << mean_m << " m, sd " << stddev_m << " m"; break;
    case SizeLaw::LogNormal: o << "log-normal R, median " << median_m << " m, sigma_ln " << sigma_ln; break;
    case SizeLaw::Table: o << "tabulated cumulative curve (" << table_radius_m.size() << " points)"; break;
  }
  return o.str();
}

std::vector<double> radius_quantiles(std::vector<double> radii, const std::vector<double>& q) {
  std::vector<double> out;
  if (radii.empty()) return out;
  std::sort(radii.begin(), radii.end());
  for (double p : q) {
    const double pos = p * double(radii.size() - 1);
    const std::size_t k = std::size_t(pos);
    const double f = pos - double(k);
    out.push_back(k + 1 < radii.size() ? radii[k] * (1 - f) + radii[k + 1] * f : radii.back());
  }
  return out;
}

}  // namespace sedrock::dem
