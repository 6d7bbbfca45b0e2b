// Typed exceptions of the voxel library. Library code never exits: it throws these with a message
// that names the offending field.
#pragma once
#include <stdexcept>
#include <string>

namespace sedrock::voxel {

/// Bad input: a region outside the pack, a NaN parameter, too many voxels, an unreachable target.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file could not be written or read (TIFF, VDB, PNG).
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sedrock::voxel
