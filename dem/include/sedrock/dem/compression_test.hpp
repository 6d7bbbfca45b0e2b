// The constant-lateral-stress compression test of the paper's Sec. IV (biaxial in 2D, triaxial in
// 3D) on a bonded specimen in a box of walls (make_specimen / specimen_from_pack + install_bonds).
//
//   confine(): all walls are servoed to the confining stress P3 (PFC gain) until it holds;
//   load():    strains are zeroed, the two platens (the walls of the last axis) move toward each other
//              at a constant strain rate (each at ε̇ H0 / 2), the lateral walls keep P3.
// Stresses come from the wall forces over the current specimen size (σ1 on the platens, σ3 on the
// lateral walls); ε1 = (H0 − H)/H0, lateral strain from the lateral walls (compression positive),
// volumetric strain 1 − V/V0. Every broken bond is recorded with the axial strain at which it broke.
#pragma once
#include <string>
#include <vector>

#include "sedrock/dem/bonds.hpp"
#include "sedrock/dem/run_hooks.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::dem {

struct CompressionPlan {
  double confining_stress_pa = 28e6;  ///< P3
  double strain_rate_per_s = 1.0;     ///< ε̇ of the platens
  /// End of loading: > 0 an explicit axial strain; <= 0 automatic: max(min_end_strain,
  /// end_over_peak · ε_peak) once the peak is seen, else `no_peak_strain`.
  double max_strain = 0;
  double min_end_strain = 0.008;
  double end_over_peak = 1.3;
  double no_peak_strain = 0.03;
  double peak_drop = 0.05;            ///< the peak counts once q is this fraction below its running max
  double servo_alpha = 0.5;           ///< PFC servo gain factor α_s (<= 0.8)
  double servo_max_speed_m_s = 5.0;   ///< cap on a servo wall's speed (m/s): 0.5 let a post-peak burst push σ3 6% off P3
  double servo_integral_gain = 0.1;   ///< integral action of the lateral servo while loading (0: PFC's pure P)
  double confine_tolerance = 0.002;   ///< confinement holds when every wall is within this of P3 ...
  long confine_hold_steps = 2000;     ///< ... for this many consecutive steps
  long confine_max_steps = 2'000'000;
  long sample_every = 50;             ///< steps between stress-strain samples (stresses averaged over them)
  long max_steps = 200'000'000;
};

struct StressStrainSample {
  long step = 0;
  double time_s = 0;
  double axial_strain = 0, lateral_strain = 0, volumetric_strain = 0;
  double sigma1_pa = 0, sigma3_pa = 0, q_pa = 0;
  long broken = 0, broken_tension = 0, broken_shear = 0;
};

/// A broken bond during loading with the axial strain at its break (the paper's micro-crack).
struct CrackEvent {
  BondBreakEvent event;
  double axial_strain = 0;
  double length_m = 0;                 ///< 2 min(Ra, Rb)
  std::int64_t grain_a = 0, grain_b = 0;
};

/// @brief The plan's checks alone (P3 > 0, rate > 0, ...; an InputError names the field), for an
/// app to run before any work; the CompressionTest constructor runs them too.
void check_compression_plan(const CompressionPlan& plan);

enum class TestPhase { Confining = 0, Loading = 1, Done = 2 };

class CompressionTest {
 public:
  /// @brief `sys` must hold the box walls of a specimen (order x-, x+, y-, y+[, z-, z+]) with
  /// specimen-following areas. Validates the plan (P3 > 0, rate > 0, ...; InputError names the field).
  CompressionTest(System& sys, const CompressionPlan& plan);

  /// Servo every wall to P3 until it holds (confine_tolerance for confine_hold_steps). Returns false
  /// if confine_max_steps passed first. Bonds broken here are counted, not recorded as cracks.
  /// Pending cement bonds are cemented then, before the strains are zeroed (the cement formed in
  /// the loaded rock; sedrock-reconstruct --test triaxial).
  bool confine(const RunHooks& hooks = {});
  /// Load to the end strain. Callable again after a restore (continues where it stopped).
  void load(const RunHooks& hooks = {});

  TestPhase phase() const { return phase_; }
  const std::vector<StressStrainSample>& samples() const { return samples_; }
  const std::vector<CrackEvent>& cracks() const { return cracks_; }
  long bonds_at_loading_start() const { return bonds_at_start_; }
  long bonds_broken_confining() const { return broken_confining_; }
  long bonds_cemented_after_confining() const { return cemented_; }
  /// Reference sizes at the start of loading (m): extent along each axis.
  const std::array<double, 3>& reference_size_m() const { return size0_; }
  bool peak_seen() const { return peak_index_ >= 0; }
  int peak_index() const { return peak_index_; }
  double end_strain() const;
  /// Max |σ3 − P3| / P3 over the loading samples.
  double confining_max_deviation() const;
  long confine_steps() const { return confine_steps_; }

  /// Current measures (SI): strains from wall positions, stresses from wall forces.
  StressStrainSample measure() const;

  /// Serialize the protocol's state (phase, references, samples, cracks) into the system's
  /// protocol_state (so that a checkpoint carries it), and restore it.
  void store_state();
  void restore_state();

 private:
  void record_breaks(bool loading);
  int axial() const { return nd_ - 1; }
  double extent(int a) const;
  System& sys_;
  CompressionPlan plan_;
  int nd_ = 2;
  TestPhase phase_ = TestPhase::Confining;
  std::array<double, 3> size0_{0, 0, 0};
  double time0_s_ = 0;
  long bonds_at_start_ = 0, broken_confining_ = 0, confine_steps_ = 0, cemented_ = 0;
  std::vector<StressStrainSample> samples_;
  std::vector<CrackEvent> cracks_;
  double q_max_ = -1e300;
  int q_max_index_ = -1;
  int peak_index_ = -1;
  long broken_t_ = 0, broken_s_ = 0;
  // Wall stresses summed over the steps since the last sample: a sample reports their mean (a load
  // cell's reading over the sampling window, not one step's contact chatter).
  double sum_s1_ = 0, sum_s3_ = 0;
  long sum_n_ = 0;
};

}  // namespace sedrock::dem
