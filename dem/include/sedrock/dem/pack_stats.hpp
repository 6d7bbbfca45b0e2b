// Geometric statistics of a pack: contacts (coordination), overlaps and the volume lost to
// interpenetration (the paper treats it as dissolved), the bulk height, the size curve.
#pragma once
#include <vector>

#include "sedrock/dem/pack.hpp"

namespace sedrock::dem {

struct OverlapStats {
  long contacts = 0;               ///< overlapping grain pairs
  double coordination = 0;         ///< 2 contacts / grains
  double max_overlap_m = 0;
  double mean_overlap_m = 0;
  double lens_volume_m3 = 0;       ///< Σ lens volumes (3D) or lens areas × 1 m (2D)
  double grain_volume_m3 = 0;      ///< Σ sphere volumes (2D: disk areas × 1 m)
  double overlap_volume_fraction() const { return grain_volume_m3 > 0 ? lens_volume_m3 / grain_volume_m3 : 0; }
};

/// @brief Overlap statistics over all grain pairs (cell grid, O(N)). `contact_tolerance_m`
/// counts pairs closer than r_i + r_j + tolerance as contacts (overlap statistics use true overlaps).
/// On a periodic pack, pairs across the boundary count once (through the grains' images).
OverlapStats overlap_stats(const Pack& pack, double contact_tolerance_m = 0.0);

/// Volume of the lens shared by spheres of radii a, b at centre distance d (m³); 0 if apart.
double lens_volume(double a, double b, double d);
/// Area of the lens shared by disks of radii a, b at distance d (m²).
double lens_area(double a, double b, double d);

/// Top of the pack along the vertical axis: max(z + r) (2D: max(y + r)).
double pack_top(const Pack& pack);

/// @brief Solid fraction of a 3D pack in horizontal slabs of thickness `bin_m` over the box
/// footprint, from z = box.lo.z up to pack_top: exact sphere–slab volumes (overlaps counted
/// twice). Element k is the slab [lo + k bin, lo + (k+1) bin).
std::vector<double> solid_fraction_profile_z(const Pack& pack, double bin_m);

/// @brief The surface of the bulk of a 3D pack: coming down from the top, the first height where
/// the solid fraction of `bin_m` slabs reaches half the bulk value (the median of the slabs between
/// 20% and 80% of the height), interpolated linearly between slab centres. The loose skin of
/// isolated grains above it (and the top grain, which sets pack_top) is not counted.
/// Throws InputError for a 2D pack, a pack lower than 10 slabs or `bin_m` <= 0.
double pack_top_half_density(const Pack& pack, double bin_m);

/// @brief The grains of a pack with periodic axes plus their images: every grain within its radius
/// of a periodic face is repeated one period across it (and across the corner of two such faces),
/// so that anything measured in a window of the box sees the grains that straddle the boundary.
/// `original` (if given) receives, per returned grain, the index of the grain it copies. With
/// `margin_m` > 0, grains within r + margin of a face are imaged (pair searches: a margin of the
/// largest radius images both grains of every touching pair across a face). A pack with no
/// periodic axis is returned as is.
Pack with_periodic_images(const Pack& pack, std::vector<int>* original = nullptr, double margin_m = 0.0);

/// Radii of a pack.
std::vector<double> radii(const Pack& pack);

}  // namespace sedrock::dem
