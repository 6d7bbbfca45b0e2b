// Straight-line least squares and sample statistics through GSL.
#include "sedrock/analysis/least_squares.hpp"

#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <stdexcept>

namespace sedrock::analysis {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
  if (x.size() < 2) throw std::invalid_argument("fit_line: needs at least two points");
  for (size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("fit_line: non-finite data at index " + std::to_string(i));
  double c0, c1, cov00, cov01, cov11, sumsq;
  const int rc = gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01,
                                &cov11, &sumsq);
  if (rc != 0 || !std::isfinite(c1)) throw std::invalid_argument("fit_line: degenerate x values");
  LineFit f;
  f.intercept = c0;
  f.slope = c1;
  f.n = static_cast<int>(x.size());
  f.slope_stderr = x.size() > 2 ? std::sqrt(cov11 * sumsq / double(x.size() - 2)) : 0.0;
  const double ymean = gsl_stats_mean(y.data(), 1, y.size());
  double sstot = 0;
  for (double v : y) sstot += (v - ymean) * (v - ymean);
  f.r_squared = sstot > 0 ? 1.0 - sumsq / sstot : 1.0;
  return f;
}

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  if (v.empty()) return m;
  m.mean = gsl_stats_mean(v.data(), 1, v.size());
  m.stddev = v.size() > 1 ? gsl_stats_sd_m(v.data(), 1, v.size(), m.mean) : 0.0;
  return m;
}

}  // namespace sedrock::analysis
