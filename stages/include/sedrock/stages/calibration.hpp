// sedrock-calibrate's fit as one library-style call: given a target Young's modulus and peak
// stress, find the grain stiffness kn (E ∝ kn) and one strength scale s (both strength means and
// deviations × s) with kt/kn and Ss/Sc fixed and the same specimen for every evaluation. Each
// evaluation is a whole compression test (run_compression). Used by sedrock-calibrate and by
// sedrock.run("calibrate", ...).
#pragma once
#include <string>

#include "sedrock/stages/compression_options.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// The targets and the solver's settings (the app's --target-e … flags; config section [calibrate]).
struct CalibrationTargets {
  double target_e_pa = -1;      ///< target Young's modulus (Pa)
  double target_peak_pa = -1;   ///< target peak axial stress σ1 (Pa)
  double kn0_N_m = -1;          ///< starting grain kn (N/m); <= 0: the config's
  double strength_scale0 = 1;   ///< starting strength scale
  double tolerance = 0.01;      ///< stop when E and the peak are within this fraction of the targets
  int max_iterations = 12;      ///< proportional updates, then as many hybrid-solver iterations
};

/// @brief Read the [calibrate] keys of `c` (target_e_pa, target_peak_pa, kn0_N_m, strength_scale0,
/// tolerance, max_iterations) into `t`, checked. Throws dem::InputError naming the key.
void read_calibration_config(Config& c, CalibrationTargets& t);

/// @brief Check the targets; throws dem::InputError naming the field (the app's flag names).
void check_calibration_targets(const CalibrationTargets& t);

/// @brief Fit kn and the strength scale for `base` (a compression test's spec; its specimen is
/// made once, seated, and every evaluation bonds and tests that packing) into folder `out` (one
/// sub-folder per evaluation). Returns the summary it wrote; its "converged" says whether the
/// targets were met.
Json run_calibration(RunSpec base, const CalibrationTargets& t, const std::string& out);

}  // namespace sedrock::app
