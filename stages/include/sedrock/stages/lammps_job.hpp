// LAMMPS as sedrock's engine for packs beyond one machine (issue 22, docs/lammps.md): the
// sedimentation and the wall compaction of a sedrock config written as a LAMMPS job in SI units
// (data.lammps, in.lammps) that runs unchanged as `mpirun -np N lmp -in in.lammps` in its folder,
// and that job's result (final.dump, final.walls) read back into a sedrock pack with the summary of
// sedrock-sediment or sedrock-compact, so that the voxel, flow and triaxial stages take it as their
// own.
//
// What the job cannot express is refused with an error naming the config key (cohesion, stiffness-
// proportional damping, local damping, another contact law, the drop placement, the seated H0,
// compaction along x or y, the vertical shift). The one difference it keeps, and states (in its
// output, in in.lammps, in export.json and in docs/lammps.md), is the drag on the spin, which
// Debian's LAMMPS (29 Sep 2021) has no fix for: run sedrock with `material.spin_drag = false` for
// the same job.
#pragma once
#include <string>
#include <vector>

#include "sedrock/stages/config.hpp"
#include "sedrock/stages/stage_compact.hpp"
#include "sedrock/stages/stage_sediment.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// What an export wrote and where the LAMMPS job differs from sedrock's own run.
struct LammpsExport {
  std::string stage;                     ///< "sediment" or "compact"
  long grains = 0;
  long max_steps = 0;                    ///< the `run` length (sedimentation: it may halt before)
  std::vector<std::string> differences;  ///< stated, one sentence each
};

/// @brief Write the sedimentation of `plan` (its grains placed exactly as sedrock-sediment places
/// them, from the same seed) as a LAMMPS job in folder `dir` (created; its earlier job files
/// replaced). Throws dem::InputError naming the key of anything the job cannot express.
LammpsExport export_sediment_lammps(const SedimentPlan& plan, const std::string& dir);

/// @brief Write the wall compaction of `plan` of the pack in `pack_path` as a LAMMPS job in `dir`
/// (with a copy of the pack, input_pack.csv, for the import's tracked strain). Throws
/// dem::InputError naming the key of anything the job cannot express.
LammpsExport export_compact_lammps(const CompactPlan& plan, const std::string& pack_path, const std::string& dir);

/// @brief Read the LAMMPS job's last dump `dump_path` and its record of the walls `walls_path`
/// (final.walls, written by the job) into folder `out`: pack.csv with its `# box` from the
/// recorded walls and platen (not the dump's box bounds) and its `# periodic` from the dump's
/// periodic bounds, validated as every pack is; final.vtp; and summary.json with the keys of
/// sedrock-sediment's or sedrock-compact's summary (app "sedrock-lammps import"). `cfg` is the
/// config the job was exported from; its stage's keys are read as the exporter read them.
/// `log_path`, if it names a file, is the job's LAMMPS log: its ranks and loop times go into the
/// summary. Returns the summary.
Json import_lammps(const std::string& dump_path, const std::string& walls_path, const std::string& log_path,
                   Config& cfg, const std::string& out);

}  // namespace sedrock::app
