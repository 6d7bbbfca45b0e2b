// An OpenFOAM case of a label image (sedrock-flow --export-openfoam DIR): the same voxels, and the
// same reservoirs, as the flow solver sees them, for simpleFoam (Debian's openfoam package, v1912).
// The mesh is a blockMesh at voxel resolution (each voxel split in `refine`³ cells when asked);
// the fluid cells (the pore voxels connected to the reservoirs, as in voxel::build_pore_graph) are
// a cellSet that subsetMesh keeps, its cut faces becoming the no-slip patch `walls`. The sample sits
// between two fluid reservoirs along the axis, with fixed pressures on their outer faces; lateral
// faces are walls (a periodic lateral axis of the sample is exported as a wall, and said so).
// `Allrun [NP]` meshes, runs simpleFoam (on NP ranks with decomposePar) and prints k from the flux
// and the mean pressures of the reservoir layers next to the sample (permeability.py).
#pragma once
#include "sedrock/stages/flow_options.hpp"
#include "sedrock/voxel/label_grid.hpp"
#include "sedrock/voxel/pore_graph.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// @brief Write the case for each of o.axes: into o.export_openfoam when there is one axis, else
/// into o.export_openfoam/x, /y, /z. `k_estimate_m2` (per axis, from sedrock's own solve, 0 if
/// unknown) sets the pressure drop for a Reynolds number of about 1e-3. Returns what it wrote
/// (folders, cells, pressure drop, Reynolds number). Throws voxel::IoError.
Json export_openfoam_case(const voxel::LabelVolume& volume, const FlowOptions& o, const voxel::TransportBoundaries& b,
                          const Json& k_estimate_m2);

}  // namespace sedrock::app
