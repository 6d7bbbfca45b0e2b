// Checks and small helpers the parts of System share (system*.cpp); private to the dem library.
#pragma once
#include <cmath>
#include <string>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/vec.hpp"

namespace sedrock::dem::detail {

/// Throws InputError naming `field` unless `v` is finite and > 0.
inline void require_finite_positive(double v, const char* field) {
  if (!std::isfinite(v) || !(v > 0))
    throw InputError(std::string("'") + field + "' must be finite and positive, got " + std::to_string(v));
}
/// Throws InputError naming `field` unless `v` is finite and >= 0.
inline void require_finite_nonneg(double v, const char* field) {
  if (!std::isfinite(v) || v < 0)
    throw InputError(std::string("'") + field + "' must be finite and >= 0, got " + std::to_string(v));
}
/// Local damping (PFC): each component of F reduced by c |F_a| sign(v_a).
inline Vec3 locally_damped(const Vec3& f, const Vec3& v, double c) {
  Vec3 out;
  for (int a = 0; a < 3; ++a) out[a] = f[a] - c * std::abs(f[a]) * (v[a] > 0 ? 1.0 : v[a] < 0 ? -1.0 : 0.0);
  return out;
}

}  // namespace sedrock::dem::detail
