// The linear spring-dashpot-slider law (Eq. 6-9, damping Eq. 4, 10-11) as a law of the interaction
// layer (contact_models.hpp): it owns its constants (read from [material]: kn_N_m, kt_N_m,
// friction, cohesion_N, beta_s, gamma_n_per_s), their conversion to solver units, its stable time
// step sqrt(m_min/Kn), its stiffness for the servo, its energy and its checkpoint fields. The force
// itself is linear_contact() (contact_law.hpp), which the contact bonds share, and over a batch of
// pairs linear_contact_batch() (contact_batch.cpp), which gives the same bits.
#pragma once
#include <cmath>
#include <vector>

#include "sedrock/dem/contact_batch.hpp"
#include "sedrock/dem/contact_law.hpp"
#include "sedrock/dem/material.hpp"
#include "sedrock/dem/pair_geometry.hpp"
#include "sedrock/dem/scales.hpp"

namespace sedrock::dem {

struct LinearLaw {
  static constexpr const char* name = "linear";
  /// Rule of the stable step, for messages.
  static constexpr const char* critical_dt_rule = "sqrt(m_min/Kn)";
  using Params = ContactParams;  ///< solver units

  /// No keys of its own in [contact]: the linear law reads [material].
  static const std::vector<LawKey>& keys() {
    static const std::vector<LawKey> none;
    return none;
  }
  /// [material] is validated by System::validate_config; nothing more to check.
  static void validate(const MaterialSI&, const LawSettings&, int /*dimension*/) {}
  /// K* of the dimensionless units (Eq. 12): Kn.
  static double scale_stiffness_N_m(const MaterialSI& m, const LawSettings&, double /*r_max_m*/) { return m.kn_N_m; }
  /// The constants in solver units (`r_max` unused).
  static Params make(const MaterialSI& m, const LawSettings&, const Scales& s, double /*r_max*/) {
    Params p;
    p.kn = m.kn_N_m / s.stiffness_N_m;
    p.kt = m.kt_N_m / s.stiffness_N_m;
    p.friction = m.friction;
    p.cohesion = m.cohesion_N / s.force_N();
    p.beta = m.beta_s / s.time_s();
    p.gamma_n = m.gamma_n_per_s * s.time_s();
    return p;
  }
  /// A grain on a wall: the same constants (the wall's own friction is set by System).
  static Params make_wall(const MaterialSI& m, const LawSettings& ls, const Scales& s, double r_max) {
    return make(m, ls, s, r_max);
  }
  /// Only the dashpot γn needs the effective mass.
  SEDROCK_ALWAYS_INLINE static bool needs_mass(const Params& p) { return p.gamma_n != 0; }
  SEDROCK_ALWAYS_INLINE static ContactForce eval(const PairGeometry& g, Vec3& shear, double dt, const Params& p) {
    return linear_contact(g.n, g.overlap, g.v_rel, shear, g.m_eff, dt, p);
  }
  /// The same over a batch of pairs, as a vector loop (contact_batch.cpp), to the bit.
  static void eval_batch(ContactBatch& b, const Vec3* shear, double dt, const Params& p) {
    linear_contact_batch(b, shear, dt, p);
  }
  /// dF/dUn of one contact: Kn at any overlap.
  SEDROCK_ALWAYS_INLINE static double tangent_stiffness(const Params& p, double /*overlap*/, double /*r_eff*/) { return p.kn; }
  /// The stiffness a PFC servo divides by: Kn N_c (N_c at least 1), the same at every overlap.
  static double servo_stiffness(const Params& p, int contacts, double /*tangent_sum*/) {
    return p.kn * (contacts > 1 ? contacts : 1);
  }
  /// sqrt(m_min/Kn) (s).
  static double critical_dt_s(const MaterialSI& m, const LawSettings&, double /*r_min_m*/, double m_min_kg) {
    return std::sqrt(m_min_kg / m.kn_N_m);
  }
  /// Elastic energy of one contact: ½ Kn Un² + ½ kt |s|².
  static double energy(const Params& p, double overlap, double /*r_eff*/, const Vec3& shear) {
    return 0.5 * p.kn * overlap * overlap + 0.5 * p.kt * shear.squaredNorm();
  }
  /// Checkpoint fields, in this order (format 2 onwards).
  template <class IO>
  static void fields(IO& io, Params& p) {
    io.f(p.kn); io.f(p.kt); io.f(p.friction); io.f(p.cohesion); io.f(p.beta); io.f(p.gamma_n);
  }
};

}  // namespace sedrock::dem
