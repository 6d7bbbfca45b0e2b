// Options of the transport stage (permeability and formation factor of a label image), shared by
// sedrock-flow and sedrock-reconstruct --flow: the `[flow]` table of a config (keys and units:
// docs/config-reference.md, "sedrock-flow"), read with the same reader and unknown-key rejection
// as every stage, and sedrock-flow's command line, which overrides it.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sedrock/stages/config.hpp"
#include "sedrock/voxel/conduction.hpp"
#include "sedrock/voxel/stokes_lbm.hpp"

namespace sedrock::app {

struct FlowOptions {
  std::string image;                              ///< labels.tif (exclusive with pack)
  std::string pack;                               ///< pack.csv, rasterized at voxel_m
  std::optional<double> voxel_m;                  ///< the voxel edge (m): required with a pack, overrides the TIFF's
  std::optional<std::array<double, 6>> region_m;  ///< x0,x1,y0,y1,z0,z1 (m); default the whole image or pack box
  std::vector<int> axes{0, 1, 2};                 ///< flow axes (0 x, 1 y, 2 z)
  int refine = 1;                                 ///< split every voxel into refine³ before solving (1..8)
  bool periodic = false;                          ///< the box as a periodic cell on every axis
  int reservoir_layers = 4;                       ///< fluid layers of each reservoir
  voxel::StokesOptions stokes;                    ///< τ+, Λ, tolerance, check interval, step limit
  voxel::ConductionOptions conduction;            ///< CG tolerance and iteration limit
  bool conduction_enabled = true;
  double viscosity_pa_s = 1.0e-3;                 ///< the fluid's dynamic viscosity (water at 20 °C)
  double density_kg_m3 = 998.0;                   ///< the fluid's density (Reynolds number)
  double pressure_gradient_pa_per_m = 1.0e4;      ///< for the velocity field and Re (Stokes: k does not depend on it)
  double max_memory_bytes = 0;                    ///< refuse larger solves; 0: the machine's available memory
  int threads = 0;                                ///< 1..256; 0: every core
  bool write_velocity = true, write_png = true;
  std::string export_openfoam;                    ///< a folder: write an OpenFOAM case of the same geometry
  /// Lateral axes of the image that are periodic (not a key: the chain sets it for an image of a
  /// periodic pack whose region spans the period; a TIFF does not record it).
  std::array<bool, 3> image_periodic{false, false, false};
  std::string out = "flow-out";
  std::string config_source;
};

/// @brief Read the `flow.` keys of `cfg` into `o`. With `with_paths` false (the chain), `image`,
/// `pack` and `out` are not keys. Throws dem::InputError naming the key.
void read_flow_config(Config& cfg, bool with_paths, FlowOptions& o);

/// @brief Check every field; throws dem::InputError naming it (the config key or the flag).
void check_flow_options(const FlowOptions& o);

/// "x", "y", "z" or "all" into axis indices; throws dem::InputError naming `field`.
std::vector<int> parse_axes(const std::string& text, const std::string& field);


}  // namespace sedrock::app
