// Grains to voxels: a voxel is grain if its centre lies in at least one sphere (the paper's
// centre-in-solid convention; overlaps counted once), pore otherwise.
#pragma once
#include <vector>

#include "sedrock/voxel/geometry.hpp"
#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

/// @brief Label every voxel of `lattice` 1 (grain) whose centre is inside a sphere (|p−c| ≤ r,
/// exact double test, no rounding of centres or radii), 0 (pore) otherwise.
/// Work is per 8³ block over the spheres whose bounding box meets the block (found through a
/// uniform bin of the spheres), so it scales with the voxels touched, not spheres × voxels.
/// Parallel over blocks (TBB). Throws InputError on bad spheres (validate_spheres).
LabelGrid rasterize_spheres(const std::vector<Sphere>& spheres, const VoxelLattice& lattice);

}  // namespace sedrock::voxel
