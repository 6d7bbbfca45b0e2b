// VTK XML image data (.vti) of a voxel field for ParaView: the labels and, where given, a vector
// field per voxel (the flow solver's velocity), as cell data on the voxel lattice.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

/// @brief Write `volume`'s labels (cell array "labels", UInt8) and, when `vectors` holds three
/// floats per voxel (x fastest), the cell array `vectors_name` (Float32, 3 components) to `path` as
/// VTK XML ImageData: origin the lattice's lower corner, spacing h, appended raw little-endian data
/// with 64-bit block headers. Written to `path.tmp` and renamed. Throws IoError (or InputError for a
/// vector field of the wrong size).
void write_vti(const std::string& path, const LabelVolume& volume, const std::vector<float>& vectors = {},
               const std::string& vectors_name = "velocity");

}  // namespace sedrock::voxel
