// Test helper: a compacted-like random sphere pack built without DEM. Spheres with R ~ U[Rmin, Rmax]
// are placed at random in a periodic cube sized for a nominal solid fraction η = ΣV/L³ above
// jamming, then the harmonic overlap energy Σ(Ri+Rj−dij)² is minimised by relaxation: the result is
// an over-compressed random packing whose small overlaps stand in for compaction interpenetration.
// Images of the periodic spheres within a margin are added so the cube [0, L]³ has no walls.
#pragma once
#include <cstdint>
#include <vector>

#include "sedrock/voxel/geometry.hpp"

namespace sedrock::voxel::testing {

struct SyntheticPack {
  std::vector<Sphere> spheres;  ///< periodic spheres plus their images within the margin (m)
  double side_m = 0;            ///< L: the periodic cube [0, L]³
  Box3 domain;                  ///< [−margin, L + margin]³
  double mean_radius_m = 0;     ///< mean radius of the periodic spheres (R̄ of Eq. 16)
  double max_overlap_fraction = 0;  ///< largest (Ri+Rj−dij)/min(Ri,Rj) after relaxation
};

/// @param count        number of periodic spheres
/// @param solid_nominal η = Σ(4/3)πR³ / L³ (overlaps counted twice)
SyntheticPack make_compressed_pack(int count, double rmin_m, double rmax_m, double solid_nominal,
                                   std::uint64_t seed, double margin_m, int iterations = 3000);

}  // namespace sedrock::voxel::testing
