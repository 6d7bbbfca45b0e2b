// The paper's dimensionless variables (Eq. 12-15). Inputs and outputs are SI; the solver works in
// units of the largest grain: length R*, mass m*, stiffness K*, time T* = sqrt(m*/K*).
//
//   x̄ = x/R*   m̄ = m/m*   K̄ = K/K*   t̄ = t/T*   ᾱ = α·T*   β̄ = β/T*
//   force unit K*·R* (= m*R*/T*², so that Eq. 13 reads m̄ ẍ̄ + ᾱ m̄ ẋ̄ = F̄c + F̄dk + C m̄ ĝ),
//   C = T*² g / R* = 4πR*²ρ*g/(3K*) (3D).
// The paper writes F* = m*g; with that choice the body force is F̄b = m̄ and the contact force in
// Eq. 13 must be read in units of K*R*, which is what we do (docs/ARCHITECTURE.md).
#pragma once
#include <cmath>

namespace sedrock::dem {

struct Scales {
  double length_m = 1;      ///< R*: radius of the largest grain (m)
  double mass_kg = 1;       ///< m*: mass of the largest grain (kg)
  double stiffness_N_m = 1; ///< K*: normal contact stiffness (N/m)

  double time_s() const { return std::sqrt(mass_kg / stiffness_N_m); }          ///< T*
  double force_N() const { return stiffness_N_m * length_m; }                     ///< K*R*
  double velocity_m_s() const { return length_m / time_s(); }
  double torque_Nm() const { return force_N() * length_m; }
  double inertia_kgm2() const { return mass_kg * length_m * length_m; }          ///< I* = m*R*²
  /// C of Eq. 15 for gravity g (m/s²).
  double gravity_number(double g_m_s2) const { return time_s() * time_s() * g_m_s2 / length_m; }

  /// SI units (all scales 1): the solver then runs in SI. Used to verify Eq. 13-15.
  static Scales identity() { return Scales{}; }
  /// @brief Scales of the largest grain: radius R (m), density ρ (kg/m³), stiffness K (N/m).
  /// In 2D the mass is that of a disk of thickness t (m): ρπR²t.
  static Scales of_largest_grain(double radius_m, double density_kg_m3, double stiffness_N_m,
                                 int dimension, double thickness_m = 1.0) {
    Scales s;
    s.length_m = radius_m;
    s.stiffness_N_m = stiffness_N_m;
    s.mass_kg = dimension == 3 ? 4.0 / 3.0 * M_PI * density_kg_m3 * radius_m * radius_m * radius_m
                               : M_PI * density_kg_m3 * radius_m * radius_m * thickness_m;
    return s;
  }
};

}  // namespace sedrock::dem
