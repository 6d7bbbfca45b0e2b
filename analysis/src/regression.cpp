// Quadratic least squares (gsl_multifit_linear) and Spearman's rank correlation (gsl_stats_spearman).
#include "sedrock/analysis/regression.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace sedrock::analysis {

namespace {
void check_xy(const std::vector<double>& x, const std::vector<double>& y, std::size_t min_n, const char* who) {
  if (x.size() != y.size()) throw std::invalid_argument(std::string(who) + ": x and y differ in length");
  if (x.size() < min_n)
    throw std::invalid_argument(std::string(who) + ": needs at least " + std::to_string(min_n) + " points");
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument(std::string(who) + ": non-finite data at index " + std::to_string(i));
}
}  // namespace

QuadraticFit fit_quadratic(const std::vector<double>& x, const std::vector<double>& y) {
  check_xy(x, y, 3, "fit_quadratic");
  if (std::set<double>(x.begin(), x.end()).size() < 3)
    throw std::invalid_argument("fit_quadratic: needs at least 3 distinct x values");
  const std::size_t n = x.size();
  gsl_matrix* X = gsl_matrix_alloc(n, 3);
  gsl_vector* Y = gsl_vector_alloc(n);
  gsl_vector* coef = gsl_vector_alloc(3);
  gsl_matrix* cov = gsl_matrix_alloc(3, 3);
  gsl_multifit_linear_workspace* work = gsl_multifit_linear_alloc(n, 3);
  for (std::size_t i = 0; i < n; ++i) {
    gsl_matrix_set(X, i, 0, 1.0);
    gsl_matrix_set(X, i, 1, x[i]);
    gsl_matrix_set(X, i, 2, x[i] * x[i]);
    gsl_vector_set(Y, i, y[i]);
  }
  double chisq = 0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  const int rc = gsl_multifit_linear(X, Y, coef, cov, &chisq, work);
  gsl_set_error_handler(old);
  QuadraticFit f;
  f.n = static_cast<int>(n);
  f.c = gsl_vector_get(coef, 0);
  f.b = gsl_vector_get(coef, 1);
  f.a = gsl_vector_get(coef, 2);
  // gsl_multifit_linear scales cov by chisq / (n - 3); with n = 3 there is no residual freedom.
  if (n > 3) {
    f.c_stderr = std::sqrt(gsl_matrix_get(cov, 0, 0));
    f.b_stderr = std::sqrt(gsl_matrix_get(cov, 1, 1));
    f.a_stderr = std::sqrt(gsl_matrix_get(cov, 2, 2));
  }
  gsl_multifit_linear_free(work);
  gsl_matrix_free(cov);
  gsl_vector_free(coef);
  gsl_vector_free(Y);
  gsl_matrix_free(X);
  if (rc != 0 || !std::isfinite(f.a) || !std::isfinite(f.b) || !std::isfinite(f.c))
    throw std::invalid_argument("fit_quadratic: the least-squares problem is degenerate");
  const double ymean = gsl_stats_mean(y.data(), 1, n);
  double sstot = 0;
  for (double v : y) sstot += (v - ymean) * (v - ymean);
  f.r_squared = sstot > 0 ? 1.0 - chisq / sstot : 1.0;
  return f;
}

double spearman_rank_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  check_xy(x, y, 2, "spearman_rank_correlation");
  if (std::all_of(x.begin(), x.end(), [&](double v) { return v == x[0]; }) ||
      std::all_of(y.begin(), y.end(), [&](double v) { return v == y[0]; }))
    throw std::invalid_argument("spearman_rank_correlation: a constant variable has no rank correlation");
  std::vector<double> work(2 * x.size());
  return gsl_stats_spearman(x.data(), 1, y.data(), 1, x.size(), work.data());
}

}  // namespace sedrock::analysis
