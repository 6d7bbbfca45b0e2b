// The DEM system: particles, walls, one pair loop, the integrator of Eq. 13-14, statistics and
// checkpoints. Public values are SI; the state is held in the paper's dimensionless units.
// System is the façade the protocols drive; its state lives in parts (Particles, WallSet,
// BondList, NeighborList, ThreadSplit, ForceScratch) and its code in one file per seam: system.cpp (grains,
// scales, settings, measures), system_walls.cpp, system_bonds.cpp, system_step.cpp (list, force
// evaluation, integrator), system_force_pass.hpp (the pair loop), checkpoint.cpp.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "sedrock/dem/bonds.hpp"
#include "sedrock/dem/contact_law.hpp"
#include "sedrock/dem/contact_batch.hpp"
#include "sedrock/dem/contact_models.hpp"
#include "sedrock/dem/material.hpp"
#include "sedrock/dem/neighbor_list.hpp"
#include "sedrock/dem/pair_scan.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/particles.hpp"
#include "sedrock/dem/scales.hpp"
#include "sedrock/dem/thread_split.hpp"
#include "sedrock/dem/wall.hpp"
#include "sedrock/dem/wall_set.hpp"

namespace sedrock::dem {

/// Everything that defines a run, SI.
struct SystemConfig {
  int dimension = 3;                      ///< 3 spheres, 2 disks (in the x-y plane)
  MaterialSI material;
  /// The law of unbonded contacts and its own SI constants (`contact.model`, contact_models.hpp).
  LawSettings contact;
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.81);  ///< body acceleration (2D: must have z = 0)
  double dt_s = 1e-6;                     ///< time step
  double skin_m = 0;                      ///< Verlet skin (0: 0.3 Rmax)
  double scale_radius_m = 0;              ///< R* of Eq. 12 (0: the largest grain at initialize())
  int threads = 1;
  int sort_every_builds = 20;             ///< spatial sort every this many list builds (0: never)
  double disk_thickness_m = 1.0;          ///< 2D: disk thickness for mass and stress
  bool dimensionless = true;              ///< false runs the same solver in SI (verification)
  bool allow_large_dt = false;            ///< --force: allow dt above sqrt(m_min/Kn)
  /// Periodic axes: a grain leaving [period_lo_m, period_hi_m) re-enters on the other side and
  /// pairs interact across the boundary (minimum image). No walls are made on a periodic axis
  /// (add_box_walls skips it); the period must hold at least three cells of 2 Rmax + skin.
  std::array<bool, 3> periodic{false, false, false};
  std::array<double, 3> period_lo_m{0, 0, 0}, period_hi_m{0, 0, 0};
  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
};

/// Per-step statistics (SI).
struct StepStats {
  double mean_unbalanced_N = 0;  ///< mean over grains of |contact + body force|
  double mean_contact_N = 0;     ///< mean over contacts of |contact force|
  double max_unbalanced_N = 0;
  double max_contact_N = 0;
  long contacts = 0;             ///< grain-grain contacts (intact bonds included)
  long wall_contacts = 0;
  double max_overlap_m = 0;
  long floating = 0;             ///< grains touching nothing (contact force exactly zero)
  /// The paper's equilibrium measure: mean unbalanced / mean contact force.
  double mean_ratio() const { return mean_contact_N > 0 ? mean_unbalanced_N / mean_contact_N : 1e300; }
  double max_ratio() const { return max_contact_N > 0 ? max_unbalanced_N / max_contact_N : 1e300; }
};

class System {
 public:
  explicit System(const SystemConfig& config);
  /// Throws InputError naming the first field of `config` out of range.
  static void validate_config(const SystemConfig& config);

  // ---- set-up (SI) ----
  /// @brief Add a grain at `x_m` with radius `r_m` (finite, > 0). Returns its index.
  int add_grain(const Vec3& x_m, double r_m, std::int64_t id);
  void add_pack(const Pack& pack);
  /// @brief Add a plane through `point_m` with unit `normal` into the domain. Returns its index.
  int add_wall(const Vec3& point_m, const Vec3& normal);
  /// The six (3D) or four (2D) walls of a box; order: x-, x+, y-, y+, z-, z+. With
  /// `follow_specimen` (needs `with_top`), each wall's loaded area is the current distance between
  /// the opposite walls of the other axes (× thickness in 2D), updated every step.
  void add_box_walls(const Box& box, bool with_top = true, bool follow_specimen = false);
  /// Finalize: scales from the largest grain, time-step check, first force evaluation.
  /// Called automatically by the first step(); may be called again after adding grains.
  void initialize();

  // ---- walls (SI) ----
  Wall& wall(int i) { return walls_.planes[std::size_t(i)]; }
  const Wall& wall(int i) const { return walls_.planes[std::size_t(i)]; }
  int wall_count() const { return int(walls_.size()); }
  void set_wall_velocity(int i, const Vec3& v_m_s);
  void set_wall_servo(int i, double target_stress_pa, double gain_m_per_s_pa, double max_speed_m_s);
  /// @brief Stress servo with PFC's gain, recomputed every step from the wall's contacts:
  /// v = G (σ_target − σ) into the domain, G = α_s A / (kn N_c Δt), |v| ≤ max_speed. α_s in (0, 0.8].
  void set_wall_servo_pfc(int i, double target_stress_pa, double alpha_s, double max_speed_m_s);
  /// Integral action of a PFC servo (0 off): v = G (e + ki Σe) over the steps since set.
  void set_wall_servo_integral(int i, double ki);
  void set_wall_area(int i, double area_m2);
  void set_wall_friction(int i, double friction);
  Vec3 wall_point_m(int i) const;
  Vec3 wall_velocity_m_s(int i) const { return walls_.planes.at(std::size_t(i)).velocity * V_; }
  double wall_area_m2(int i) const { return walls_.planes.at(std::size_t(i)).area * L_ * L_; }
  double wall_stress_pa(int i) const;
  double wall_normal_force_N(int i) const;

  // ---- changing the grains during a run (specimen genesis) ----
  /// @brief Multiply the radius of grain `i` (or of every grain, i < 0) by `factor` > 0; mass and
  /// moment of inertia follow (same density). The Verlet list is rebuilt once the growth since the
  /// last build eats up half the skin.
  void scale_radii(double factor, int i = -1);
  /// Grain-grain friction μ from now on (walls keep theirs if set explicitly).
  void set_grain_friction(double mu);
  /// PFC local damping coefficient in [0, 1) and fluid drag α (1/s) from now on.
  void set_damping(double local_damping, double alpha_per_s);
  /// Threads for the force and integration loops from now on (1..256; results do not depend on it).
  void set_threads(int threads);
  /// A new time step (s), checked against the stability limit like the first.
  void set_time_step(double dt_s);
  /// Contacts of each grain (index order): grain-grain pairs touching or bonded, plus walls if asked.
  std::vector<int> contact_counts(bool include_walls) const;
  /// Free-form state of the protocol that drives this system, saved in checkpoints with it.
  void set_protocol_state(const std::string& s) { protocol_state_ = s; }
  const std::string& protocol_state() const { return protocol_state_; }

  // ---- bonds (paper Sec. IV) ----
  /// @brief Bond grains `i` and `j` (indices) with strengths in Pa; the force limits are Sc·A and
  /// Ss·A with A = 2 min(Ri, Rj) t (2D) or π min(Ri, Rj)² (3D). A pair apart starts at zero force
  /// (its gap is stored), a pair in contact keeps its force. Initializes the system if needed.
  /// Returns the bond index. Throws InputError for a repeated pair or bad strengths.
  int add_bond(int i, int j, double normal_strength_pa, double shear_strength_pa);
  /// A bond of given geometry (SI): a cement bond of the reconstructed rock (docs/physics-choices.md).
  struct BondSpec {
    double normal_strength_pa = 0, shear_strength_pa = 0;
    double area_m2 = 0;            ///< 0: the contact bond's 2 min(R) t (2D) or π min(R)² (3D)
    double kn_N_m = 0, kt_N_m = 0; ///< the bond's own springs; 0: the contact's
    /// The pair's present overlap carries no force: as a bond, and its contact (before and after
    /// the bond) pushes only beyond it (a pair apart starts at zero force either way). Needs kn_N_m.
    bool force_free = false;
    /// Not cemented yet: the pair is an ordinary contact (beyond its force-free overlap) until
    /// cement_pending_bonds() (the cement forms in the loaded rock). Needs kn_N_m.
    bool pending = false;
  };
  int add_bond(int i, int j, const BondSpec& spec);
  /// @brief New strengths (Pa) for bond `b`, the force limits Sc·A and Ss·A from its stored area:
  /// a saved specimen tested with other strengths (redraw_bond_strengths). Throws InputError for a
  /// bond index out of range or a strength that is not finite and positive.
  void set_bond_strengths(int b, double normal_strength_pa, double shear_strength_pa);
  /// Forces evaluated again at the present state without advancing any history (a zero-length
  /// step): after force-free bonds were added to a system whose forces were already evaluated, so
  /// that the first step does not kick with the old contact forces. step() calls it when needed.
  void refresh_forces();
  /// Pending bonds become intact at the present state (their springs unloaded); returns how many.
  long cement_pending_bonds();
  /// Grain index pairs (i < j) closer than `gap_m` surface to surface (overlapping included).
  std::vector<std::pair<int, int>> pairs_within_gap(double gap_m);
  std::size_t bond_count() const { return bonds_.size(); }
  long intact_bond_count() const { return bonds_.count(BondState::Intact); }
  long broken_bond_count(BondState s) const { return bonds_.count(s); }
  const BondList& bonds() const { return bonds_; }
  /// Bond area (m²) and the grain ids of bond `b`.
  double bond_area_m2(int b) const;
  /// The contact bond's area (2 min(R) t in 2D, π min(R)² in 3D) into every bond: checkpoints of
  /// formats before 4 did not store it.
  void set_contact_bond_areas();
  std::int64_t bond_grain_id(int b, int which) const;
  /// Bonds never break (the elastic check, `--no-break`).
  void set_bonds_unbreakable(bool v) { bonds_unbreakable_ = v; }
  /// Breaks since the last call, in the order they happened (SI), then cleared.
  std::vector<BondBreakEvent> take_bond_breaks();

  // ---- running ----
  void step();
  void run(long steps);
  long step_count() const { return step_; }
  double time_s() const { return time_ * (dimensionless_ ? scales_.time_s() : 1.0); }
  const StepStats& stats() const { return stats_; }
  /// @brief Compute stats() only every `k` steps (1: every step, the default). The force sums for
  /// the unbalanced-force ratio cost a square root per contact; protocols that check every k
  /// steps set this. Wall forces are always computed.
  void set_stats_interval(long k) { stats_interval_ = k < 1 ? 1 : k; }
  double dt_s() const { return config_.dt_s; }

  // ---- results (SI) ----
  std::size_t size() const { return p_.size(); }
  Pack to_pack(const Box& box) const;
  Vec3 position_m(int i) const { return p_.x[std::size_t(i)] * L_; }
  Vec3 velocity_m_s(int i) const { return p_.v[std::size_t(i)] * V_; }
  Vec3 angular_velocity_rad_s(int i) const { return p_.w[std::size_t(i)] / T_; }
  double radius_m(int i) const { return p_.r[std::size_t(i)] * L_; }
  double mass_kg(int i) const { return p_.m[std::size_t(i)] * M_; }
  std::int64_t id(int i) const { return p_.id[std::size_t(i)]; }
  int index_of_id(std::int64_t id) const;
  void set_velocity(int i, const Vec3& v_m_s) { p_.v[std::size_t(i)] = v_m_s / V_; }
  void set_angular_velocity(int i, const Vec3& w) { p_.w[std::size_t(i)] = w * T_; }
  void set_position(int i, const Vec3& x_m);
  double kinetic_energy_J() const;
  /// Elastic energy stored in the normal and tangential springs (J).
  double elastic_energy_J() const;
  /// Grains whose centre lies behind a wall by more than their diameter: they have passed through
  /// it (a time step far too large lets a fast grain jump a wall in one step).
  long grains_behind_walls() const;
  /// Mean coordination number (grain-grain contacts ×2 / grains; walls excluded).
  double coordination_number() const;
  /// Overlap depths of all grain-grain contacts (m).
  std::vector<double> overlaps_m() const;
  const Scales& scales() const { return scales_; }
  const SystemConfig& config() const { return config_; }
  /// ᾱ = α T* (Eq. 12) and C (Eq. 15) actually used.
  double alpha_bar() const { return config_.material.alpha_per_s * scales_.time_s(); }
  double gravity_number() const { return scales_.gravity_number(config_.gravity_m_s2.norm()); }
  /// Stability limit of the contact law (s): sqrt(m_min / Kn) for the linear law.
  double critical_dt_s() const;
  /// How the contact law computes that limit, for messages ("sqrt(m_min/Kn)").
  const char* critical_dt_rule() const;
  const Particles& particles() const { return p_; }
  long neighbor_builds() const { return nlist_.builds; }
  /// Pairs in the neighbour list now (each pair once), for benchmarks and diagnostics.
  std::size_t listed_pairs() const { return nlist_.pair_count(); }

  // ---- checkpoint ----
  /// Which app and stage this state belongs to ("sedrock-biaxial/loading"); saved in checkpoints.
  void set_producer(const std::string& p) { producer_ = p; }
  const std::string& producer() const { return producer_; }
  /// @brief Write the complete state (bitwise restart) atomically to `path`: versioned, field by
  /// field, with a checksum.
  void save_checkpoint(const std::string& path) const;
  /// @brief Restore a state written by save_checkpoint (config, walls, bonds included). With a
  /// non-empty `expected_producer`, a checkpoint of another app or stage is refused. Throws
  /// InputError on a foreign, truncated, corrupt or unsupported file.
  static System load_checkpoint(const std::string& path, const std::string& expected_producer = "");
  /// The same from the bytes of a checkpoint file (`source` names it in errors).
  static System parse_checkpoint(const std::string& data, const std::string& source,
                                 const std::string& expected_producer = "");
  /// The 64-bit FNV-1a checksum a checkpoint ends with (of every byte before it).
  static std::uint64_t checkpoint_checksum(const char* data, std::size_t n);

 private:
  friend struct CheckpointIO;
  /// Forces and torques of the current state; with `second_kick` also the closing half kick of
  /// step(), fused into the same parallel region.
  void compute_forces(bool second_kick);
  /// One time step with the contact evaluator `Model` (one parallel region, see system.cpp).
  template <class Model, bool Periodic>
  void step_with();
  /// Threads of the pair loop: config threads, at most one per 64 grains.
  int thread_count() const;
  /// Per-thread buffers of a force pass, and the split.
  void prepare_force_pass(int nt);
  /// The force pass of thread `tid` of `nt`, called inside a parallel region of nt threads.
  template <class Model, bool Periodic>
  void force_pass(int tid, int nt, bool second_kick, bool want_stats);
  struct PairBlock;
  struct ForcePartial;
  /// The block of rows [i0, i1) of the pair loop: its scan into `block` and its batch of contacts
  /// evaluated under `Model` (their forces and torques in the batch, their histories in the list).
  template <class Model>
  void evaluate_block(const PairScanInput& scan_in, int i0, int i1, const typename Model::Params& law,
                      PairBlock& block);
  /// The forces of `block` (rows [i0, i1)) applied in list order by thread `tid` (bonds and cement contacts evaluated
  /// in turn), with the rows' body forces; `S` the 27 image shifts of a periodic run.
  template <class Model, bool Periodic>
  void apply_block(int tid, int i0, int i1, const typename Model::Params& law, const PairBlock& block,
                   const Vec3* S, bool want, ForcePartial& a);
  /// What a pair evaluation hands back to the pair loop: the force on j, the normal and the lever
  /// arms to the contact point, the overlap (for the statistics).
  struct PairResult {
    Vec3 force, nrm;
    double ai, aj, overlap;
  };
  /// An intact bond's pair (pair_kind::Bonded) of row i, list slot k: the bond law (with a cement
  /// bond's contact under `Model`), its break recorded into `broke`.
  template <class Model>
  PairResult bonded_pair(int i, int j, int k, const Vec3& d, double d2, const typename Model::Params& law,
                         const ContactParams& bond_law, std::vector<BondBreakEvent>& broke);
  /// A cement contact's pair (pair_kind::CementContact) of row i, list slot k, under `Model`: false
  /// when it does not press (nothing to apply), else its result in `out`.
  template <class Model>
  bool cement_contact_pair(int i, int j, int k, const Vec3& d, double d2, const typename Model::Params& law,
                           PairResult& out);
  /// The grain-wall contacts of rows [lo, hi) under `Model`, into scratch_.walls of thread `tid`.
  template <class Model>
  void wall_pass(int tid, int lo, int hi, bool want);
  /// The end of a thread's force pass: the barrier, the deferred cross-range forces, the 2D
  /// projection, the second half kick and the unbalanced-force statistics of rows [lo, hi).
  void close_rows(int nt, int lo, int hi, bool second_kick, bool want, ForcePartial& a);
  /// After the region: bond breaks, wall forces and statistics, combined in thread order.
  void finish_force_pass(int nt, bool want_stats);
  bool stats_wanted() const;
  /// Rebuild the Verlet list (parallel pair search), the wall candidates and the references.
  void rebuild_list();
  /// The periodic axes in solver units (from config_), set at initialize() and after loading.
  void set_periodicity();
  /// Listed pair k of row i: x_j (through its periodic image) - x_i, solver units.
  Vec3 pair_vector(std::size_t i, int k) const;
  /// `d` reduced to its minimum image along the periodic axes.
  Vec3 min_image(Vec3 d) const;
  void validate_after_load(const std::string& path) const;

  SystemConfig config_;
  Scales scales_;
  bool dimensionless_ = true;
  bool initialized_ = false;
  double L_ = 1, T_ = 1, V_ = 1, F_ = 1, M_ = 1;  // unit conversions to SI
  std::size_t law_index_ = 0;                     // config_.contact.model in ContactLaws
  LawParams law_;                                 // the contact law's constants, solver units
  ContactParams bond_law_;                        // the contact bonds' linear constants ([material]), solver units
  double alpha_ = 0, dt_ = 0;                      // solver units
  double spin_alpha() const { return config_.material.spin_drag ? alpha_ : 0.0; }  // the drag on ω
  Vec3 g_ = Vec3::Zero();                          // solver units
  Particles p_;
  NeighborList nlist_;
  Periodicity per_;                                // periodic axes, solver units (none by default)
  WallSet walls_;                                  // the walls, their histories and candidates
  ThreadSplit split_;                              // the rows of each thread of the pair loop
  long step_ = 0;
  double time_ = 0;
  StepStats stats_;
  long stats_interval_ = 1;
  bool stats_valid_ = false;
  struct Deferred {
    int j;
    Vec3 f, t;
  };
  struct WallPartial {
    Vec3 force = Vec3::Zero();
    int contacts = 0;
    double sum_abs = 0, max_abs = 0;
    double stiffness = 0;  // Σ of the law's tangent stiffness over the contacts
  };
  struct ForcePartial {  // a thread's share of the step statistics
    double sum_c = 0, max_c = 0, max_ov = 0, sum_u = 0, max_u = 0;
    long nc = 0, floating = 0;
  };
  /// A thread's block of rows in the pair loop (system_force_pass.hpp), on cache lines of its own:
  /// the batch counts two threads set would otherwise share a line.
  struct alignas(64) PairBlock {
    ContactBatch batch;             // the block's touching pairs
    std::vector<int> events;        // the block's non-apart list slots, in list order
    std::vector<int> row_events;    // per row of the block: the end of its events
    int n_events = 0;               // the block's events (its touching pairs, bonds and cement contacts)
    /// Room for `pairs` listed pairs in `rows` rows (and 8 slots more: the scan stores whole vectors).
    void reserve(int pairs, int rows) {
      if (int(events.size()) < pairs + 8) {
        events.resize(std::size_t(pairs) + 8);
        batch.reserve(pairs + 8);
      }
      if (int(row_events.size()) < rows) row_events.resize(std::size_t(rows));
    }
  };
  /// The per-thread buffers of one force pass (prepare_force_pass sizes them; nothing in them
  /// outlives the step).
  struct ForceScratch {
    std::vector<std::vector<Deferred>> deferred;      // [thread] forces on another thread's rows
    std::vector<WallPartial> walls;                   // [thread][wall]
    std::vector<ForcePartial> stats;                  // [thread]
    std::vector<std::vector<BondBreakEvent>> breaks;  // [thread] breaks of this step (solver units)
    std::vector<PairBlock> blocks;                    // [thread]
    std::vector<double> packed_storage;               // per grain (x, y, z, R) for the vector scan,
    double* packed = nullptr;                         // from a 32-byte boundary (null: not used)
    std::vector<double> motion_storage;               // per grain (v, R, ω, 1/m) for the batch geometry,
    double* motion = nullptr;                         // from a 64-byte boundary (null: not used)
    bool packed_fresh = false;                        // `packed` and `motion` hold this step's state
    bool forces_zeroed = false;                       // the drift zeroed the forces and torques
  };
  /// Listed pairs per block of rows of the pair loop (unless one row alone holds more).
  static constexpr int kBatchPairs = 256;
  ForceScratch scratch_;
  BondList bonds_;
  // The bonded pairs' keys (tag_a << 32 | tag_b), so that add_bond refuses a duplicate in O(1);
  // rebuilt from bonds_ whenever their counts differ (a loaded checkpoint).
  std::unordered_set<std::uint64_t> bond_keys_;
  bool bonds_unbreakable_ = false;
  bool forces_stale_ = false;  // force-free bonds added after the last force evaluation
  std::vector<BondBreakEvent> breaks_;                      // since the last take_bond_breaks() (SI)
  std::string producer_;                                     // app/stage that wrote a checkpoint
  std::string protocol_state_;                               // the driving protocol's own state
  double growth_since_build_ = 0;                            // largest radius growth since the list build
};

}  // namespace sedrock::dem
