// The linear contact bond (PFC's contact bond, paper Sec. IV and Fig. 14) as a small pure
// evaluator beside linear_contact(): the pair loop calls it for bonded pairs.
//
// A bond joins two grains at a point: it carries tension and shear but no moment, there is no
// Coulomb slip while it holds, and it is ideally brittle. It breaks in tension when the tensile
// normal spring force reaches its normal strength Sc·A, otherwise in shear when |Fs| reaches Ss·A
// (the tensile test first, as in PFC). The springs are the contact's own (kn, kt in series for the
// two grains) unless the bond has its own (a cement bond, `kn`/`kt` > 0); a pair bonded across a
// small gap starts from its separation at bonding (`overlap_ref` < 0), a pair bonded in contact keeps
// its force (`overlap_ref` = 0), or, bonded "force-free" (`overlap_ref` > 0: the overlap of a
// softened-DEM compaction taken as geometry), carries no force at its overlap at bonding — as a bond
// and, after a break, as an ordinary contact on the overlap beyond it.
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
  double overlap_ref = 0;            ///< force-free overlap: the gap at bonding (< 0), 0, or a force-free overlap (> 0)
  double area = 0;                   ///< bond area (solver units: L² in 3D, L·t in 2D): Sc·A, Ss·A, crack length
  double kn = 0, kt = 0;             ///< the bond's own springs (solver units); 0: the contact's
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
  const double s2_old = shear.squaredNorm();
  if (s2_old > 0) {
    shear -= shear.dot(n) * n;
    const double s2_new = shear.squaredNorm();
    if (s2_new > 0) shear *= std::sqrt(s2_old / s2_new);
  }
  shear += vt * dt;
  const double kn = b.kn > 0 ? b.kn : p.kn, kt = b.kt > 0 ? b.kt : p.kt;
  const double fn_spring = kn * (overlap - b.overlap_ref);
  Vec3 ft = -kt * shear;
  if (!unbreakable) {
    if (-fn_spring >= b.normal_strength_force) {
      out.broke = BondBreak::Tension;
      shear.setZero();
      return out;  // forces zeroed: the grains are apart by the bond's stretch
    }
    double ft2 = ft.squaredNorm();
    if (ft2 >= b.shear_strength_force * b.shear_strength_force) {
      out.broke = BondBreak::Shear;
      // From now on an ordinary frictional contact on the overlap beyond the force-free one.
      const double ov_contact = overlap - (b.overlap_ref > 0 ? b.overlap_ref : 0.0);
      const double fn_contact = ov_contact > 0 ? p.kn * ov_contact : 0.0;
      const double limit = p.cohesion + p.friction * fn_contact;
      if (ov_contact <= 0) {
        shear.setZero();
        return out;
      }
      ft = -p.kt * shear;  // the contact's own spring on the bond's displacement
      ft2 = ft.squaredNorm();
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
  const double damp_n = p.gamma_n * m_eff + p.beta * kn;
  out.normal = fn_spring - damp_n * vn;
  out.force_on_b = out.normal * n + ft - p.beta * kt * vt;
  return out;
}

}  // namespace sedrock::dem
