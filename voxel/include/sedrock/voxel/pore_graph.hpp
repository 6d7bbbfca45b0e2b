// The pore space of a label image as the transport solvers see it: one node per pore voxel (label
// 0; grain, cement and clay are solid) that can carry flow or current along the chosen axis, the
// sample's faces treated as the boundaries say (reservoirs or electrodes along the axis, periodic
// or sealed lateral faces, or a periodic cell), and whether a connected path crosses the sample.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

/// @brief How the transport solvers treat the faces of the sample.
///
/// Default (periodic = false): the sample sits between two fluid reservoirs along the flow axis
/// (for conduction: two electrodes on its faces); a lateral axis is periodic where
/// `lateral_periodic` says so and otherwise a sealed face (no-slip for flow, insulating for
/// current). With periodic = true the box is one cell of a periodic medium on every axis, driven by
/// a mean gradient along the flow axis (a pack of one sphere in its box is a simple cubic array).
struct TransportBoundaries {
  bool periodic = false;
  std::array<bool, 3> lateral_periodic{false, false, false};  ///< the flow axis's entry is ignored
  int reservoir_layers = 4;  ///< fluid layers of each reservoir, in the solved voxels (flow only; 1..512)
};

/// @brief One line for summaries: e.g. "reservoirs along z (4 layers); x periodic, y no-slip".
std::string describe_boundaries(const TransportBoundaries& b, int axis, bool flow);

/// @brief The nodes of a transport solve. The graph's domain is the sample, plus (for flow without
/// `periodic`) `pad` reservoir layers of fluid before and after it along `axis`; voxel (i, j, k) of
/// the domain is voxel (i, j, k − pad) of the sample when axis = z (likewise for x, y).
///
/// Nodes kept: pore voxels connected (through face-sharing pore voxels, across periodic faces) to a
/// reservoir or electrode face; with `periodic`, the pore clusters that percolate along `axis`
/// (that join a voxel to its own periodic image one period along). Nodes dropped carry no flow and
/// no current in the steady state: an enclosed pore is at rest under a uniform driving force, which
/// is a gradient on it. Nodes are numbered in the domain's x-fastest order.
struct PoreGraph {
  std::array<std::int64_t, 3> dims{0, 0, 0};     ///< the domain's voxels along x, y, z
  /// Axes whose last voxel neighbours the first: the periodic ones, and the flow axis when there are
  /// reservoirs (the outlet reservoir joins the inlet one: the flow solver's loop).
  std::array<bool, 3> wraps{false, false, false};
  int axis = 0;                                   ///< the flow (or current) axis
  int pad = 0;                                    ///< reservoir layers before (and after) the sample
  std::int64_t sample_length = 0;                 ///< the sample's voxels along `axis`
  std::vector<std::int32_t> node_of_voxel;        ///< per domain voxel: node index, or -1
  std::vector<std::array<std::int32_t, 3>> coords;///< per node: its domain voxel (i, j, k)
  bool percolates = false;                        ///< a kept path joins the two faces (or wraps)
  std::int64_t sample_pore_voxels = 0;            ///< pore voxels of the sample (label 0)
  std::int64_t sample_nodes = 0;                  ///< kept nodes inside the sample

  std::int64_t node_count() const { return static_cast<std::int64_t>(coords.size()); }
  std::int64_t voxel_index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return (k * dims[1] + j) * dims[0] + i;
  }
  /// The node's position along `axis` in sample voxels (negative in the inlet reservoir).
  std::int64_t sample_coordinate(std::int64_t node) const { return coords[node][axis] - pad; }
};

/// @brief Build the graph of `volume` for a solve along `axis` (0 x, 1 y, 2 z). `pad` reservoir
/// layers are added along the axis unless `b.periodic` (pass 0 for conduction). Throws InputError
/// for a bad axis, an empty volume, a pad outside 0..64, or more than 2^31 − 1 domain voxels.
PoreGraph build_pore_graph(const LabelVolume& volume, int axis, const TransportBoundaries& b, int pad);

}  // namespace sedrock::voxel
