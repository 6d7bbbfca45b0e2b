// The compression test of sedrock-biaxial as one library-style call: specimen (or checkpoint), bonds,
// confinement, loading, every output file and picture, summary.json. Used by sedrock-biaxial and by
// sedrock-calibrate (which runs it once per evaluation).
#pragma once
#include "sedrock/stages/compression_options.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// @brief Run the test described by `spec` into spec.out; returns the summary it wrote.
/// Throws InputError / SimulationError (the app's error boundary turns them into exit codes).
Json run_compression(const RunSpec& spec);

}  // namespace sedrock::app
