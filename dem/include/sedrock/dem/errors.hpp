// Typed exceptions of the DEM library. Library code never exits: it throws these with a message
// that names the offending field (and file line where there is one).
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sedrock::dem {

/// Bad user input: a value out of range, a malformed file, an unknown key.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A simulation that cannot go on (time step above the stability limit, NaN state, ...).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A number for an error message, 4 significant digits ("6.196e-06", not to_string's "0.000006").
inline std::string format_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace sedrock::dem
