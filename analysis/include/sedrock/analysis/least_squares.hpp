// Least-squares fits (GSL underneath; GSL stays out of this header).
#pragma once
#include <vector>

namespace sedrock::analysis {

/// Result of a straight-line fit y = intercept + slope * x.
struct LineFit {
  double intercept = 0;
  double slope = 0;
  double slope_stderr = 0;      ///< standard error of the slope from the residuals
  double r_squared = 0;         ///< coefficient of determination
  int n = 0;                    ///< number of points used
};

/// @brief Ordinary least-squares line through (x, y). Needs at least two distinct x.
/// Throws std::invalid_argument on size mismatch, fewer than 2 points or non-finite data.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

/// @brief Mean and sample standard deviation.
struct MeanStd {
  double mean = 0;
  double stddev = 0;
};
MeanStd mean_std(const std::vector<double>& v);

}  // namespace sedrock::analysis
