// The transport stage, shared by sedrock-flow and sedrock-reconstruct --flow: a label image (a
// TIFF, or a pack rasterized as in diagenesis) to its permeability along x, y, z (steady Stokes
// flow, voxel::solve_stokes) and formation factor (voxel::solve_conduction), with the velocity
// field for ParaView, a picture of the speed, and summary.json.
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "sedrock/stages/flow_options.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// @brief Run the transport stage of `o` (checked by check_flow_options). Every input check and the
/// memory estimate come before the first write. Writes into o.out: velocity_{x,y,z}.vti,
/// speed_{x,y,z}.png (as asked), an OpenFOAM case when asked, and last summary.json, which it
/// returns. A solve that did not converge is in the summary ("converged"); the caller decides the
/// exit code. Throws dem::InputError / voxel::InputError / voxel::IoError for bad input.
Json run_flow(const FlowOptions& o);

/// @brief Bytes the transport stage of `o` holds at its peak on an image of `dims` voxels (after
/// o.refine) with the pore fraction `porosity`: the largest Stokes or conduction solve along
/// o.axes, with the reservoirs' layers, plus the image and the velocity field.
double flow_memory_bytes(const FlowOptions& o, const std::array<std::int64_t, 3>& dims, double porosity);

/// @brief Refuse (voxel::InputError, with the figure) a transport stage whose flow_memory_bytes is
/// above 'flow.max_memory_bytes', or, not given, above 90% of the memory this machine has available;
/// the error ends with `advice` (what the user can change).
void check_flow_memory(const FlowOptions& o, const std::array<std::int64_t, 3>& dims, double porosity,
                       const std::string& advice = "take a smaller --region or a coarser --voxel");

/// True if every solve of a run_flow summary converged.
bool flow_converged(const Json& summary);

}  // namespace sedrock::app
