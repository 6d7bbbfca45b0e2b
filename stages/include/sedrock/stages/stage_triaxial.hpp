// The reconstructed rock's own compression test (sedrock-reconstruct --test triaxial): a central
// sub-volume of the compacted pack, its grains at the real 3D stiffness, bonded wherever the
// chain's Eq. 16 cement (or the grains' own interpenetration) joins two grains, tested by the
// triaxial protocol of sedrock-biaxial --dim 3 (servoed lateral walls at P3, platens at a constant
// strain rate). The rules, and why, are in docs/physics-choices.md ("Cement bonds").
#pragma once
#include <array>
#include <cstdint>
#include <string>

#include "sedrock/stages/config.hpp"
#include "sedrock/dem/bonds.hpp"
#include "sedrock/dem/compression_test.hpp"
#include "sedrock/dem/material.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/voxel/cement.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

struct TriaxialPlan {
  /// Sub-volume (m): x, y, z; 0 on an axis: automatic (the largest box of aspect 1:1:1.5 within
  /// 0.5 mm of the walls, floor and platen, at most 2 mm across).
  std::array<double, 3> size_m{0, 0, 0};
  double density_kg_m3 = 2650;            ///< the sediment's grain density
  double grain_kn_N_m = 8.0e10;           ///< the paper's 2D grain stiffnesses (per metre of thickness) ...
  double grain_kt_N_m = 5.3e10;           ///< ... turned into sphere contacts as sedrock-biaxial --dim 3 does
  double friction = 0.6;
  /// The law of unbonded contacts ([triaxial.contact]; default linear with the springs above);
  /// the cement bonds keep their linear springs under every law.
  dem::LawSettings contact;
  double local_damping = 0.5;
  dem::BondStrengths strengths;           ///< the paper's Gaussians (Pa)
  double max_bridge_gap_m = 20e-6;        ///< pairs farther apart are never bonded
  double bond_stiffness_factor = 1.0;     ///< kn_b = factor · kn_contact · A / (π R̄²)
  /// When the cement forms: "confined" (default; the bonds are cemented once P3 holds, as cement
  /// grows in the buried, loaded rock) or "unloaded" (bonded before the confinement, at zero stress).
  std::string cement_at = "confined";
  dem::CompressionPlan test;              ///< P3, rate, end strain (sedrock-biaxial's [test] keys)
  double voxel_m = 5e-6;                  ///< the chain's voxel size (the necks are measured at it)
  int threads = 1;
  std::uint64_t seed = 1;
  long checkpoint_every = 200000;
  double checkpoint_every_wall_s = 0;
  long progress_every = 20000;
  bool force = false;
};

/// @brief The `triaxial.*` keys of the chain's config (docs/config-reference.md), checked; unknown
/// keys are left for the caller's reject_unknown().
TriaxialPlan read_triaxial_plan(Config& cfg, int threads, std::uint64_t seed, long checkpoint_every,
                                double checkpoint_every_wall_s, bool force, double voxel_m);

/// @brief The test's sub-volume in `pack` (the compacted bed): `plan.size_m`, or automatic, centred
/// in the footprint and in the bed's height. Throws dem::InputError naming 'triaxial.size_m' if it
/// does not fit 0.5 mm away from the walls, floor and platen, or is under 6 Rmax a side.
dem::Box triaxial_sub_volume(const TriaxialPlan& plan, const dem::Pack& pack);

/// @brief Build the bonded specimen from `compacted` and the cement of `cement` (stage 3's ξ, ζ, κ),
/// test it, and write everything in `out` (genesis.bin/json, bonds_geometry.csv, specimen image,
/// then sedrock-biaxial's outputs: stress_strain.csv, cracks.csv, pictures, summary.json last).
/// A folder with checkpoint.bin is resumed; one with genesis.bin only is tested from it.
Json run_triaxial(const TriaxialPlan& plan, const dem::Pack& compacted, const voxel::CementParams& cement,
                  const std::string& out);

}  // namespace sedrock::app
