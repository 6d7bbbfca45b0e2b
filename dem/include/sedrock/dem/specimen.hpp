// Bonded specimens for the compression test (paper Sec. IV, Fig. 13), made the way PFC makes them:
// grains placed at reduced size in a box of walls, radii grown without friction until the box is
// filled at a low isotropic "seating" stress, floaters (grains with too few contacts) grown until
// they touch, then a contact bond at every pair closer than a bonding tolerance.
#pragma once
#include <array>
#include <cstdint>

#include "sedrock/dem/bonds.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/run_hooks.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::dem {

struct SpecimenPlan {
  int dimension = 2;
  /// Box size (m): width and height in 2D (the last given axis is the loading axis); x, y, z in 3D.
  std::array<double, 3> size_m{0.040, 0.060, 0.0};
  long n_grains = 12130;
  double r_min_m = 0.20e-3, r_max_m = 0.26e-3;  ///< radii drawn uniformly in [r_min, r_max]
  double seating_stress_pa = 0.28e6;           ///< isotropic stress at which growth stops (~1% of P3)
  double seating_tolerance = 0.1;              ///< |mean wall σ − σ0| / σ0 at which the seating is reached
  double placement_solid_fraction = 0.40;      ///< random placement at this solid fraction (0.3 in 3D)
  double growth_per_step = 1e-5;               ///< radius growth per step before the first load
  double genesis_local_damping = 0.7;          ///< damping while the grains grow (then the test's)
  int min_contacts = 3;                        ///< a grain with fewer (walls included) is a floater
  int floater_rounds = 20;                     ///< rounds of floater growth and trimming
  double floater_growth = 0.05;                ///< largest growth of a floater's radius (fraction)
  long relax_steps = 2000;                     ///< steps after each floater round
  long max_steps = 3'000'000;
  double genesis_drag_per_s = 2e5;             ///< viscous drag α (1/s) while the grains grow and jam
  double jam_growth = 1e-3;                    ///< largest radius change per jamming cycle (fraction)
  double relax_ratio = 1e-2;                   ///< a cycle relaxes until the unbalanced-force ratio is below
  long relax_max_steps = 20'000;               ///< ... or for this many steps
  int jam_max_cycles = 200;                    ///< cycles of radius change and relaxation
  std::uint64_t seed = 1;
};

struct SpecimenReport {
  long steps = 0;
  double radius_factor = 0;       ///< final/drawn radii of the grains that were not floaters
  double seating_stress_pa = 0;   ///< mean wall stress at the end
  bool seating_reached = false;   ///< the mean wall stress came within the tolerance of the target
  int jam_cycles = 0;             ///< cycles of radius change and relaxation to the first seating
  int reseat_cycles = 0;          ///< ... and to the seating again after the floaters were dealt with
  long floaters_initial = 0;      ///< floaters when the seating stress was first reached
  long floaters_after_growth = 0; ///< floaters after their growth and trimming
  long floaters_final = 0;        ///< ... and after the seating again
  int floater_rounds = 0;
  double porosity = 0;            ///< 1 − Σ grain area (volume) / box area (volume), overlaps ignored
};

/// @brief The checks of make_specimen alone, before any work (an InputError names the field):
/// the plan's sizes, radii, grain count against the box, genesis settings, and `config`.
void check_specimen_plan(const SpecimenPlan& plan, const SystemConfig& config);

/// @brief Validate `plan` (check_specimen_plan), draw the radii, place the grains and grow
/// them (frictionless, walls frictionless) to the seating stress; deal with the floaters. Returns the
/// system with its box walls (specimen-following areas), grains at rest, gravity off, friction
/// still 0 (the test sets μ). `config` gives the material, time step and threads.
System make_specimen(const SpecimenPlan& plan, const SystemConfig& config, SpecimenReport& report,
                     const RunHooks& hooks = {});

/// @brief A system from a given pack (`--specimen`): its box gives the walls. Grains outside the box
/// or overlapping by more than `max_overlap_fraction` of the smaller radius are an InputError.
System specimen_from_pack(const Pack& pack, const SystemConfig& config, double max_overlap_fraction);

struct BondReport {
  long bonds = 0;
  long bonded_in_contact = 0;     ///< pairs that touched when bonded
  long bonded_across_gap = 0;     ///< pairs bonded across a gap (start at zero force)
  long strength_redraws = 0;      ///< Gaussian draws <= 0 redrawn
  double bonds_per_grain = 0;
};

/// @brief The checks of install_bonds alone: `gap_m` finite and >= 0, the strengths (check_bond_strengths).
void check_bond_plan(double gap_m, const BondStrengths& strengths);

/// @brief Bond every pair closer than `gap_m` surface to surface, strengths drawn with `seed`.
BondReport install_bonds(System& sys, double gap_m, const BondStrengths& strengths, std::uint64_t seed);

/// @brief Every bond's strengths drawn again from `strengths` with `seed`, in bond order, as
/// install_bonds draws them: the same distribution and seed give the same strengths again, so a
/// saved specimen can be tested with another spread or shear-to-normal ratio on the same grains and
/// bonds. Returns the draws <= 0 that were redrawn. Throws InputError on bad strengths.
long redraw_bond_strengths(System& sys, const BondStrengths& strengths, std::uint64_t seed);

}  // namespace sedrock::dem
