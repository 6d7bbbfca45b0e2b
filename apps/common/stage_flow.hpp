// The transport stage, shared by sedrock-flow and sedrock-reconstruct --flow: a label image (a
// TIFF, or a pack rasterized as in diagenesis) to its permeability along x, y, z (steady Stokes
// flow, voxel::solve_stokes) and formation factor (voxel::solve_conduction), with the velocity
// field for ParaView, a picture of the speed, and summary.json.
#pragma once
#include "flow_options.hpp"
#include "summary.hpp"

namespace sedrock::app {

/// @brief Run the transport stage of `o` (checked by check_flow_options). Every input check and the
/// memory estimate come before the first write. Writes into o.out: velocity_{x,y,z}.vti,
/// speed_{x,y,z}.png (as asked), an OpenFOAM case when asked, and last summary.json, which it
/// returns. A solve that did not converge is in the summary ("converged"); the caller decides the
/// exit code. Throws dem::InputError / voxel::InputError / voxel::IoError for bad input.
Json run_flow(const FlowOptions& o);

/// True if every solve of a run_flow summary converged.
bool flow_converged(const Json& summary);

}  // namespace sedrock::app
