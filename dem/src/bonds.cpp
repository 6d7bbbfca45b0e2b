// Seeded Gaussian bond strengths.
#include "sedrock/dem/bonds.hpp"

#include <cmath>
#include <string>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/random.hpp"

namespace sedrock::dem {

void check_bond_strengths(const BondStrengths& s) {
  auto check = [](double v, const char* field, bool positive) {
    if (!std::isfinite(v) || v < 0 || (positive && v == 0))
      throw InputError(std::string("'") + field + "' must be finite and " + (positive ? "> 0" : ">= 0") +
                       ", got " + std::to_string(v));
  };
  check(s.normal_mean_pa, "normal_strength_mean_pa", true);
  check(s.normal_sd_pa, "normal_strength_sd_pa", false);
  check(s.shear_mean_pa, "shear_strength_mean_pa", true);
  check(s.shear_sd_pa, "shear_strength_sd_pa", false);
}

std::vector<std::pair<double, double>> draw_bond_strengths(const BondStrengths& s, std::uint64_t seed,
                                                           std::size_t n, long* redraws) {
  check_bond_strengths(s);
  Random rng(seed);
  long redrawn = 0;
  auto draw = [&](double mean, double sd) {
    for (;;) {
      const double v = mean + sd * rng.normal();
      if (v > 0) return v;
      ++redrawn;
    }
  };
  std::vector<std::pair<double, double>> out(n);
  for (auto& p : out) {
    p.first = draw(s.normal_mean_pa, s.normal_sd_pa);
    p.second = draw(s.shear_mean_pa, s.shear_sd_pa);
  }
  if (redraws) *redraws = redrawn;
  return out;
}

}  // namespace sedrock::dem
