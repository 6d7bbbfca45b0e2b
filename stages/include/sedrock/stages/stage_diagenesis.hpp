// The diagenesis stage (Sec. III.C), shared by sedrock-diagenesis and sedrock-reconstruct: the
// pack to voxels (5 µm by default), Eq. 16 quartz cement in the grains' power cells (κ given, or
// solved for a target porosity), pore-lining and pore-filling clay, then the measures (porosity,
// connected porosity, specific surface, S2) and the images, written into o.out.
#pragma once
#include "sedrock/stages/diagenesis_options.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// @brief Run the diagenesis of `o` (checked by check_diagenesis_options). Writes labels.tif,
/// labels.vdb, section_*.png, profiles.csv, s2.csv (as `o` asks) and, last, summary.json, which it
/// returns. Throws dem::InputError / voxel::InputError for input the run finds bad (a region
/// outside the pack, an unreachable target porosity) before anything is written.
Json run_diagenesis(const DiagenesisOptions& o);

}  // namespace sedrock::app
