// Authigenic clay (Sec. III.C, Fig. 12): pore-lining flakes on grain surfaces (none at grain
// contacts), oriented normal or parallel to the surface, and pore-filling flakes or aggregates with
// no alignment. Clay only replaces pore voxels; amounts are fractions of the bulk volume; seeded.
#pragma once
#include <cstdint>
#include <vector>

#include "sedrock/voxel/geometry.hpp"
#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

enum class FlakeOrientation { normal, parallel };

/// @brief Clay model. A flake is a thin rectangular plate length × width × thickness (m); on a
/// lattice it is the set of voxel centres within the plate, its half-thickness at least the
/// standard digital plane's (|n|₁·h/2) so that no flake has holes.
/// Largest aggregate (book) of flakes: a kaolinite book holds tens to hundreds of plates, and
/// every flake of an aggregate is tried in the aggregate's small sphere, so a larger one only spins.
inline constexpr int kMaxFlakesPerAggregate = 1000;

struct ClayParams {
  double lining_fraction = 0;    ///< pore-lining clay, fraction of the bulk volume in [0, 1]
  double filling_fraction = 0;   ///< pore-filling clay, fraction of the bulk volume in [0, 1]
  double flake_length_m = 20e-6;
  double flake_width_m = 10e-6;
  double flake_thickness_m = 2e-6;
  FlakeOrientation lining_orientation = FlakeOrientation::normal;
  int flakes_per_aggregate = 1;      ///< filling: 1 = single flakes; more = aggregates (books), at most kMaxFlakesPerAggregate
  double aggregate_radius_m = 15e-6; ///< filling: flake centres drawn within this radius
  double contact_exclusion_m = -1;   ///< no lining where another grain's surface is this close; <0: flake length
  std::uint64_t seed = 1;
};

struct ClayStats {
  std::int64_t lining_voxels = 0;
  std::int64_t filling_voxels = 0;
  std::int64_t flakes = 0;
};

/// @brief Check the parameters (finite, fractions in [0, 1], positive sizes). Throws InputError.
void validate_clay_params(const ClayParams& p);

/// @brief Add clay (label 3) to the pore voxels of `grid`: first lining, then filling, each until
/// exactly round(fraction·N) voxels are clay. Lining flakes start at a random point of a grain
/// surface (grains drawn with probability ∝ R², the point uniform on the sphere), rejected if it
/// lies in another grain or within contact_exclusion of one; the flake's base is the first pore
/// voxel outward along the normal (through any cement). Filling: at random pore voxels, random
/// orientations. Throws InputError if the pore space cannot hold the amount or sites run out.
ClayStats apply_clay(LabelGrid& grid, const std::vector<Sphere>& spheres, const ClayParams& params);

}  // namespace sedrock::voxel
