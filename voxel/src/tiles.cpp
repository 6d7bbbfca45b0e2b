// Tilings, the measures gathered over tiles, and the two-pass k-th smallest (tiles.hpp).
#include "sedrock/voxel/tiles.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/measures.hpp"

namespace sedrock::voxel {

TilePlan plan_tiles(const VoxelLattice& whole, std::int64_t max_tile_voxels) {
  if (max_tile_voxels < kBlockVoxels)
    throw InputError("tiles: " + std::to_string(max_tile_voxels) + " voxels a tile is less than one 8^3 block");
  TilePlan p;
  const auto& d = whole.dims;
  const std::int64_t layer = d[0] * d[1];
  auto round_up8 = [](std::int64_t v) { return (v + kBlockDim - 1) / kBlockDim * kBlockDim; };
  if (whole.count() <= max_tile_voxels) {
    p.tile_dims = d;
  } else if (layer * kBlockDim <= max_tile_voxels) {
    // Slabs of whole x-y layers, a multiple of 8 layers thick.
    p.tile_dims = {d[0], d[1], max_tile_voxels / layer / kBlockDim * kBlockDim};
  } else {
    std::int64_t side = static_cast<std::int64_t>(std::cbrt(static_cast<double>(max_tile_voxels))) / kBlockDim * kBlockDim;
    side = std::max<std::int64_t>(side, kBlockDim);
    while (side > kBlockDim && side * side * side > max_tile_voxels) side -= kBlockDim;
    for (int a = 0; a < 3; ++a) p.tile_dims[a] = std::min(side, round_up8(d[a]));
  }
  for (int a = 0; a < 3; ++a) p.counts[a] = (d[a] + p.tile_dims[a] - 1) / p.tile_dims[a];
  return p;
}

VoxelLattice tile_lattice(const VoxelLattice& whole, const TilePlan& plan, std::int64_t t) {
  const auto pos = plan.position(t);
  VoxelLattice l = whole;
  for (int a = 0; a < 3; ++a) {
    l.first[a] = whole.first[a] + pos[a] * plan.tile_dims[a];
    l.dims[a] = std::min(plan.tile_dims[a], whole.dims[a] - pos[a] * plan.tile_dims[a]);
  }
  return l;
}

IndexBox index_box(const VoxelLattice& lattice) {
  IndexBox b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = lattice.first[a];
    b.hi[a] = lattice.first[a] + lattice.dims[a];
  }
  return b;
}

IndexBox grow_within(const IndexBox& box, std::int64_t halo, const VoxelLattice& whole) {
  const IndexBox w = index_box(whole);
  IndexBox b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = std::max(w.lo[a], box.lo[a] - halo);
    b.hi[a] = std::min(w.hi[a], box.hi[a] + halo);
  }
  return b;
}

VoxelLattice box_lattice(const VoxelLattice& whole, const IndexBox& box) {
  VoxelLattice l = whole;
  for (int a = 0; a < 3; ++a) {
    l.first[a] = box.lo[a];
    l.dims[a] = box.extent(a);
  }
  return l;
}

TilePlan plan_tiles_with_halo(const VoxelLattice& whole, std::int64_t max_window_voxels, std::int64_t halo) {
  const auto& d = whole.dims;
  TilePlan best;
  if (whole.count() <= max_window_voxels) {
    best.tile_dims = d;
    best.counts = {1, 1, 1};
    return best;
  }
  auto tiles_along = [](std::int64_t n, std::int64_t t) { return (n + t - 1) / t; };
  const std::int64_t longest = std::max(d[0], d[1]);
  std::int64_t fewest = -1;
  // Square x-y tiles of side s (a multiple of 8), each as long along z as its window allows.
  for (std::int64_t s = (longest + kBlockDim - 1) / kBlockDim * kBlockDim; s >= kBlockDim; s -= kBlockDim) {
    const std::int64_t tx = std::min(s, d[0]), ty = std::min(s, d[1]);
    const double wx = static_cast<double>(std::min(d[0], tx + 2 * halo));
    const double wy = static_cast<double>(std::min(d[1], ty + 2 * halo));
    const double layers = static_cast<double>(max_window_voxels) / (wx * wy);  // window layers that fit
    std::int64_t tz;
    if (layers >= static_cast<double>(d[2])) {
      tz = d[2];
    } else {
      tz = static_cast<std::int64_t>((layers - 2.0 * static_cast<double>(halo)) / kBlockDim) * kBlockDim;
      if (layers - 2.0 * static_cast<double>(halo) < kBlockDim) continue;
    }
    const std::int64_t n = tiles_along(d[0], tx) * tiles_along(d[1], ty) * tiles_along(d[2], tz);
    if (fewest < 0 || n < fewest) {
      fewest = n;
      best.tile_dims = {tx, ty, tz};
      for (int a = 0; a < 3; ++a) best.counts[a] = tiles_along(d[a], best.tile_dims[a]);
    }
  }
  if (fewest < 0)
    throw InputError("tiles: an 8^3 block with its halo of " + std::to_string(halo) + " voxels needs more than " +
                     std::to_string(max_window_voxels) + " voxels");
  return best;
}

TiledMeasures::TiledMeasures(const VoxelLattice& whole, const TilePlan& plan) : whole_(whole), plan_(plan) {
  for (int a = 0; a < 3; ++a) profile_pores_[a].assign(static_cast<std::size_t>(whole.dims[a]), 0);
}

std::int64_t TiledMeasures::find(std::int64_t c) {
  while (parent_[static_cast<std::size_t>(c)] != c) {
    auto& p = parent_[static_cast<std::size_t>(c)];
    p = parent_[static_cast<std::size_t>(p)];  // path halving
    c = p;
  }
  return c;
}

void TiledMeasures::unite(std::int64_t a, std::int64_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (size_[static_cast<std::size_t>(a)] < size_[static_cast<std::size_t>(b)]) std::swap(a, b);
  parent_[static_cast<std::size_t>(b)] = a;
  size_[static_cast<std::size_t>(a)] += size_[static_cast<std::size_t>(b)];
  touch_[static_cast<std::size_t>(a)] |= touch_[static_cast<std::size_t>(b)];
}

void TiledMeasures::add(std::int64_t t, const LabelVolume& v) {
  const auto& d = v.lattice.dims;
  const auto& f = v.lattice.first;
  const auto pos = plan_.position(t);
  const std::int64_t n = v.lattice.count();
  if (static_cast<std::int64_t>(v.labels.size()) != n) throw InputError("tiles: a tile's labels do not match its lattice");
  // Counts and profiles.
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i) {
        const std::uint8_t l = v.at(i, j, k);
        if (l < 4) ++counts_[l];
        if (l != 0) continue;
        ++profile_pores_[0][static_cast<std::size_t>(f[0] + i)];
        ++profile_pores_[1][static_cast<std::size_t>(f[1] + j)];
        ++profile_pores_[2][static_cast<std::size_t>(f[2] + k)];
      }
  faces_ += voxel::pore_solid_face_count(v);  // within the tile
  // Pore components of this tile (6-connected), numbered after those of the earlier tiles.
  std::vector<std::int32_t> comp(static_cast<std::size_t>(n), -1);
  const std::int64_t stride[3] = {1, d[0], d[0] * d[1]};
  const std::int64_t base = static_cast<std::int64_t>(parent_.size());
  std::vector<std::int64_t> stack;
  std::int32_t next = 0;
  for (std::int64_t id0 = 0; id0 < n; ++id0) {
    if (v.labels[static_cast<std::size_t>(id0)] != 0 || comp[static_cast<std::size_t>(id0)] >= 0) continue;
    const std::int32_t c = next++;
    std::int64_t count = 0;
    std::uint8_t touch = 0;
    comp[static_cast<std::size_t>(id0)] = c;
    stack.assign(1, id0);
    while (!stack.empty()) {
      const std::int64_t id = stack.back();
      stack.pop_back();
      ++count;
      const std::int64_t q[3] = {id % d[0], (id / d[0]) % d[1], id / (d[0] * d[1])};
      for (int a = 0; a < 3; ++a) {
        if (f[a] + q[a] == 0) touch |= std::uint8_t(1u << (2 * a));
        if (f[a] + q[a] == whole_.dims[a] - 1) touch |= std::uint8_t(1u << (2 * a + 1));
        for (int s = -1; s <= 1; s += 2) {
          const std::int64_t r = q[a] + s;
          if (r < 0 || r >= d[a]) continue;
          const std::int64_t nb = id + s * stride[a];
          if (v.labels[static_cast<std::size_t>(nb)] == 0 && comp[static_cast<std::size_t>(nb)] < 0) {
            comp[static_cast<std::size_t>(nb)] = c;
            stack.push_back(nb);
          }
        }
      }
    }
    parent_.push_back(base + c);
    size_.push_back(count);
    touch_.push_back(touch);
  }
  // The faces shared with the lower neighbours (added before this tile), and this tile's upper faces.
  for (int a = 0; a < 3; ++a) {
    const int b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;  // the face's axes, in increasing order
    auto voxel_at = [&](std::int64_t layer, std::int64_t u, std::int64_t w) {
      std::int64_t q[3];
      q[a] = layer;
      q[b] = u;
      q[c] = w;
      return (q[2] * d[1] + q[1]) * d[0] + q[0];
    };
    if (pos[a] > 0) {
      std::int64_t neighbour = t - (a == 0 ? 1 : a == 1 ? plan_.counts[0] : plan_.counts[0] * plan_.counts[1]);
      const auto it = upper_faces_.find({neighbour, a});
      if (it == upper_faces_.end()) throw InputError("tiles: a tile was added before its lower neighbour");
      const auto& ids = it->second.ids;
      for (std::int64_t w = 0; w < d[c]; ++w)
        for (std::int64_t u = 0; u < d[b]; ++u) {
          const std::int32_t mine = comp[static_cast<std::size_t>(voxel_at(0, u, w))];
          const std::int64_t theirs = ids[static_cast<std::size_t>(w * d[b] + u)];
          faces_ += (mine >= 0) != (theirs >= 0);
          if (mine >= 0 && theirs >= 0) unite(base + mine, theirs);
        }
      upper_faces_.erase(it);
    }
    if (pos[a] + 1 < plan_.counts[a]) {
      Face face;
      face.ids.resize(static_cast<std::size_t>(d[b] * d[c]));
      for (std::int64_t w = 0; w < d[c]; ++w)
        for (std::int64_t u = 0; u < d[b]; ++u) {
          const std::int32_t mine = comp[static_cast<std::size_t>(voxel_at(d[a] - 1, u, w))];
          face.ids[static_cast<std::size_t>(w * d[b] + u)] = mine >= 0 ? base + mine : -1;
        }
      upper_faces_[{t, a}] = std::move(face);
    }
  }
}

double TiledMeasures::label_fraction(Label label) const {
  const double n = static_cast<double>(whole_.count());
  return n > 0 ? static_cast<double>(counts_[static_cast<std::size_t>(label)]) / n : 0.0;
}

std::vector<double> TiledMeasures::porosity_profile(int axis) const {
  if (axis < 0 || axis > 2) throw InputError("axis must be 0 (x), 1 (y) or 2 (z)");
  const double per_slice = static_cast<double>(whole_.count() / whole_.dims[axis]);
  std::vector<double> p(profile_pores_[axis].size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<double>(profile_pores_[axis][i]) / per_slice;
  return p;
}

double TiledMeasures::connected_porosity(int axis) {
  if (axis < 0 || axis > 2) throw InputError("axis must be 0 (x), 1 (y) or 2 (z)");
  const std::int64_t n = whole_.count();
  if (n == 0) return 0;
  const std::uint8_t both = std::uint8_t(3u << (2 * axis));
  std::int64_t connected = 0;
  for (std::int64_t c = 0; c < static_cast<std::int64_t>(parent_.size()); ++c)
    if (find(c) == c && (touch_[static_cast<std::size_t>(c)] & both) == both) connected += size_[static_cast<std::size_t>(c)];
  return static_cast<double>(connected) / static_cast<double>(n);
}

double TiledMeasures::specific_surface_per_m() const {
  return specific_surface_from_faces(faces_, whole_.count(), whole_.voxel_m);
}

std::uint64_t KthSmallest::bucket_of(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits >> 44;  // sign, exponent and 8 mantissa bits: monotone for values >= 0
}

void KthSmallest::offer(double v, std::int64_t tie) {
  if (!(v >= 0)) throw InputError("tiles: a critical kappa that is negative or NaN");
  const std::uint64_t b = bucket_of(v);
  if (pass_ == 0) {
    ++buckets_[static_cast<std::size_t>(b)];
    ++total_;
  } else if (b == chosen_) {
    kept_.emplace_back(v, tie);
  }
}

bool KthSmallest::choose(std::int64_t k) {
  if (k < 1 || k > total_) return false;
  std::int64_t before = 0;
  for (std::size_t b = 0; b < buckets_.size(); ++b) {
    if (before + buckets_[b] >= k) {
      chosen_ = b;
      k_in_bucket_ = k - before;
      break;
    }
    before += buckets_[b];
  }
  pass_ = 1;
  buckets_.clear();
  buckets_.shrink_to_fit();
  return true;
}

double KthSmallest::result() {
  if (pass_ != 1 || k_in_bucket_ < 1 || k_in_bucket_ > static_cast<std::int64_t>(kept_.size()))
    throw InputError("tiles: the second pass did not see the values of the first");
  auto nth = kept_.begin() + (k_in_bucket_ - 1);
  std::nth_element(kept_.begin(), nth, kept_.end());
  tie_ = nth->second;
  return nth->first;
}

}  // namespace sedrock::voxel
