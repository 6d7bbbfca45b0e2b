// Box-counting (fractal) dimension of a 2D or 3D voxel set.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace sedrock::voxel {

/// @brief A binary voxel set (x fastest, then y, then z); dims[2] = 1 for a 2D image.
struct BinaryImage {
  std::array<std::int64_t, 3> dims{0, 0, 1};
  std::vector<std::uint8_t> occupied;  ///< nonzero = in the set
  bool at(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return occupied[static_cast<std::size_t>((k * dims[1] + j) * dims[0] + i)] != 0;
  }
};

/// @brief Options. Box sizes are min_box·factor^k up to max_box (voxels; max_box 0 means a quarter
/// of the smallest extent > 1). The factor matters for lacunar sets: powers of two on a triadic
/// fractal (Sierpinski carpet 3^5: 1.82; Menger sponge 3^5: 2.58) sit on the log-periodic
/// oscillation of N(s); with the set's own scale factor (3) the counts are exact. For each size the box grid is shifted by `offsets`
/// offsets o_k = ⌊k·s/m⌋, k < m = min(offsets, s), applied to every axis, and the smallest occupied
/// count is kept (the minimal cover is the one box counting estimates; one fixed grid overcounts
/// where the set straddles box boundaries).
struct BoxCountOptions {
  std::int64_t min_box = 1;
  std::int64_t max_box = 0;
  std::int64_t factor = 2;
  int offsets = 4;
};

struct BoxCountResult {
  std::vector<std::int64_t> box_sizes;  ///< s (voxels)
  std::vector<double> counts;           ///< N(s): occupied boxes
  double dimension = 0;                 ///< least-squares slope of log N against log(1/s)
  double intercept = 0;
  double r_squared = 0;
};

/// @brief Box-counting dimension of `image`. Throws InputError on an empty set, fewer than two box
/// sizes, or bad options.
BoxCountResult box_counting_dimension(const BinaryImage& image, const BoxCountOptions& options = {});

}  // namespace sedrock::voxel
