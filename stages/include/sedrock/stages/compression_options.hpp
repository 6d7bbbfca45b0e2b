// sedrock-biaxial's inputs: the TOML config (every key in docs/config-reference.md) and the command
// line, merged and validated before any work, into one RunSpec (SI units).
#pragma once
#include <cstdint>
#include <set>
#include <string>

#include "sedrock/stages/config.hpp"
#include "sedrock/dem/bonds.hpp"
#include "sedrock/dem/compression_test.hpp"
#include "sedrock/dem/specimen.hpp"
#include "sedrock/dem/system.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

enum class DampingMode { Local, Viscous };

struct RunSpec {
  std::string config_path, out, specimen_path;
  std::string genesis_path;  ///< --genesis: a bonded specimen saved by an earlier run (genesis.bin)
  bool resume = false, force = false, no_break = false;
  int dimension = 2;
  double scale = 1.0;                 ///< --scale: width and height (and depth) × S, grains × S^d
  std::uint64_t seed = 1;
  dem::SpecimenPlan specimen;
  dem::CompressionPlan test;
  dem::BondStrengths strengths;
  dem::SystemConfig system;           ///< contact stiffnesses (grain stiffnesses in series), dt, threads
  double grain_kn_N_m = 8.0e10, grain_kt_N_m = 5.3e10;  ///< PFC "ball" stiffnesses (2D: per metre of thickness)
  DampingMode damping = DampingMode::Local;
  double local_damping = 0.5;         ///< ᾱ read as PFC local damping
  double alpha_bar = 0.5;             ///< viscous mode: α = ᾱ / T*
  double bonding_gap_m = 1e-6;
  /// Friction coefficient of the two platens (the walls of the loading axis) during the test; the
  /// lateral walls stay frictionless. 0 (the default): frictionless platens, as PFC's biaxial test.
  double platen_friction = 0;
  /// With --genesis: every bond's strengths drawn again from `strengths` and the run's seed, as the
  /// genesis draws them (`bonds.redraw`): the same grains and bonds with another spread or ratio.
  bool redraw_strengths = false;
  double max_specimen_overlap = 0.05; ///< --specimen: largest overlap / smaller radius accepted
  long checkpoint_every = 200000;
  double checkpoint_every_wall_s = 0;  ///< also a checkpoint every this many wall seconds (0: off)
  long progress_every = 20000;
  bool max_strain_given = false;
};

/// The command line's values that override config keys, and which flags were given.
struct BiaxialFlags {
  std::string damping;
  double scale = -1, rate = -1, p3 = -1, max_strain = -1, checkpoint_wall = -1;
  long long seed = -1;
  long checkpoint_every = -1;
  int threads = -1, dim = -1;
  std::set<std::string> given;  ///< the flags given ("--seed", …); the others take the config's value
};


/// @brief Fill `spec` from the config `c` and the flags `f` (a flag given wins over its key; an
/// empty BiaxialFlags takes everything from the config): every key read, checked and unknown keys
/// refused, as read_run_spec does. spec's paths and switches (out, specimen_path, genesis_path,
/// resume, force, no_break) are the caller's. Throws InputError naming the field.
void read_run_spec_config(Config& c, const BiaxialFlags& f, RunSpec& spec);

/// The spec as JSON for summary.json ("config").
Json run_spec_json(const RunSpec& spec);

/// Wave transit time H0/c (s) with c = sqrt(E/ρ_b) from the contact stiffness (E ≈ kn/t in 2D,
/// kn/(2 R̄) in 3D) and the bulk density of the specimen; and the loading time to a peak at ε = 0.6%.
double wave_transit_time_s(const RunSpec& spec, double height_m, double porosity);

}  // namespace sedrock::app
