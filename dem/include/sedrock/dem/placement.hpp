// Random non-overlapping placement of grains in a box (random sequential addition, RSA).
// Plain RSA jams near 38% solid; the caller asks for a taller box (place_in_box does it for
// you when `grow_height` is set) so that the placement fraction stays well below that.
#pragma once
#include <array>
#include <vector>

#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/random.hpp"

namespace sedrock::dem {

struct PlacementOptions {
  int dimension = 3;
  int max_attempts_per_grain = 2000;   ///< RSA tries before giving up on one grain
  bool grow_height = true;             ///< extend the box's top so the solid fraction <= max
  double max_solid_fraction = 0.25;    ///< target placement fraction when growing
  /// Periodic axes of the box: centres anywhere in [lo, hi), overlaps tested through the boundary.
  std::array<bool, 3> periodic{false, false, false};
};

/// @brief Place grains with the given radii (m, largest first is best) in `box`, no overlaps,
/// not touching the walls. Returns the pack; its box is `box`, possibly grown upwards.
/// Throws InputError when the grains do not fit ("more grains than fit").
Pack place_random(const std::vector<double>& radii, Box box, Random& rng, const PlacementOptions& opt);

/// Solid fraction the radii would have in the box (3D volume or 2D area fraction).
double solid_fraction(const std::vector<double>& radii, const Box& box, int dimension);

}  // namespace sedrock::dem
