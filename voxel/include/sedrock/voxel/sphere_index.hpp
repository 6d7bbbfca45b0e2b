#pragma once
/// @file sphere_index.hpp
/// @brief Uniform bins of sphere centres for neighbourhood queries (CSR layout): the rasterizer's,
/// the cement's and the clay's nearby grains, and the third grains near a neck.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sedrock/voxel/geometry.hpp"

namespace sedrock::voxel {

/// Uniform bins of sphere centres; cell edge `cell_m`. Queries return candidates whose centre lies
/// in a cell meeting the query box (callers apply the exact test).
class SphereIndex {
 public:
  SphereIndex(const std::vector<Sphere>& spheres, double cell_m) : spheres_(&spheres), cell_(cell_m) {
    std::array<double, 3> hi{};
    for (int a = 0; a < 3; ++a) {
      lo_[a] = 1e300;
      hi[a] = -1e300;
      for (const Sphere& s : spheres) {
        lo_[a] = std::min(lo_[a], s.centre_m[a]);
        hi[a] = std::max(hi[a], s.centre_m[a]);
      }
      if (spheres.empty()) lo_[a] = hi[a] = 0;
    }
    // Keep the number of cells proportional to the spheres (a sparse, wide pack enlarges cells).
    const double max_cells = 8.0 * static_cast<double>(spheres.size()) + 4096.0;
    for (;;) {
      double total = 1;
      for (int a = 0; a < 3; ++a) {
        n_[a] = std::max<std::int64_t>(1, static_cast<std::int64_t>((hi[a] - lo_[a]) / cell_) + 1);
        total *= static_cast<double>(n_[a]);
      }
      if (total <= max_cells) break;
      cell_ *= 1.5;
    }
    start_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2] + 1), 0);
    std::vector<std::int64_t> cell_of(spheres.size());
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      cell_of[i] = cell_index(spheres[i].centre_m);
      ++start_[static_cast<std::size_t>(cell_of[i]) + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    ids_.resize(spheres.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      ids_[fill[static_cast<std::size_t>(cell_of[i])]++] = static_cast<std::uint32_t>(i);
    }
  }

  /// Append to `out` every sphere whose centre lies in a cell meeting [lo, hi].
  void candidates_in_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                         std::vector<std::uint32_t>& out) const {
    std::array<std::int64_t, 3> c0, c1;
    for (int a = 0; a < 3; ++a) {
      c0[a] = clamp_cell(a, std::floor((lo[a] - lo_[a]) / cell_));
      c1[a] = clamp_cell(a, std::floor((hi[a] - lo_[a]) / cell_));
    }
    for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
      for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
        for (std::int64_t x = c0[0]; x <= c1[0]; ++x) {
          const std::size_t c = static_cast<std::size_t>((z * n_[1] + y) * n_[0] + x);
          out.insert(out.end(), ids_.begin() + start_[c], ids_.begin() + start_[c + 1]);
        }
  }

  /// Append every sphere whose centre is within `radius` of `p` (exact distance test).
  void within(const std::array<double, 3>& p, double radius, std::vector<std::uint32_t>& out) const {
    std::vector<std::uint32_t> cand;
    candidates_in_box({p[0] - radius, p[1] - radius, p[2] - radius},
                      {p[0] + radius, p[1] + radius, p[2] + radius}, cand);
    const double r2 = radius * radius;
    for (std::uint32_t i : cand) {
      const auto& c = (*spheres_)[i].centre_m;
      const double dx = c[0] - p[0], dy = c[1] - p[1], dz = c[2] - p[2];
      if (dx * dx + dy * dy + dz * dz <= r2) out.push_back(i);
    }
  }

 private:
  std::int64_t clamp_cell(int a, double c) const {
    if (c < 0) return 0;
    if (c > static_cast<double>(n_[a] - 1)) return n_[a] - 1;
    return static_cast<std::int64_t>(c);
  }
  std::int64_t cell_index(const std::array<double, 3>& p) const {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = clamp_cell(a, std::floor((p[a] - lo_[a]) / cell_));
    return (c[2] * n_[1] + c[1]) * n_[0] + c[0];
  }

  const std::vector<Sphere>* spheres_;
  double cell_;
  std::array<double, 3> lo_{};
  std::array<std::int64_t, 3> n_{};
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> ids_;
};

/// Largest radius of a sphere list (0 if empty).
inline double max_radius_m(const std::vector<Sphere>& spheres) {
  double r = 0;
  for (const Sphere& s : spheres) r = std::max(r, s.radius_m);
  return r;
}

}  // namespace sedrock::voxel
