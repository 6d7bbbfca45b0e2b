// sedrock-cracks' analysis as one library-style call: its options (the config keys and the
// command line's flags, merged), its config reader, and the run that reads the crack record (and the
// loading curve), counts boxes at each state and writes the tables, pictures and summary.json.
// Used by sedrock-cracks and by the Python module's sedrock.run("cracks", ...).
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "sedrock/stages/config.hpp"
#include "sedrock/stages/crack_scaling.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::cracks {

/// What sedrock-cracks runs on (paths, states, boxes); docs/config-reference.md has each key.
struct CracksOptions {
  std::string cracks_path;                   ///< the crack record (cracks.csv): --cracks, key 'cracks'
  std::string ss_path;                       ///< the loading curve (stress_strain.csv), optional
  std::string out = "out/cracks";            ///< the output folder
  std::string strains;                       ///< states as axial strains, comma-separated (empty: default states)
  bool strains_given = false;                ///< --strains was given (an empty list is then an error)
  bool all = false;                          ///< one state: the whole record
  long bonds = 0;                            ///< --bonds: bonds at the start of loading
  bool bonds_given = false;
  double box_min = 0, box_max = 0;           ///< box sizes (m), used where have_box_* is set
  bool have_box_min = false, have_box_max = false;
  double box_factor = 2;                     ///< ratio of neighbouring box sizes
  int offsets = 4;                           ///< grid offsets per axis
  std::string count = "segments", stat = "min";
  bool keep_saturated = false;
  std::uint64_t null_seed = 1;               ///< the null model's random seed (key 'null_seed')
  ScalingOptions scaling;                    ///< the wide count and its scaling range (keys 'scaling*')
  /// The "broken" states (key 'broken_fractions'): the strain at which each fraction of the bonds
  /// has broken, so that D is compared at equal damage as well as at equal strain.
  std::vector<double> broken_fractions{0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.04, 0.05, 0.06, 0.075};
};

/// @brief Read the config's keys into `o`; a flag in `given` ("--out", "--box-min", …) keeps the
/// value already in `o` (the command line wins). Every key is read and checked; unknown keys are
/// refused. Throws InputError naming the key.
void read_cracks_config(app::Config& c, const std::set<std::string>& given, CracksOptions& o);

/// @brief Run the analysis into o.out; returns the summary it wrote. Throws InputError naming the
/// field or file.
app::Json run_cracks(const CracksOptions& o);

}  // namespace sedrock::cracks
