// Quadratic least squares with coefficient errors, and Spearman's rank correlation (GSL
// underneath; GSL stays out of this header). The straight line is fit_line in least_squares.hpp.
#pragma once
#include <vector>

namespace sedrock::analysis {

/// y = a x² + b x + c, with the standard errors of the coefficients.
struct QuadraticFit {
  double a = 0, b = 0, c = 0;
  double a_stderr = 0, b_stderr = 0, c_stderr = 0;  ///< from the residuals; 0 with 3 points (no freedom left)
  double r_squared = 0;
  int n = 0;
  double operator()(double x) const { return (a * x + b) * x + c; }
};

/// @brief Ordinary least-squares parabola through (x, y) (gsl_multifit_linear on 1, x, x²).
/// Throws std::invalid_argument on a size mismatch, fewer than 3 points, fewer than 3 distinct x,
/// or non-finite data.
QuadraticFit fit_quadratic(const std::vector<double>& x, const std::vector<double>& y);

/// @brief Spearman's rank correlation of x and y (ties share their mean rank; gsl_stats_spearman).
/// Throws std::invalid_argument on a size mismatch, fewer than 2 points, non-finite data, or a
/// constant x or y (the correlation is undefined).
double spearman_rank_correlation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sedrock::analysis
