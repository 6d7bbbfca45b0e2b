// The sedimentation stage (Sec. III.A), shared by sedrock-sediment and sedrock-reconstruct: read
// its keys from a config (docs/config-reference.md, "sedrock-sediment"), then generate, place and
// settle the grains and write pack.csv, initial.vtp, final.vtp, summary.json (and checkpoint.bin
// while running) into one folder.
#pragma once
#include <string>

#include "sedrock/stages/config.hpp"
#include "sedrock/dem/sedimentation.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// Command-line overrides of the sedimentation keys (negative or false: not given).
struct SedimentOverrides {
  long seed = -1;                   ///< --seed
  long grains = -1;                 ///< --grains: the footprint scales, the height stays
  int threads = 0;                  ///< --threads
  bool force = false;               ///< --force: a time step above sqrt(m_min/Kn)
  bool periodic_sides = false;      ///< --periodic-sides
  long checkpoint_every = -1;       ///< --checkpoint-every (steps)
  double checkpoint_every_wall_s = -1;  ///< --checkpoint-every-wall-s
};

/// Everything a sedimentation run needs, read and checked.
struct SedimentPlan {
  dem::SedimentSetup setup;
  std::string placement = "random";  ///< "random" or "drop"
  dem::DropOptions drop;
  dem::SystemConfig system;
  dem::SettleOptions settle;
  std::string measure = "mean";
  double voxel_m = 5e-6;              ///< voxel size of the porosity measures (m)
  long snapshot_every = 0, checkpoint_every = 50000, progress_every = 10000;
  double checkpoint_every_wall_s = 0;
  bool seed_given = false;            ///< a seed came from the config or the command line
  std::string config_file;            ///< for the summary
};

/// @brief Read and check the sedimentation keys of `cfg` (unknown keys are the caller's:
/// Config::reject_unknown after every stage has read its own). Throws dem::InputError naming the
/// field.
SedimentPlan read_sediment_plan(Config& cfg, const SedimentOverrides& o);

/// What a settling run reports beside the pack (the LAMMPS job's import fills it from its record).
struct SettleRecord {
  long steps = 0;
  bool converged = false;
  double unbalanced_force_ratio = 0;  ///< mean unbalanced / mean contact force at the end
  double gravity_number_C = 0, alpha_bar = 0, dt_over_critical = 0;
  int threads = 1;
};

/// @brief The summary of a settled pack (the keys of sedrock-sediment's summary.json,
/// docs/file-formats.md), `app` its producer: the porosity in the paper's region and the golden
/// layer, the profile, overlaps, size curves, and the run's record. "wall_seconds" is 0 (the
/// caller's to set). `pack` is the pack as written (its box top raised to the highest grain).
Json sediment_summary(const std::string& app, const dem::Pack& pack, const SedimentPlan& plan, const SettleRecord& rec);

/// @brief Run the sedimentation into folder `out` (created), from checkpoint `resume` if not
/// empty. Returns the summary it wrote to out/summary.json (the last file written).
Json run_sediment(SedimentPlan plan, const std::string& out, const std::string& resume);

}  // namespace sedrock::app
