// The compaction stage (Sec. III.B), shared by sedrock-compact and sedrock-reconstruct: read its
// keys (docs/config-reference.md, "sedrock-compact"), then compact a settled pack by the wall or
// by the vertical shift and write pack.csv, final.vtp, summary.json (and checkpoint.bin while a
// wall compaction runs) into one folder.
#pragma once
#include <array>
#include <string>

#include "sedrock/stages/config.hpp"
#include "sedrock/dem/compaction.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// Command-line overrides of the compaction keys (negative or empty: not given).
struct CompactOverrides {
  double reduction = -1;            ///< --reduction
  double strain_rate_per_s = -1;    ///< --rate
  std::string method, axes;         ///< --method, --axes
  int threads = 0;
  bool force = false;
  long checkpoint_every = -1;
  double checkpoint_every_wall_s = -1;
};

/// Everything a compaction run needs, read and checked (the pack is read at run time).
struct CompactPlan {
  dem::CompactionPlan plan;
  dem::CompactionWallFriction friction;
  double wall_friction = -1;         ///< compact.wall_friction (< 0: the grains' μ)
  std::string method = "wall", axes = "z";
  dem::SystemConfig system;
  double voxel_m = 5e-6;
  long checkpoint_every = 50000, progress_every = 10000;
  double checkpoint_every_wall_s = 0;
  std::string config_file;
};

/// @brief Read and check the compaction keys of `cfg` (unknown keys are the caller's). Throws
/// dem::InputError naming the field.
CompactPlan read_compact_plan(Config& cfg, const CompactOverrides& o);

/// @brief The measures of a compacted pack `result` (the keys of sedrock-compact's summary.json
/// that depend on the packs alone, docs/file-formats.md): porosity in the paper's region, the golden
/// layer and the whole box, the profile, overlaps, coordination, and the vertical strain the grains
/// saw, tracked by id from `input` (the pack the compaction started from; its box fixes the region).
Json compaction_measures(const dem::Pack& input, const dem::Pack& result, double voxel_m);

/// @brief Compact the pack in `pack_path` into folder `out` (created), a wall compaction from
/// checkpoint `resume` if not empty. Returns the summary written to out/summary.json (last).
Json run_compact(const CompactPlan& plan, const std::string& pack_path, const std::string& out,
                 const std::string& resume);

}  // namespace sedrock::app
