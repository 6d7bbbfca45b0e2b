// Gravity sedimentation, the paper's "generate-settle" algorithm (Sec. III.A): grains drawn from a
// size distribution are placed at random without overlaps in a box (grown upwards as needed), then
// settle under gravity until the unbalanced-force ratio falls below a criterion.
#pragma once
#include <cstdint>

#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/run_hooks.hpp"
#include "sedrock/dem/size_distribution.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::dem {

enum class EquilibriumMeasure { MeanRatio, MaxRatio };

struct SettleOptions {
  double criterion = 0.01;                               ///< F_u/F_c below which the pack is settled
  EquilibriumMeasure measure = EquilibriumMeasure::MeanRatio;
  long check_every = 200;                                ///< steps between criterion checks
  long max_steps = 5'000'000;                            ///< give up (not converged) after this
  long min_steps = 0;                                    ///< never stop before this
  /// The ratio alone is fooled while grains are still falling (a few impacts make the mean contact
  /// force large): also require that at most this fraction of grains touch nothing.
  double max_floating_fraction = 0.01;
};

struct SettleResult {
  long steps = 0;        ///< total steps of the system when stopped
  double ratio = 0;      ///< the measure at the end
  bool converged = false;
};

/// @brief Step `sys` until the equilibrium measure < criterion (checked every check_every steps).
SettleResult settle(System& sys, const SettleOptions& opt, const RunHooks& hooks = {});

struct SedimentSetup {
  int dimension = 3;
  long n_grains = 14000;
  SizeDistribution sizes;
  Box box;                      ///< footprint and the initial placement height (grown if needed)
  double max_placement_solid_fraction = 0.25;
  std::uint64_t seed = 1;
  /// Periodic side axes (x, y in 3D; x in 2D): no side walls, the footprint repeats. Random
  /// placement only (dropping grains is walled).
  bool periodic_sides = false;
};

/// Dropping grains one by one (the paper's alternative to random placement).
struct DropOptions {
  long interval_steps = 0;      ///< steps between two releases (0: automatic, slab < 10% solid)
  double release_speed_m_s = 0.2; ///< downward speed of a released grain
  double release_height_m = 0;  ///< top of the release slab (0: the box top minus Rmax)
  double release_slab_m = 1e-3; ///< grains are released at random heights in [top - slab, top]
  int max_attempts = 200;       ///< random positions tried for a free spot at release height
};

/// @brief Build an empty walled box (floor and sides), then release the grains one by one at random
/// positions in the release slab (no overlap with grains there), every interval_steps, each at rest; the grains fall under gravity.
/// Returns once every grain is released; settle() then finishes. Throws InputError when no free
/// release spot is found (the pack has grown up to the release height: "more grains than fit").
System drop_grains(const SedimentSetup& setup, const SystemConfig& config, const DropOptions& drop,
                   const RunHooks& hooks = {});

/// @brief Draw the radii, place them and build the system with a floor and side walls (no lid).
/// `placed` receives the initial pack (its box may be taller than setup.box).
System make_sediment_system(const SedimentSetup& setup, const SystemConfig& config, Pack& placed);

}  // namespace sedrock::dem
