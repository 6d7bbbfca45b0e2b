// Options of the diagenesis stage (Sec. III.C: Eq. 16 cement, clay, measures, images), shared by
// sedrock-diagenesis and sedrock-reconstruct: read from a config with the same reader, unknown-key
// rejection and InputError messages as the DEM stages (keys: docs/config-reference.md,
// "sedrock-diagenesis"), and from sedrock-diagenesis's command line (CLI11, typed options).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "sedrock/stages/config.hpp"
#include "sedrock/voxel/cement.hpp"
#include "sedrock/voxel/clay.hpp"

namespace sedrock::app {

struct DiagenesisOptions {
  std::string pack;                                ///< pack CSV (required)
  std::optional<std::array<double, 6>> region_m;   ///< x0,x1,y0,y1,z0,z1 (m); default: the pack box
  double voxel_m = 5e-6;                           ///< voxel edge (m)
  voxel::CementParams cement{1.0, 1.0, 0.435};     ///< Eq. 16: ξ, ζ, κ (mm^(1-ζ))
  std::optional<double> target_porosity;           ///< final porosity (after cement and clay): solve κ
  bool cement_enabled = true;
  voxel::ClayParams clay;
  std::uint64_t seed = 1;                          ///< clay placement
  std::string out = "diagenesis-out";
  int threads = 0;                                 ///< 1..256; 0 (not given): all cores
  bool write_tiff = true, write_vdb = true, write_png = true, write_s2 = true;
  bool write_nrrd = false;                         ///< labels.nhdr + labels.raw (always in a tiled run)
  /// A bound on the run's memory (bytes; 0: none): an image that does not fit is computed tile by
  /// tile (voxel/tiles.hpp), with the same labels and measures (docs/voxel.md, "Images larger
  /// than memory").
  std::int64_t max_memory_bytes = 0;
  std::string config_source;
  /// A labels.vdb of this region and voxel size to start from instead of rasterizing the pack
  /// (the chain's clay stage starts from the cement stage's image); the pack still gives the
  /// grains (power cells, clay sites). Not a config key.
  std::string start_image;
};

/// @brief Bytes from "8G", "512M", "64K", "1T" (binary units: 8G = 8 GiB) or a whole number of
/// bytes; throws dem::InputError naming `field` for anything else, zero or negative.
std::int64_t parse_memory_bytes(const std::string& text, const std::string& field);

/// @brief Read the diagenesis keys under `prefix` ("" for sedrock-diagenesis's own file,
/// "diagenesis." in a chain) into `o`. With `with_paths` false, `pack` and `out` are not keys
/// (the chain sets them). Keys renamed with their units (voxel -> voxel_m, region -> region_m,
/// clay.flake_length -> clay.flake_length_m, ...) are refused with the new name.
void read_diagenesis_config(Config& cfg, const std::string& prefix, bool with_paths, DiagenesisOptions& o);

/// @brief Check every field (finite, in range, a pack given); throws dem::InputError naming it.
void check_diagenesis_options(const DiagenesisOptions& o);

/// "normal" or "parallel" (the clay flakes' orientation); throws dem::InputError naming `field`.
voxel::FlakeOrientation flake_orientation_of(const std::string& s, const std::string& field);

}  // namespace sedrock::app
