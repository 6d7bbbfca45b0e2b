// Fractal and damage measures of a crack set (Sec. IV, Eq. 20): the box-counting dimension D as
// the least-squares slope of log N(a) against log(1/a), with the local slopes between neighbouring
// sizes, and the damage parameter DP = n_f / n. The counts come from sedrock::voxel.
#pragma once
#include <optional>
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

/// A scaling range: consecutive sizes over which N(a) is one power law (issue 19).
struct ScalingRange {
  std::size_t first = 0, last = 0;  ///< indices (inclusive) into the sizes given, first the largest
  double a_large = 0, a_small = 0;  ///< its largest and smallest box size
  double decades = 0;               ///< log10(a_large / a_small)
  double max_deviation = 0;         ///< largest |local slope − D| inside it
  BoxCountingFit fit;               ///< D over it
};

/// @brief The scaling range that the local slopes show: the widest run of consecutive sizes, all
/// `usable`, whose local slopes all lie within `tolerance` of the least-squares D over the run and
/// which spans at least `min_decades` (log10 of its largest over its smallest size); between runs
/// of equal width, the one with the smaller largest deviation. `a` strictly decreasing. nullopt
/// when no run qualifies (the counts are no power law over that span). Throws
/// std::invalid_argument on mismatched lengths, sizes not decreasing, a usable count <= 0, or a
/// tolerance or span that is negative or not finite.
std::optional<ScalingRange> find_scaling_range(const std::vector<double>& a, const std::vector<double>& n,
                                               const std::vector<bool>& usable, double tolerance, double min_decades);

/// @brief Eq. 20: DP = n_f / n, the fraction of the bonds present at the start of loading that
/// have broken. Throws std::invalid_argument unless n > 0 and 0 <= n_f.
double damage_parameter(double broken_bonds, double bonds);

}  // namespace sedrock::analysis
