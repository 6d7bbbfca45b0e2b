// A seeded random stream with platform-independent draws (std:: distributions are
// implementation-defined; these are not), so a seed reproduces a pack on any machine.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

namespace sedrock::dem {

class Random {
 public:
  explicit Random(std::uint64_t seed) : eng_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return double(eng_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal (Box-Muller, one value per call).
  double normal() {
    double u1 = uniform();
    while (u1 <= 0) u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  std::mt19937_64& engine() { return eng_; }

 private:
  std::mt19937_64 eng_;
};

}  // namespace sedrock::dem
