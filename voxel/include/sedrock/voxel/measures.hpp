// Pore-space measures on a dense label volume: porosity, profiles, connected porosity, specific
// surface. "Pore" is label 0; grain, cement and clay are all solid for these measures.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

/// @brief Fraction of voxels with label `label` (in [0, 1]).
double label_fraction(const LabelVolume& volume, Label label);

/// @brief Porosity: fraction of pore voxels (label 0) in the volume, in [0, 1].
double porosity(const LabelVolume& volume);

/// @brief Porosity of each slice normal to `axis` (0 x, 1 y, 2 z): dims[axis] values in [0, 1].
std::vector<double> porosity_profile(const LabelVolume& volume, int axis);

/// @brief Connected porosity along `axis`: the fraction of the bulk volume made of pore voxels
/// connected, through face-sharing pore voxels (6-connectivity), to both faces of the volume normal
/// to `axis`. In [0, porosity].
double connected_porosity(const LabelVolume& volume, int axis);

/// @brief Specific surface of the pore space per bulk volume (1/m). Counts the voxel faces
/// between a pore and a solid voxel inside the volume (faces on the volume's own boundary are not
/// counted), times h², and multiplies by 2/3: for an isotropic surface a voxel staircase has on
/// average 3/2 the true area (the mean of |nx|+|ny|+|nz| over directions is 3/2), so the raw face
/// count overestimates by that factor. Divided by the bulk volume N·h³.
double specific_surface_per_m(const LabelVolume& volume);

/// @brief specific_surface_per_m from its face count: `faces` pore–solid faces among `voxels`
/// voxels of edge `voxel_m` (1/m; 0 for no voxels).
double specific_surface_from_faces(std::int64_t faces, std::int64_t voxels, double voxel_m);
/// @brief Raw count of pore–solid voxel faces inside the volume (no correction).
std::int64_t pore_solid_face_count(const LabelVolume& volume);

}  // namespace sedrock::voxel
