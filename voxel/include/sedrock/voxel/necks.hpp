// The cement neck between two grains in a label image: the solid cross-section (grain or cement)
// that joins them, measured in the plane between them. sedrock-reconstruct's triaxial stage turns
// each neck into a bond whose area is this cross-section (docs/physics-choices.md, "Cement bonds").
#pragma once
#include <vector>

#include "sedrock/voxel/geometry.hpp"
#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

/// The neck of a pair, in the plane normal to the line of centres through the point of equal power
/// distance (the radical plane; for a pair apart, the point that splits the gap by their radii).
struct Neck {
  bool bridged = false;      ///< the line of centres meets solid (grain or cement) in the plane
  double area_m2 = 0;        ///< the solid region star-shaped about the line of centres (m²)
  double cement_area_m2 = 0; ///< of which cement voxels (m²)
  double grain_area_m2 = 0;  ///< of which grain voxels (the overlap disk of interpenetrating grains)
};

/// @brief Measure the neck between spheres `a` and `b` in `volume`. The plane is sampled along
/// `rays` rays from the line of centres, in steps of half a voxel, out to min(Ra, Rb); a ray ends at
/// its first sample that is pore or clay (clay carries no load), outside the image, or inside one of
/// `others` (a third grain touching the pair). Throws InputError for a pair with coincident centres,
/// a non-positive radius or fewer than 8 rays.
Neck measure_neck(const LabelVolume& volume, const Sphere& a, const Sphere& b, const std::vector<Sphere>& others,
                  int rays = 64);

}  // namespace sedrock::voxel
