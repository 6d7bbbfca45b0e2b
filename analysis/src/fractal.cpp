// Box-counting dimension from N(a) (through fit_line) and the damage parameter of Eq. 20.
#include "sedrock/analysis/fractal.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sedrock/analysis/least_squares.hpp"

namespace sedrock::analysis {

BoxCountingFit fit_box_counting(const std::vector<double>& a, const std::vector<double>& n) {
  if (a.size() != n.size()) throw std::invalid_argument("fit_box_counting: sizes and counts differ in length");
  if (a.size() < 2) throw std::invalid_argument("fit_box_counting: needs at least two box sizes");
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] > 0) || !std::isfinite(a[i]))
      throw std::invalid_argument("fit_box_counting: box size " + std::to_string(i) + " is not positive");
    if (!(n[i] > 0) || !std::isfinite(n[i]))
      throw std::invalid_argument("fit_box_counting: count " + std::to_string(i) + " is not positive");
    lx.push_back(-std::log(a[i]));
    ly.push_back(std::log(n[i]));
  }
  BoxCountingFit f;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (a[i] == a[i + 1]) throw std::invalid_argument("fit_box_counting: two neighbouring box sizes are equal");
    f.local_slopes.push_back((ly[i + 1] - ly[i]) / (lx[i + 1] - lx[i]));
  }
  const LineFit line = fit_line(lx, ly);
  f.dimension = line.slope;
  f.dimension_stderr = line.slope_stderr;
  f.intercept = line.intercept;
  f.r_squared = line.r_squared;
  f.n = line.n;
  return f;
}

std::optional<ScalingRange> find_scaling_range(const std::vector<double>& a, const std::vector<double>& n,
                                               const std::vector<bool>& usable, double tolerance, double min_decades) {
  if (a.size() != n.size() || a.size() != usable.size())
    throw std::invalid_argument("find_scaling_range: sizes, counts and usable flags differ in length");
  if (!(tolerance >= 0) || !std::isfinite(tolerance) || !(min_decades >= 0) || !std::isfinite(min_decades))
    throw std::invalid_argument("find_scaling_range: tolerance and min_decades must be finite and >= 0");
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] > 0) || !std::isfinite(a[i])) throw std::invalid_argument("find_scaling_range: a box size is not positive");
    if (i > 0 && !(a[i] < a[i - 1])) throw std::invalid_argument("find_scaling_range: box sizes must decrease");
    if (usable[i] && !(n[i] > 0 && std::isfinite(n[i])))
      throw std::invalid_argument("find_scaling_range: a usable count is not positive");
  }
  std::optional<ScalingRange> best;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!usable[i]) continue;
    if (i + 1 >= a.size() || !usable[i + 1]) continue;
    for (std::size_t j = i + 2; j < a.size(); ++j) {  // at least three sizes: two local slopes
      if (!usable[j]) break;  // a run is consecutive usable sizes
      const double decades = std::log10(a[i] / a[j]);
      if (decades < min_decades * (1 - 1e-12)) continue;
      const std::vector<double> aa(a.begin() + long(i), a.begin() + long(j) + 1), nn(n.begin() + long(i), n.begin() + long(j) + 1);
      const BoxCountingFit f = fit_box_counting(aa, nn);
      double dev = 0;
      for (double s : f.local_slopes) dev = std::max(dev, std::abs(s - f.dimension));
      if (dev > tolerance) continue;
      const bool wider = !best || decades > best->decades * (1 + 1e-12);
      const bool as_wide = best && std::abs(decades - best->decades) <= 1e-12 * best->decades;
      if (wider || (as_wide && dev < best->max_deviation)) best = ScalingRange{i, j, a[i], a[j], decades, dev, f};
    }
  }
  return best;
}

double damage_parameter(double broken_bonds, double bonds) {
  if (!(bonds > 0) || !std::isfinite(bonds)) throw std::invalid_argument("damage_parameter: the bond count must be positive");
  if (!(broken_bonds >= 0) || !std::isfinite(broken_bonds))
    throw std::invalid_argument("damage_parameter: the broken-bond count must be >= 0");
  return broken_bonds / bonds;
}

}  // namespace sedrock::analysis
