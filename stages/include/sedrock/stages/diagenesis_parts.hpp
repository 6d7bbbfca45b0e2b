// The pieces of the diagenesis stage that its whole-image run (stage_diagenesis.cpp) and its
// tiled run for images larger than memory (diagenesis_tiles.cpp) share: the inputs read and
// checked once, the measures both gather, and the summary both write.
#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "sedrock/dem/pack.hpp"
#include "sedrock/stages/diagenesis_options.hpp"
#include "sedrock/stages/summary.hpp"
#include "sedrock/voxel/cement.hpp"
#include "sedrock/voxel/clay.hpp"
#include "sedrock/voxel/geometry.hpp"

namespace sedrock::app {

/// The pack, its grains as voxel spheres (with periodic images) and the image's lattice.
struct DiagenesisInputs {
  dem::Pack pack;
  std::vector<voxel::Sphere> spheres;  ///< the grains and their periodic images
  double mean_radius_m = 0;            ///< R̄ of Eq. 16, over the pack's own grains
  voxel::VoxelLattice lattice;         ///< the whole image
};

/// @brief Read the pack and build the lattice of `o`; throws InputError for a 2D or empty pack or a
/// region outside the pack's box.
DiagenesisInputs prepare_diagenesis(const DiagenesisOptions& o);

/// What both runs measure on the final image (voxel/measures.hpp).
struct DiagenesisMeasures {
  double porosity_before = 0, porosity_after = 0;
  double grain_fraction = 0, cement_fraction = 0, clay_fraction = 0;
  std::array<double, 3> connected_porosity{0, 0, 0};
  double specific_surface_per_m = 0;
  std::array<std::vector<double>, 3> profiles;  ///< porosity of each slice normal to x, y, z
};

/// @brief summary.json's keys up to "config" (docs/file-formats.md): the measures, the cement's and
/// clay's parameters and the image. The caller adds files, timings and what else it did.
Json diagenesis_summary(const DiagenesisOptions& o, const DiagenesisInputs& in, const DiagenesisMeasures& m,
                        const voxel::CementParams& cement, std::size_t hidden_grains, const voxel::ClayStats& clay);

/// profiles.csv's text: each slice's porosity along x, y and z with its centre (m).
std::string diagenesis_profiles_csv(const voxel::VoxelLattice& lattice, const std::array<std::vector<double>, 3>& profiles);

/// Bytes a tiled run plans per voxel of a tile (the tile's grid, its dense copy, its pore component
/// ids and critical κ); measured against the peak resident size in docs/voxel.md.
inline constexpr double kTiledBytesPerVoxel = 16.0;
/// Bytes the clay adds per voxel of a window (its times, 8, and a dense copy, 1): a run with clay
/// plans kTiledBytesPerVoxel + kClayBytesPerVoxel.
inline constexpr double kClayBytesPerVoxel = 9.0;

/// @brief The most voxels a tile (with clay: a tile's window) may hold under `o.max_memory_bytes`,
/// given what this process holds already (the pack, the power cells): (bound − resident − the
/// tiles' shared faces − 64 MiB) / bytes_per_voxel. Throws InputError naming '--max-memory' when
/// that is below one 8³ block.
std::int64_t tile_capacity_voxels(const DiagenesisOptions& o, const voxel::VoxelLattice& lattice,
                                  double bytes_per_voxel = kTiledBytesPerVoxel);

/// @brief The diagenesis of `o` tile by tile (tiles of at most `max_tile_voxels`): the same labels
/// and measures as the whole-image run, labels written as NRRD (labels.nhdr, labels.raw), sections,
/// profiles.csv, summary.json (with "tiles"). With clay, `max_tile_voxels` bounds a tile's window
/// (the tile and the clay's halo). A start image is refused: it is read whole.
Json run_diagenesis_tiled(const DiagenesisOptions& o, const DiagenesisInputs& in,
                          const std::optional<voxel::CementGeometry>& geometry, std::int64_t max_tile_voxels,
                          std::chrono::steady_clock::time_point t0);

}  // namespace sedrock::app
