// Fractal and damage measures of a crack set (Sec. IV, Eq. 20): the box-counting dimension D as
// the least-squares slope of log N(a) against log(1/a), with the local slopes between neighbouring
// sizes, and the damage parameter DP = n_f / n. The counts come from sedrock::voxel.
#pragma once
#include <vector>

namespace sedrock::analysis {

/// The box-counting fit over the sizes given.
struct BoxCountingFit {
  double dimension = 0;         ///< D = slope of log N against log(1/a)
  double dimension_stderr = 0;  ///< standard error of D from the residuals (0 with two sizes)
  double intercept = 0;         ///< of ln N = intercept + D ln(1/a) (a in the unit given)
  double r_squared = 0;
  int n = 0;                    ///< sizes used
  /// local_slopes[i]: ln(N[i+1]/N[i]) / ln(a[i]/a[i+1]), between sizes i and i+1 in the order given.
  std::vector<double> local_slopes;
};

/// @brief Fit D to the box counts N(a). Throws std::invalid_argument on a size mismatch, fewer
/// than two sizes, two equal sizes, or a size or count that is not positive and finite.
BoxCountingFit fit_box_counting(const std::vector<double>& box_sizes, const std::vector<double>& counts);

/// @brief Eq. 20: DP = n_f / n, the fraction of the bonds present at the start of loading that
/// have broken. Throws std::invalid_argument unless n > 0 and 0 <= n_f.
double damage_parameter(double broken_bonds, double bonds);

}  // namespace sedrock::analysis
