// Spheres, boxes and the voxel lattice of a region: the small value types every voxel step shares.
// All lengths in metres.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace sedrock::voxel {

/// @brief One grain: centre (m) and radius (m). The voxel library's own sphere type (it does not
/// depend on sedrock::dem); apps convert a dem::Pack into a vector of these.
struct Sphere {
  std::array<double, 3> centre_m{0, 0, 0};
  double radius_m = 0;
};

/// @brief Axis-aligned box [lo, hi] in metres.
struct Box3 {
  std::array<double, 3> lo_m{0, 0, 0};
  std::array<double, 3> hi_m{0, 0, 0};
  double extent_m(int axis) const { return hi_m[axis] - lo_m[axis]; }
  bool contains(const Box3& other, double tolerance_m = 0) const;
};

/// @brief Region as x0,x1,y0,y1,z0,z1 (m), the order used on command lines and in summary.json.
Box3 box_from_region(const std::array<double, 6>& region_m);
std::array<double, 6> region_from_box(const Box3& box);

/// Hard limit on the voxels of one image: 2^31 (a clear error instead of an allocation failure).
inline constexpr std::int64_t kMaxVoxels = std::int64_t{1} << 31;

/// @brief The voxel lattice of a region: voxel (i,j,k) is the cube with lower corner
/// origin + (i,j,k)·h and centre origin + (i+½, j+½, k+½)·h; i in [0, dims[0]), etc.
struct VoxelLattice {
  std::array<double, 3> origin_m{0, 0, 0};  ///< lower corner of voxel (0,0,0) of the whole image
  double voxel_m = 0;                       ///< edge length h
  std::array<std::int64_t, 3> dims{0, 0, 0};
  /// A tile of a larger image (voxel/tiles.hpp): the whole image's index of this lattice's voxel
  /// (0,0,0); 0 for a whole image. Centres are computed from the whole image's index, so a tile's
  /// voxels are the whole image's to the bit.
  std::array<std::int64_t, 3> first{0, 0, 0};

  std::int64_t count() const { return dims[0] * dims[1] * dims[2]; }
  /// Centre of voxel index `i` (of this lattice) along `axis` (m).
  double centre_m(int axis, std::int64_t i) const {
    return origin_m[axis] + (static_cast<double>(first[axis] + i) + 0.5) * voxel_m;
  }
  /// The box actually covered (dims·h from the origin).
  Box3 covered_box() const;
};

/// @brief Lattice covering `region` at voxel size `voxel_m`. The number of voxels along each axis is
/// the region's extent divided by h, rounded to the nearest integer (at least 1); the covered region
/// is reported by covered_box(). Throws InputError on a NaN/infinite value, a non-positive voxel
/// size, an empty or inverted region, or more than `max_voxels` voxels (checked before any
/// allocation; a tiled image, never held at once, may pass a larger bound).
VoxelLattice make_lattice(const Box3& region, double voxel_m, std::int64_t max_voxels = kMaxVoxels);

/// @brief Check a sphere list: finite centres, finite positive radii. Throws InputError naming the
/// index of the first bad sphere.
void validate_spheres(const std::vector<Sphere>& spheres);

/// @brief Bounds of the spheres (centre ± r).
Box3 sphere_bounds(const std::vector<Sphere>& spheres);

/// @brief Mean radius of the spheres (m); 0 if empty.
double mean_radius_m(const std::vector<Sphere>& spheres);

}  // namespace sedrock::voxel
