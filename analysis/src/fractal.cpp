// Box-counting dimension from N(a) (through fit_line) and the damage parameter of Eq. 20.
#include "sedrock/analysis/fractal.hpp"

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

double damage_parameter(double broken_bonds, double bonds) {
  if (!(bonds > 0) || !std::isfinite(bonds)) throw std::invalid_argument("damage_parameter: the bond count must be positive");
  if (!(broken_bonds >= 0) || !std::isfinite(broken_bonds))
    throw std::invalid_argument("damage_parameter: the broken-bond count must be >= 0");
  return broken_bonds / bonds;
}

}  // namespace sedrock::analysis
