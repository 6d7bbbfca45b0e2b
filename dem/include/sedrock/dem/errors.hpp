// Typed exceptions of the DEM library. Library code never exits: it throws these with a message
// that names the offending field (and file line where there is one).
#pragma once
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

}  // namespace sedrock::dem
