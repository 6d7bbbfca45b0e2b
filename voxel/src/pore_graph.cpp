// The transport solvers' pore graph: flood fills from the reservoirs (or the periodic winding
// test), then the kept nodes numbered in x-fastest order (pore_graph.hpp).
#include "sedrock/voxel/pore_graph.hpp"

#include <limits>
#include <sstream>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {

const char* const kAxisNames[3] = {"x", "y", "z"};

/// The six face neighbours of voxel (i, j, k) of a domain, with wrap-around where `wraps`; calls
/// fn(neighbour index, step along each axis) for each that exists. `step` is −1, 0 or +1 on the
/// axis crossed; `crossed` says whether the step went through the periodic seam.
template <class Fn>
void for_each_face_neighbour(const std::array<std::int64_t, 3>& d, const std::array<bool, 3>& wraps,
                             const std::array<std::int64_t, 3>& ijk, Fn&& fn) {
  for (int a = 0; a < 3; ++a)
    for (int s = -1; s <= 1; s += 2) {
      std::array<std::int64_t, 3> n = ijk;
      n[a] += s;
      bool crossed = false;
      if (n[a] < 0 || n[a] >= d[a]) {
        if (!wraps[a] || d[a] < 2) continue;  // a one-voxel periodic axis has no other neighbour
        n[a] = (n[a] + d[a]) % d[a];
        crossed = true;
      }
      fn((n[2] * d[1] + n[1]) * d[0] + n[0], a, s, crossed);
    }
}

std::array<std::int64_t, 3> unflatten(std::int64_t v, const std::array<std::int64_t, 3>& d) {
  return {v % d[0], (v / d[0]) % d[1], v / (d[0] * d[1])};
}

}  // namespace

std::string describe_boundaries(const TransportBoundaries& b, int axis, bool flow) {
  std::ostringstream s;
  if (b.periodic) {
    s << "periodic cell on every axis, driven by a mean " << (flow ? "pressure" : "potential") << " gradient along "
      << kAxisNames[axis];
    return s.str();
  }
  if (flow)
    s << "fluid reservoirs before and after the sample along " << kAxisNames[axis] << " (" << b.reservoir_layers
      << " voxel layers each, joined periodically)";
  else
    s << "electrodes on the two faces normal to " << kAxisNames[axis];
  for (int a = 0; a < 3; ++a) {
    if (a == axis) continue;
    s << "; " << kAxisNames[a] << " faces "
      << (b.lateral_periodic[a] ? "periodic" : (flow ? "no-slip walls" : "insulating"));
  }
  return s.str();
}

PoreGraph build_pore_graph(const LabelVolume& volume, int axis, const TransportBoundaries& b, int pad) {
  if (axis < 0 || axis > 2) throw InputError("axis must be 0 (x), 1 (y) or 2 (z)");
  if (pad < 0 || pad > 512) throw InputError("reservoir_layers (times flow.refine) must be in 0..512");
  const auto& sd = volume.lattice.dims;
  if (sd[0] < 1 || sd[1] < 1 || sd[2] < 1 || volume.labels.size() != static_cast<std::size_t>(volume.lattice.count()))
    throw InputError("image: empty or inconsistent label volume");
  PoreGraph g;
  g.axis = axis;
  g.pad = b.periodic ? 0 : pad;
  g.sample_length = sd[axis];
  g.dims = sd;
  g.dims[axis] += 2 * g.pad;
  const std::int64_t n_vox = g.dims[0] * g.dims[1] * g.dims[2];
  if (n_vox >= std::numeric_limits<std::int32_t>::max())
    throw InputError("image: " + std::to_string(n_vox) + " voxels (with reservoirs) exceed the solvers' 2^31 - 1");
  for (int a = 0; a < 3; ++a) g.wraps[a] = b.periodic || (a != axis && b.lateral_periodic[a]);
  if (g.pad > 0) g.wraps[axis] = true;
  // Along the axis the reservoirs are joined periodically (the flow solver's loop); the flood
  // fills below do not cross that seam.
  std::array<bool, 3> fill_wraps = g.wraps;
  if (!b.periodic) fill_wraps[axis] = false;

  const std::int64_t L = g.sample_length, P = g.pad;
  auto fluid = [&](std::int64_t v) {
    const auto ijk = unflatten(v, g.dims);
    const std::int64_t s = ijk[axis] - P;
    if (s < 0 || s >= L) return true;  // reservoir
    std::array<std::int64_t, 3> q = ijk;
    q[axis] = s;
    return volume.at(q[0], q[1], q[2]) == 0;
  };
  std::vector<std::uint8_t> mark(static_cast<std::size_t>(n_vox), 0);
  for (std::int64_t v = 0; v < n_vox; ++v) mark[v] = fluid(v) ? 0 : 0xFF;  // 0xFF solid
  for (std::uint8_t x : volume.labels) g.sample_pore_voxels += (x == 0);

  std::vector<std::int32_t> queue;
  if (!b.periodic) {
    // Flood from the inlet side (bit 1) and from the outlet side (bit 2). The sides are the
    // reservoirs, or for pad 0 the sample's first and last layers.
    const std::int64_t lo_end = P > 0 ? P : 1, hi_begin = P > 0 ? P + L : L - 1;
    for (int side = 0; side < 2; ++side) {
      const std::uint8_t bit = side == 0 ? 1 : 2;
      queue.clear();
      for (std::int64_t v = 0; v < n_vox; ++v) {
        if (mark[v] == 0xFF) continue;
        const std::int64_t c = unflatten(v, g.dims)[axis];
        if ((side == 0 && c < lo_end) || (side == 1 && c >= hi_begin)) {
          mark[v] |= bit;
          queue.push_back(static_cast<std::int32_t>(v));
        }
      }
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::int64_t v = queue[head];
        for_each_face_neighbour(g.dims, fill_wraps, unflatten(v, g.dims), [&](std::int64_t w, int, int, bool) {
          if (mark[w] == 0xFF || (mark[w] & bit)) return;
          mark[w] |= bit;
          queue.push_back(static_cast<std::int32_t>(w));
        });
      }
    }
    for (std::int64_t v = 0; v < n_vox; ++v)
      if (mark[v] == 3) {
        g.percolates = true;
        break;
      }
  } else {
    // Periodic cell: label the pore clusters, carrying each voxel's winding (how many periods
    // along the axis it lies from the cluster's first voxel); a cluster that reaches one of its
    // voxels with two windings joins a voxel to its periodic image: it percolates.
    std::vector<std::int32_t> winding(static_cast<std::size_t>(n_vox), 0);
    std::vector<std::int32_t> members;
    for (std::int64_t v0 = 0; v0 < n_vox; ++v0) {
      if (mark[v0] != 0) continue;
      queue.assign(1, static_cast<std::int32_t>(v0));
      mark[v0] = 1;
      bool percolating = false;
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::int64_t v = queue[head];
        const std::int32_t wv = winding[v];
        for_each_face_neighbour(g.dims, fill_wraps, unflatten(v, g.dims), [&](std::int64_t w, int a, int s, bool crossed) {
          if (mark[w] == 0xFF) return;
          const std::int32_t expected = wv + ((crossed && a == axis) ? s : 0);
          if (mark[w] != 0) {
            if (winding[w] != expected) percolating = true;
            return;
          }
          mark[w] = 1;
          winding[w] = expected;
          queue.push_back(static_cast<std::int32_t>(w));
        });
      }
      const std::uint8_t tag = percolating ? 3 : 4;  // 3 kept, 4 enclosed (dropped)
      for (std::int32_t v : queue) mark[v] = tag;
      g.percolates = g.percolates || percolating;
    }
  }

  g.node_of_voxel.assign(static_cast<std::size_t>(n_vox), -1);
  for (std::int64_t v = 0; v < n_vox; ++v) {
    const bool kept = b.periodic ? mark[v] == 3 : (mark[v] != 0 && mark[v] != 0xFF);
    if (!kept) continue;
    const auto ijk = unflatten(v, g.dims);
    g.node_of_voxel[v] = static_cast<std::int32_t>(g.coords.size());
    g.coords.push_back({static_cast<std::int32_t>(ijk[0]), static_cast<std::int32_t>(ijk[1]),
                        static_cast<std::int32_t>(ijk[2])});
    const std::int64_t s = ijk[axis] - P;
    if (s >= 0 && s < L) ++g.sample_nodes;
  }
  return g;
}

}  // namespace sedrock::voxel
