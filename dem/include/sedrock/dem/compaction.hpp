// Compaction (Sec. III.B): walls driven into the pack at a constant strain rate until a bulk
// volume reduction 1 - V/V0 is reached, and, for comparison, the proportional vertical shift of
// Bryant et al. / Bakke & Øren (a kinematic mapping, no dynamics).
#pragma once
#include <array>

#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/run_hooks.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::dem {

struct CompactionPlan {
  std::array<bool, 3> axes{false, false, true};  ///< compact along these (the + wall moves)
  double strain_rate_per_s = 1.0;                ///< wall speed = rate × H0 along each axis
  double target_reduction = 0.188;               ///< bulk volume reduction 1 - Π H/H0
  long relax_steps = 0;                          ///< steps with the walls held after reaching it
  long max_steps = 50'000'000;
};

/// Geometry of a compaction: where the walls are and the initial heights H0 (m).
struct CompactionGeometry {
  Box box;                                 ///< initial walls (the + face of each compacted axis at max(x+r))
  std::array<double, 3> h0{0, 0, 0};       ///< initial extent per axis (m)
  std::array<int, 3> moving_wall{-1, -1, -1};
};

/// @brief Build the system for a compaction of `pack`: box walls from the pack's box, with the
/// moving wall of each compacted axis starting at the pack's top max(x_a + r) (H0 measured from the
/// lower wall). Walls use the grains' friction unless `wall_friction` >= 0.
System make_compaction_system(const Pack& pack, const CompactionPlan& plan, const SystemConfig& config,
                              double wall_friction, CompactionGeometry& geom);

struct CompactionResult {
  long steps = 0;
  double reduction = 0;                 ///< achieved 1 - Π H/H0
  bool reached_target = false;          ///< false: `max_steps` ended the run short of the target
  double wall_stress_pa = 0;            ///< stress on the moving wall (first compacted axis); ∝ Kn
  double max_inertial_number = 0;       ///< I = ε̇ d̄ sqrt(ρ/σ) at the end
  Box final_box;
};

/// @brief Drive the walls (set up by make_compaction_system) to the target reduction.
CompactionResult compact(System& sys, const CompactionPlan& plan, const CompactionGeometry& geom,
                         const RunHooks& hooks = {});

/// @brief Proportional vertical shift: z' = z0 + s (z - z0), with z0 the floor and s chosen so
/// that the new top max(z' + r) is at z0 + (1 - reduction) H0. Radii unchanged (grains overlap).
Pack vertical_shift(const Pack& pack, double reduction);

}  // namespace sedrock::dem
