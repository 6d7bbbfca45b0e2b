#pragma once
/// @file value_checks.hpp
/// @brief The apps' checks of one numeric setting: a clear dem::InputError that names the field
/// (the config key or CLI flag) and the value, so that a bad input stops before any work.

#include <cmath>
#include <string>

#include "sedrock/dem/errors.hpp"

namespace sedrock::app {

/// `v` must be finite and > 0.
inline void require_positive(double v, const std::string& field) {
  if (!std::isfinite(v) || !(v > 0))
    throw dem::InputError("'" + field + "' must be finite and positive, got " + std::to_string(v));
}

/// `v` must be finite and >= 0.
inline void require_nonneg(double v, const std::string& field) {
  if (!std::isfinite(v) || v < 0)
    throw dem::InputError("'" + field + "' must be finite and >= 0, got " + std::to_string(v));
}

}  // namespace sedrock::app
