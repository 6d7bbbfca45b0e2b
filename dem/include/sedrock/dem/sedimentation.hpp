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
};

/// @brief Draw the radii, place them and build the system with a floor and side walls (no lid).
/// `placed` receives the initial pack (its box may be taller than setup.box).
System make_sediment_system(const SedimentSetup& setup, const SystemConfig& config, Pack& placed);

}  // namespace sedrock::dem
