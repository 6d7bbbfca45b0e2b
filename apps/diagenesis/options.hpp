// Options of sedrock-diagenesis: a TOML config (unknown keys rejected) overridden by the command
// line. Every field is checked with a message that names it.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "sedrock/voxel/cement.hpp"
#include "sedrock/voxel/clay.hpp"

namespace sedrock::diagenesis {

struct Options {
  std::string pack;                      ///< pack CSV (required)
  std::optional<std::array<double, 6>> region_m;  ///< x0,x1,y0,y1,z0,z1; default: the pack box
  double voxel_m = 5e-6;
  voxel::CementParams cement{1.0, 1.0, 0.435};
  std::optional<double> target_porosity;  ///< final porosity (after cement and clay); solves κ
  bool cement_enabled = true;
  voxel::ClayParams clay;
  std::uint64_t seed = 1;
  std::string out = "diagenesis-out";
  int threads = 0;                        ///< 1..256; 0 (not given): all cores
  bool write_tiff = true, write_vdb = true, write_png = true, write_s2 = true;
  std::string config_source;
};

/// @brief Parse argv (and the --config file it names). Throws std::invalid_argument with a message
/// naming the field; returns nullopt if --help was printed.
std::optional<Options> parse_options(int argc, char** argv);

}  // namespace sedrock::diagenesis
