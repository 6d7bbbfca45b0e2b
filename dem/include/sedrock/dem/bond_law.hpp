// The linear contact bond (PFC's contact bond, paper Sec. IV and Fig. 14) as a small pure
// evaluator beside linear_contact(): the pair loop calls it for bonded pairs.
//
// A bond joins two grains at a point: it carries tension and shear but no moment, there is no
// Coulomb slip while it holds, and it is ideally brittle. It breaks in tension when the tensile
// normal spring force reaches its normal strength Sc·A, otherwise in shear when |Fs| reaches Ss·A
// (the tensile test first, as in PFC). The springs are the contact's own (kn, kt in series for the
// two grains); a pair bonded across a small gap starts from its separation at bonding
// (`overlap_ref` < 0), a pair bonded in contact keeps its force (`overlap_ref` = 0).
//
// A cement bond (`kn` > 0; the reconstructed rock's, sedrock-reconstruct --test triaxial) is a
// parallel bond without moments: the pair is an ordinary frictional contact (its own history, on
// the overlap beyond `contact_ref`, the force-free overlap a softened compaction left) plus the
// bond's own springs kn, kt from their state at cementation (`overlap_ref`), evaluated by
// cement_bond(); the break tests use the bond's forces, and after a break the contact goes on alone.
//
// All quantities in the solver's units. n points from A to B; the force returned acts on B.
#pragma once
#include <cmath>

#include "sedrock/dem/contact_law.hpp"

namespace sedrock::dem {

enum class BondBreak : unsigned char { None = 0, Tension = 1, Shear = 2 };

/// Per-bond constants (solver units).
struct BondConstants {
  double normal_strength_force = 0;  ///< Sc·A: tensile force at which the bond breaks
  double shear_strength_force = 0;   ///< Ss·A: shear force at which the bond breaks
  double overlap_ref = 0;            ///< overlap at bonding if the pair was apart (<= 0), else 0; a cement bond's at cementation
  double area = 0;                   ///< bond area (solver units: L² in 3D, L·t in 2D): Sc·A, Ss·A, crack length
  double kn = 0, kt = 0;             ///< a cement bond's own springs (solver units); 0: a contact bond
  double contact_ref = 0;            ///< a cement bond's contact pushes only beyond this overlap (>= 0)
};

struct BondForce {
  Vec3 force_on_b = Vec3::Zero();
  double normal = 0;                 ///< signed normal force on B along n (negative: tension)
  BondBreak broke = BondBreak::None;
};

/// @brief Evaluate an intact contact bond. `shear` (the bond's tangential spring displacement in
/// the A->B frame) is rotated into the tangent plane, incremented by v_t dt and never capped.
/// On a break the returned force is what acts this step: zero after a tensile break; after a shear
/// break the ordinary frictional contact (normal spring on the true overlap if the grains touch,
/// shear capped at μ Fn), with `shear` rescaled to match so that the contact continues from it.
/// `unbreakable` (the elastic check) never breaks.
SEDROCK_ALWAYS_INLINE BondForce contact_bond(const Vec3& n, double overlap, const Vec3& v_rel, Vec3& shear,
                                             double m_eff, double dt, const ContactParams& p,
                                             const BondConstants& b, bool unbreakable) {
  BondForce out;
  const double vn = v_rel.dot(n);
  const Vec3 vt = v_rel - vn * n;
  advance_tangential_history(shear, n, vt, dt);
  const double fn_spring = p.kn * (overlap - b.overlap_ref);
  Vec3 ft = -p.kt * shear;
  if (!unbreakable) {
    if (-fn_spring >= b.normal_strength_force) {
      out.broke = BondBreak::Tension;
      shear.setZero();
      return out;  // forces zeroed: the grains are apart by the bond's stretch
    }
    const double ft2 = ft.squaredNorm();
    if (ft2 >= b.shear_strength_force * b.shear_strength_force) {
      out.broke = BondBreak::Shear;
      // From now on an ordinary frictional contact on the true overlap.
      const double fn_contact = overlap > 0 ? p.kn * overlap : 0.0;
      const double limit = p.cohesion + p.friction * fn_contact;
      if (overlap <= 0) {
        shear.setZero();
        return out;
      }
      if (ft2 > limit * limit) {
        const double scale = ft2 > 0 ? limit / std::sqrt(ft2) : 0.0;
        ft *= scale;
        shear *= scale;
      }
      const double damp_n = p.gamma_n * m_eff + p.beta * p.kn;
      out.normal = fn_contact - damp_n * vn;
      out.force_on_b = out.normal * n + ft - p.beta * p.kt * vt;
      return out;
    }
  }
  const double damp_n = p.gamma_n * m_eff + p.beta * p.kn;
  out.normal = fn_spring - damp_n * vn;
  out.force_on_b = out.normal * n + ft - p.beta * p.kt * vt;
  return out;
}

/// @brief The parallel springs of an intact cement bond (b.kn > 0): normal b.kn·(overlap −
/// overlap_ref), shear −b.kt·shear with `shear` rotated into the tangent plane and incremented by
/// v_t dt, never capped. It breaks in tension when the tensile normal force reaches Sc·A, otherwise
/// in shear when |Fs| reaches Ss·A; the force returned is then zero (the contact part, evaluated by
/// the pair loop beside it, goes on alone).
SEDROCK_ALWAYS_INLINE BondForce cement_bond(const Vec3& n, double overlap, const Vec3& v_rel, Vec3& shear, double dt,
                                            const ContactParams& p, const BondConstants& b, bool unbreakable) {
  BondForce out;
  const double vn = v_rel.dot(n);
  const Vec3 vt = v_rel - vn * n;
  advance_tangential_history(shear, n, vt, dt);
  const double fn = b.kn * (overlap - b.overlap_ref);
  const Vec3 ft = -b.kt * shear;
  if (!unbreakable) {
    if (-fn >= b.normal_strength_force) {
      out.broke = BondBreak::Tension;
    } else if (ft.squaredNorm() >= b.shear_strength_force * b.shear_strength_force) {
      out.broke = BondBreak::Shear;
    }
    if (out.broke != BondBreak::None) {
      shear.setZero();
      return out;
    }
  }
  out.normal = fn - p.beta * b.kn * vn;
  out.force_on_b = out.normal * n + ft - p.beta * b.kt * vt;
  return out;
}

}  // namespace sedrock::dem
