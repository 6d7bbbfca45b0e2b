// Compaction (Sec. III.B): walls driven into the pack at a constant strain rate until a bulk
// volume reduction 1 - V/V0 is reached, and, for comparison, the proportional vertical shift of
// Bryant et al. / Bakke & Øren (a kinematic mapping, no dynamics).
#pragma once
#include <array>
#include <string>

#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/run_hooks.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::dem {

/// Where the initial height H0 of a bulk volume reduction 1 - H/H0 is measured to (vertical axis;
/// lateral axes always use the grains' extent):
/// - Top: the highest grain top max(z + r) — one grain's statistic, above a loose skin;
/// - HalfDensity: the bulk's surface, where the solid-fraction profile falls to half its bulk
///   value (pack_top_half_density) — the default: "bulk volume" is the volume the bed's surface
///   encloses, and that surface is not set by the few grains lying on it;
/// - Seated: where the platen, moving down from the top, first carries `seat_stress_factor` times
///   the pack's self-weight stress at the base (Σ m g / floor area).
/// The platen always starts at the top grain; only the reference height changes.
enum class H0Rule { Top, HalfDensity, Seated };

struct CompactionPlan {
  std::array<bool, 3> axes{false, false, true};  ///< compact along these (the + wall moves)
  double strain_rate_per_s = 1.0;                ///< wall speed = rate × H0 along each axis
  double target_reduction = 0.188;               ///< bulk volume reduction 1 - Π H/H0
  long relax_steps = 0;                          ///< steps with the walls held after reaching it
  long max_steps = 50'000'000;
  H0Rule h0_rule = H0Rule::HalfDensity;          ///< reference height of the vertical axis
  double h0_bin_m = 20e-6;                       ///< HalfDensity: slab thickness of the profile (m)
  double seat_stress_factor = 1.0;               ///< Seated: multiple of the self-weight stress
};

/// "top", "half_density", "seated" (config key `compact.h0_rule`); throws InputError otherwise.
H0Rule parse_h0_rule(const std::string& name);
std::string h0_rule_name(H0Rule r);

/// Frictions of the compaction walls (negative: the grains' μ).
struct CompactionWallFriction {
  double floor = -1, platen = -1, sides = -1;
};

/// Geometry of a compaction: where the walls are and the initial heights H0 (m).
struct CompactionGeometry {
  Box box;                                 ///< initial walls (the + face of each compacted axis at max(x+r))
  std::array<double, 3> h0{0, 0, 0};       ///< reference extent per axis (m), by the H0 rule (Seated: set by compact())
  std::array<double, 3> h0_top{0, 0, 0};   ///< max(x_a + r) - lo per axis (m), whatever the rule
  std::array<int, 3> moving_wall{-1, -1, -1};
};

/// @brief Build the system for a compaction of `pack`: box walls from the pack's box, with the
/// moving wall of each compacted axis starting at the pack's top max(x_a + r) (H0 measured from the
/// lower wall by `plan.h0_rule`). The floor (lower wall of the vertical axis), the platen (its upper
/// wall, when compacted) and the side walls take their frictions from `friction`.
System make_compaction_system(const Pack& pack, const CompactionPlan& plan, const SystemConfig& config,
                              const CompactionWallFriction& friction, CompactionGeometry& geom);

struct CompactionResult {
  long steps = 0;
  double reduction = 0;                 ///< achieved 1 - Π H/H0
  bool reached_target = false;          ///< false: `max_steps` ended the run short of the target
  double h0_m = 0;                      ///< reference height used (first compacted axis)
  long seated_step = -1;                ///< Seated: the step at which H0 was taken
  double wall_stress_pa = 0;            ///< stress on the moving wall (first compacted axis); ∝ Kn
  double max_inertial_number = 0;       ///< I = ε̇ d̄ sqrt(ρ/σ) at the end
  Box final_box;
};

/// @brief Drive the walls (set up by make_compaction_system) to the target reduction.
CompactionResult compact(System& sys, const CompactionPlan& plan, const CompactionGeometry& geom,
                         const RunHooks& hooks = {});

/// @brief Proportional vertical shift (Bryant et al., Bakke & Øren): z' = z0 + (1 - reduction)(z - z0)
/// for every centre, z0 the floor; radii unchanged (grains overlap). Every height scales by the
/// same factor, so the bulk volume reduction is `reduction` whatever H0 rule measures it. The box
/// top becomes z0 + (1 - reduction)(pack_top - z0).
Pack vertical_shift(const Pack& pack, double reduction);

}  // namespace sedrock::dem
