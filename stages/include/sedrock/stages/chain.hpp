// The chain of sedrock-reconstruct as one library-style call: sedimentation, compaction, Eq. 16
// cement and clay (and, when asked, the rock's own triaxial test and its flow), each stage through
// the same code as its single-stage app, each in its own folder of `out` (1-sediment … 6-flow), the
// run's record in out/run.json (what a resume continues) and the chain's summary.json. Used by
// sedrock-reconstruct and by sedrock.run("reconstruct", ...).
#pragma once
#include <set>
#include <string>

#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// What a chain run is asked for: the app's flags (docs/config-reference.md, "sedrock-reconstruct").
struct ChainRequest {
  std::string out;                 ///< the run's folder
  std::string config_path;         ///< a TOML config file ("" and no config_text: the built-in default)
  std::string config_text;         ///< the config as TOML text (wins over config_path; the Python dict)
  bool resume = false;             ///< continue the run in `out` from its last complete stage
  bool dry_run = false;            ///< read and check everything, print the stages, write nothing
  long grains = -1, seed = -1;     ///< --grains, --seed (-1: the config's)
  int threads = 0;                 ///< --threads (0: solver.threads, else every core)
  long checkpoint_every = -1;      ///< --checkpoint-every (-1: the config's)
  double checkpoint_every_wall_s = -1;
  bool force = false;              ///< --force
  std::string test;                ///< "none", "triaxial" or "" (the config's 'test')
  bool flow = false;               ///< --flow (or the config's flow.enabled)
  std::set<std::string> given;     ///< the flags given: a resume refuses every one that changes the run
};

/// @brief Run (or resume, or dry-run) the chain. Returns the chain's summary (an empty object for a
/// dry run). Throws dem::InputError naming the field, dem::SimulationError from a stage.
Json run_chain(const ChainRequest& r);

}  // namespace sedrock::app
