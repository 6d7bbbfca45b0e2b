// Planar walls: geometry and motion only; their contacts are evaluated by the grains' contact law
// (contact_models.hpp) with the wall's own constants.
#pragma once
#include <array>
#include <vector>

#include "sedrock/dem/contact_models.hpp"
#include "sedrock/dem/vec.hpp"

namespace sedrock::dem {

enum class WallMode {
  Fixed,     ///< does not move
  Velocity,  ///< moves at a prescribed velocity
  Servo      ///< normal velocity set each step to drive the wall stress to a target
};

/// An infinite plane {x : (x - point)·normal = 0}; particles live on the side the normal points to.
/// Values in solver units (see System for SI accessors).
struct Wall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit, pointing into the domain
  Vec3 velocity = Vec3::Zero();
  WallMode mode = WallMode::Fixed;
  LawParams contact;            ///< the contact law's grain-wall constants (the wall's own friction)
  // Servo control: v = clamp(gain (σ_target - σ), ±max_speed) along the normal.
  double servo_target_stress = 0;  ///< target compressive stress on the wall
  double servo_gain = 0;           ///< velocity per unit stress error
  double servo_max_speed = 0;      ///< cap on |v|
  /// PFC servo: if > 0, the gain is α_s A/(K Δt), recomputed every step (servo_gain unused); K is
  /// the law's servo stiffness of the wall's contacts (Kn N_c for the linear law).
  double servo_alpha = 0;
  /// PFC servo with integral action: v = G (e + servo_integral_gain Σ e), e the stress error of each
  /// step; removes the lag of a pure proportional servo behind a specimen that dilates steadily.
  double servo_integral_gain = 0;
  double servo_error_sum = 0;      ///< Σ e (stress units)
  double area = 1;                 ///< loaded area for the wall stress (2D: length × thickness)
  /// If area_walls[0] >= 0, `area` follows the specimen: area_factor × Π over the pairs
  /// (area_walls[0], [1]) and ([2], [3]) (a pair of -1 is skipped) of the distance between them.
  std::array<int, 4> area_walls{-1, -1, -1, -1};
  double area_factor = 1;          ///< 2D: the disk thickness; 3D: 1
  // Results of the last force evaluation.
  Vec3 force = Vec3::Zero();      ///< total force the grains exert on the wall
  int contacts = 0;
  double stiffness_sum = 0;       ///< Σ dF/dUn over its contacts (the law's tangent stiffness)

  /// Compressive normal force: how hard the grains push the wall outwards (along -normal).
  double normal_force() const { return -force.dot(normal); }
  double stress() const { return normal_force() / area; }
};

/// @brief Servo law, a pure function: the wall's new normal speed (positive = into the domain)
/// from the measured and target stress. Exposed for unit tests.
inline double servo_speed(double stress, double target, double gain, double max_speed) {
  double v = gain * (target - stress);
  if (v > max_speed) v = max_speed;
  if (v < -max_speed) v = -max_speed;
  return v;
}

}  // namespace sedrock::dem
