// Grain size distributions (radii in metres): uniform in R (the paper's), truncated normal,
// truncated log-normal, and a tabulated cumulative curve (a sieve analysis).
#pragma once
#include <string>
#include <vector>

#include "sedrock/dem/random.hpp"

namespace sedrock::dem {

enum class SizeLaw { Uniform, Normal, LogNormal, Table };

/// Basis of a tabulated cumulative curve: fraction by number of grains or by mass (sieves).
enum class CurveBasis { Number, Mass };

struct SizeDistribution {
  SizeLaw law = SizeLaw::Uniform;
  double r_min_m = 0.07e-3;   ///< lower truncation (all laws)
  double r_max_m = 0.13e-3;   ///< upper truncation (all laws)
  double mean_m = 0;          ///< Normal: mean radius
  double stddev_m = 0;        ///< Normal: standard deviation
  double median_m = 0;        ///< LogNormal: median radius
  double sigma_ln = 0;        ///< LogNormal: standard deviation of ln R
  std::vector<double> table_radius_m;  ///< Table: radii, increasing
  std::vector<double> table_cdf;       ///< Table: cumulative fraction at each radius, 0 .. 1
  CurveBasis table_basis = CurveBasis::Number;

  /// Check the parameters; throws InputError naming the field (e.g. "r_min_m > r_max_m").
  void validate() const;
  /// Draw one radius (m).
  double sample(Random& rng) const;
  /// Draw n radii.
  std::vector<double> sample(Random& rng, std::size_t n) const;
  /// Mean of R³ (m³), for solid volume estimates (numerical quadrature of the law).
  double mean_r3() const;
  std::string describe() const;
};

/// Quantiles of a set of radii (number basis): for the input/output size curve report.
std::vector<double> radius_quantiles(std::vector<double> radii, const std::vector<double>& q);

}  // namespace sedrock::dem
