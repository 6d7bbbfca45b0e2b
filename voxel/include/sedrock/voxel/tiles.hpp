// Images larger than memory, computed tile by tile (issue 22): a tiling of the whole image's
// lattice into boxes of whole 8³ blocks; the pore-space measures gathered over the tiles with the
// same values, to the bit, as on the whole image (counts, profiles, faces, and the connected
// porosity through a union-find of each tile's pore components across the tiles' shared faces);
// and the exact selection of the k-th smallest critical κ over the tiles in two passes.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

/// A tiling: tiles of `tile_dims` voxels (multiples of 8, the last along each axis cut short).
struct TilePlan {
  std::array<std::int64_t, 3> tile_dims{0, 0, 0};
  std::array<std::int64_t, 3> counts{0, 0, 0};  ///< tiles along each axis
  std::int64_t tiles() const { return counts[0] * counts[1] * counts[2]; }
  /// Tile t's (x, y, z) position, x fastest.
  std::array<std::int64_t, 3> position(std::int64_t t) const {
    return {t % counts[0], (t / counts[0]) % counts[1], t / (counts[0] * counts[1])};
  }
};

/// @brief The tiling of `whole` with the fewest tiles of at most `max_tile_voxels` voxels each:
/// whole x-y layers when they fit (slabs along z), else square x-y tiles. Throws InputError when
/// `max_tile_voxels` is below one 8³ block.
TilePlan plan_tiles(const VoxelLattice& whole, std::int64_t max_tile_voxels);

/// @brief The lattice of tile `t` of `plan` over `whole`: its voxels are the whole image's (the same
/// origin, `first` set), so rasterizing or cementing it gives the whole image's labels there.
VoxelLattice tile_lattice(const VoxelLattice& whole, const TilePlan& plan, std::int64_t t);

/// A box of the whole image's voxel indices (the indices of VoxelLattice::first): lo ≤ i < hi.
struct IndexBox {
  std::array<std::int64_t, 3> lo{0, 0, 0};
  std::array<std::int64_t, 3> hi{0, 0, 0};
  std::int64_t extent(int a) const { return hi[a] - lo[a]; }
  std::int64_t count() const { return extent(0) * extent(1) * extent(2); }
  bool contains(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
  /// Position of voxel (i, j, k) in a dense array over the box, x fastest.
  std::size_t local(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>(((k - lo[2]) * extent(1) + (j - lo[1])) * extent(0) + (i - lo[0]));
  }
};

/// The index box of a lattice: [first, first + dims).
IndexBox index_box(const VoxelLattice& lattice);
/// `box` grown by `halo` voxels on every side, cut to the lattice `whole`.
IndexBox grow_within(const IndexBox& box, std::int64_t halo, const VoxelLattice& whole);
/// The lattice of the voxels of `box` (a part of `whole`, with `first` set).
VoxelLattice box_lattice(const VoxelLattice& whole, const IndexBox& box);

/// @brief A tiling for work that reads `halo` voxels around each tile (the clay, voxel/clay.hpp):
/// the fewest tiles whose window, the tile grown by the halo within the image, holds at most
/// `max_window_voxels`. Tiles are columns through z, or shorter along z when a column's window
/// does not fit. Throws InputError when not even an 8³ block fits with its halo.
TilePlan plan_tiles_with_halo(const VoxelLattice& whole, std::int64_t max_window_voxels, std::int64_t halo);

/// @brief The measures of voxel/measures.hpp gathered over the tiles of a whole image. Add every
/// tile once, in the plan's order (x fastest); then the results equal those of the whole image's
/// LabelVolume exactly: label counts, porosity profiles, pore–solid faces (within tiles and across
/// their shared faces) and the 6-connected porosity along each axis (a union-find over the tiles'
/// pore components, joined across shared faces). Memory: one tile's component ids while it is
/// added, the upper faces of the tiles still waiting for their neighbours, one entry per component.
class TiledMeasures {
 public:
  TiledMeasures(const VoxelLattice& whole, const TilePlan& plan);
  /// Add tile `t` (its labels, `tile.lattice` = tile_lattice(whole, plan, t)).
  void add(std::int64_t t, const LabelVolume& tile);

  std::array<std::int64_t, 4> label_counts() const { return counts_; }
  double label_fraction(Label label) const;
  double porosity() const { return label_fraction(Label::pore); }
  /// As porosity_profile(volume, axis) of the whole image.
  std::vector<double> porosity_profile(int axis) const;
  /// As connected_porosity(volume, axis) of the whole image.
  double connected_porosity(int axis);
  std::int64_t pore_solid_face_count() const { return faces_; }
  /// As specific_surface_per_m(volume) of the whole image.
  double specific_surface_per_m() const;

 private:
  struct Face {
    std::vector<std::int64_t> ids;  ///< global component id of each face voxel, -1 for solid
  };
  std::int64_t find(std::int64_t c);
  void unite(std::int64_t a, std::int64_t b);
  VoxelLattice whole_;
  TilePlan plan_;
  std::array<std::int64_t, 4> counts_{0, 0, 0, 0};
  std::array<std::vector<std::int64_t>, 3> profile_pores_;
  std::int64_t faces_ = 0;
  std::vector<std::int64_t> parent_;  ///< union-find over components
  std::vector<std::int64_t> size_;    ///< voxels of each component
  std::vector<std::uint8_t> touch_;   ///< bit 2a: on the whole image's low face of axis a, bit 2a+1: its high face
  std::map<std::pair<std::int64_t, int>, Face> upper_faces_;  ///< (tile, axis) → its upper face, until used
};

/// @brief The exact k-th smallest of a set of positive doubles offered in two passes over the same
/// values (each tile's critical κ, computed twice rather than held): pass 0 counts them in
/// buckets of their leading bits, pass 1 keeps only the bucket that holds the k-th. Memory: the
/// 2^20 bucket counts and one bucket's values. Equal values are ordered by a tie index offered
/// with each (the clay's voxel index), so that the k smallest are one well-defined set.
class KthSmallest {
 public:
  void offer(double v, std::int64_t tie = 0);  ///< one value of the current pass
  /// @brief End pass 0 and choose the bucket of the `k`-th smallest (1-based); false if fewer than
  /// k values were offered.
  bool choose(std::int64_t k);
  /// The k-th smallest, after pass 1.
  double result();
  /// The tie index of the k-th smallest (value, tie) pair, after result().
  std::int64_t result_tie() const { return tie_; }
  std::int64_t count() const { return total_; }

 private:
  static std::uint64_t bucket_of(double v);
  int pass_ = 0;
  std::vector<std::int64_t> buckets_ = std::vector<std::int64_t>(std::size_t{1} << 20, 0);
  std::int64_t total_ = 0, k_in_bucket_ = 0;
  std::uint64_t chosen_ = 0;
  std::int64_t tie_ = 0;
  std::vector<std::pair<double, std::int64_t>> kept_;
};

}  // namespace sedrock::voxel
