// The label image of a region: an OpenVDB Int32 grid (hidden behind a small wrapper) holding one
// label per voxel — 0 pore, 1 grain, 2 cement, 3 clay — plus a dense copy for the measures.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sedrock/voxel/geometry.hpp"

namespace sedrock::voxel {

/// Voxel labels, as stored in the grid, the TIFF and the `.vdb`.
enum class Label : std::uint8_t { pore = 0, grain = 1, cement = 2, clay = 3 };

/// Edge of a block in voxels: blocks are OpenVDB leaf nodes (8³), the unit of parallel work.
inline constexpr int kBlockDim = 8;
inline constexpr int kBlockVoxels = kBlockDim * kBlockDim * kBlockDim;

/// @brief Index of voxel (x, y, z) inside a block buffer (x fastest), each in [0, 8).
inline int block_local_index(int x, int y, int z) { return (z * kBlockDim + y) * kBlockDim + x; }

/// @brief A dense copy of the labels (x fastest, then y, then z): what the measures read.
struct LabelVolume {
  VoxelLattice lattice;
  std::vector<std::uint8_t> labels;
  std::size_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>((k * lattice.dims[1] + j) * lattice.dims[0] + i);
  }
  std::uint8_t at(std::int64_t i, std::int64_t j, std::int64_t k) const { return labels[index(i, j, k)]; }
};

/// @brief Label grid over a lattice. Storage is an openvdb::Int32Grid whose index (i,j,k) is voxel
/// (i,j,k) of the lattice; pore is the inactive background 0, other labels are active values.
/// Voxels outside the lattice always read as pore. Reads are thread-safe; writes are not.
class LabelGrid {
 public:
  /// An all-pore grid over `lattice`.
  explicit LabelGrid(const VoxelLattice& lattice);
  ~LabelGrid();
  LabelGrid(LabelGrid&&) noexcept;
  LabelGrid& operator=(LabelGrid&&) noexcept;
  LabelGrid(const LabelGrid& other);
  LabelGrid& operator=(const LabelGrid& other);

  const VoxelLattice& lattice() const { return lattice_; }
  /// Number of blocks along each axis (ceil(dims / 8)).
  std::array<std::int64_t, 3> block_dims() const;

  /// Label of voxel (i, j, k); pore outside the lattice. Slow path (one tree lookup).
  Label get(std::int64_t i, std::int64_t j, std::int64_t k) const;
  /// Set one voxel; ignored outside the lattice. Not thread-safe.
  void set(std::int64_t i, std::int64_t j, std::int64_t k, Label label);

  /// @brief Copy block (bx, by, bz) into `out` (kBlockVoxels labels, block_local_index order).
  /// Thread-safe.
  void read_block(std::int64_t bx, std::int64_t by, std::int64_t bz, std::uint8_t* out) const;
  /// @brief Replace block (bx, by, bz) with `labels`; voxels outside the lattice are stored as pore.
  /// A uniform block becomes an OpenVDB tile. Not thread-safe.
  void write_block(std::int64_t bx, std::int64_t by, std::int64_t bz, const std::uint8_t* labels);

  /// @brief Block callback: receives block (bx, by, bz) with its current labels in `labels`
  /// (block_local_index order), edits them in place and returns true if it changed any.
  using BlockFn = std::function<bool(std::int64_t bx, std::int64_t by, std::int64_t bz, std::uint8_t* labels)>;
  /// @brief Run `fn` on every block of the lattice, in parallel (TBB) over chunks of blocks, then
  /// store the changed blocks (serially, between chunks). `fn` must read nothing but its arguments
  /// and shared read-only data; it must be safe to call concurrently.
  void update_blocks(const BlockFn& fn);

  /// @brief Read-only block callback: block (bx, by, bz) and a copy of its labels.
  using BlockVisitFn = std::function<void(std::int64_t bx, std::int64_t by, std::int64_t bz, const std::uint8_t* labels)>;
  /// @brief Run `fn` on every block, in parallel (TBB); the grid is not changed.
  void visit_blocks(const BlockVisitFn& fn) const;

  /// Voxel count per label (index = label value) over the lattice.
  std::array<std::int64_t, 4> label_counts() const;
  /// Dense copy (LabelVolume::labels has lattice.count() entries).
  LabelVolume to_volume() const;
  /// Bytes held by the tree (OpenVDB memUsage).
  std::size_t memory_bytes() const;

  /// @brief Write an OpenVDB file holding one Int32Grid named `labels`; its transform maps index
  /// (i,j,k) to the voxel centre origin + (i+½,j+½,k+½)·h (OpenVDB's cell-centred convention),
  /// in millimetres (metadata `sedrock_transform_unit` = "mm": OpenVDB treats a metre-scale map of
  /// voxels under 10 µm as singular). Metadata also holds `sedrock_voxel_size_m`,
  /// `sedrock_origin_m` (lower corner of voxel 0) and `sedrock_dims`.
  /// Written to `path.tmp` and renamed. Throws IoError.
  void write_vdb(const std::string& path) const;
  /// @brief Read a file written by write_vdb (grid `labels`, lattice from its metadata).
  static LabelGrid read_vdb(const std::string& path);

  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  VoxelLattice lattice_;
  std::unique_ptr<Impl> impl_;
};

/// @brief A LabelGrid from a dense volume (the inverse of to_volume()).
LabelGrid grid_from_volume(const LabelVolume& volume);

}  // namespace sedrock::voxel
