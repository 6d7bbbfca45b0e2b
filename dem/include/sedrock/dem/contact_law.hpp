// The linear contact law (Eq. 6-9) with damping (Eq. 4, 10-11) as a small pure function: the pair
// loop and the walls both call it, so particle-particle and particle-wall contacts never drift.
//
// All quantities in the solver's units (see scales.hpp). Sign convention: n points from body A to
// body B; the returned force acts on B (A receives the opposite).
#pragma once
#include <algorithm>
#include <cmath>

#include "sedrock/dem/vec.hpp"

namespace sedrock::dem {

/// Parameters of the linear spring-dashpot-slider contact.
struct ContactParams {
  double kn = 1;            ///< normal stiffness Kn (Eq. 6)
  double kt = 0.66;         ///< tangential stiffness kt (Eq. 7)
  double friction = 0.6;    ///< μ (Eq. 8)
  double cohesion = 0;      ///< c (Eq. 8), a force
  double beta = 0;          ///< stiffness-proportional damping β: F = -β k v_rel (Eq. 4), a time
  double gamma_n = 0;       ///< normal dashpot rate γn: F = -m_eff γn v_n (the peers' law), 1/time
};

/// What one contact evaluation returns.
struct ContactForce {
  Vec3 force_on_b = Vec3::Zero();  ///< total force on body B (normal + tangential)
  double normal = 0;               ///< signed normal force magnitude on B along n (spring + damping)
  bool slipping = false;           ///< Mohr-Coulomb limit reached this step (Eq. 8-9)
};

#if defined(__GNUC__)
#define SEDROCK_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define SEDROCK_ALWAYS_INLINE inline
#endif

/// @brief The tangential spring's history, one step on: rotated into the tangent plane of `n`
/// (its magnitude kept), then incremented by v_t dt (Eq. 7). Shared by every law of the pair loop.
SEDROCK_ALWAYS_INLINE void advance_tangential_history(Vec3& shear, const Vec3& n, const Vec3& vt, double dt) {
  const double s2_old = shear.squaredNorm();
  if (s2_old > 0) {
    shear -= shear.dot(n) * n;
    const double s2_new = shear.squaredNorm();
    if (s2_new > 0) shear *= std::sqrt(s2_old / s2_new);
  }
  shear += vt * dt;
}

/// @brief Evaluate the contact between A and B.
/// @param n         unit normal from A to B
/// @param overlap   Un > 0 (penetration depth)
/// @param v_rel     velocity of B's contact point relative to A's
/// @param shear     tangential spring displacement (history), updated in place (Eq. 7, 9)
/// @param m_eff     effective mass m_A m_B/(m_A+m_B) (walls: the particle's mass)
/// @param dt        time step
/// The tangential history is first rotated into the current tangent plane keeping its length
/// (as LAMMPS does), then incremented by v_t dt. Slip (Eq. 8-9) is tested on the spring forces:
/// |Ft| > c + μ Kn Un rescales Ft to the limit and resets the history to match. Damping is added
/// after the slip test and does not enter the history. The normal force is not clamped at zero,
/// so the restitution of the linear dashpot has its closed form.
SEDROCK_ALWAYS_INLINE ContactForce linear_contact(const Vec3& n, double overlap, const Vec3& v_rel, Vec3& shear,
                                   double m_eff, double dt, const ContactParams& p) {
  ContactForce out;
  const double vn = v_rel.dot(n);
  const Vec3 vt = v_rel - vn * n;
  const double fn_spring = p.kn * overlap;
  const double damp_n = p.gamma_n * m_eff + p.beta * p.kn;
  out.normal = fn_spring - damp_n * vn;

  advance_tangential_history(shear, n, vt, dt);
  Vec3 ft = -p.kt * shear;
  const double limit = p.cohesion + p.friction * std::max(fn_spring, 0.0);
  const double ft2 = ft.squaredNorm();
  if (ft2 > limit * limit) {
    const double scale = limit / std::sqrt(ft2);
    ft *= scale;
    shear *= scale;
    out.slipping = true;
  }
  ft -= p.beta * p.kt * vt;
  out.force_on_b = out.normal * n + ft;
  return out;
}

/// @brief Closed-form coefficient of restitution of the linear spring-dashpot (normal impact),
/// for stiffness k, effective mass m and dashpot coefficient c = m γn + β k:
/// e = exp(-π ζ / sqrt(1-ζ²)), ζ = c / (2 sqrt(k m)). Valid for ζ < 1.
inline double restitution_linear_dashpot(double k, double m_eff, double c) {
  const double zeta = c / (2.0 * std::sqrt(k * m_eff));
  return std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
}

}  // namespace sedrock::dem
