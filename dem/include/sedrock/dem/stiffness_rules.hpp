// The rule the compression tests share for turning the paper's 2D grain stiffnesses into the
// contacts of a run: one function, so that sedrock-biaxial and the triaxial stage cannot drift.
// (The stable step of any contact law is contact_law_critical_dt_s() in contact_models.hpp.)
#pragma once
#include <cmath>

namespace sedrock::dem {

/// Contact springs (N/m) from grain ("ball") springs: two grains in series.
struct ContactSprings {
  double kn_N_m = 0, kt_N_m = 0;
};

/// @brief The paper's 2D grain stiffnesses (N/m per metre of disk thickness, Sec. IV) as contact
/// springs. 2D: the two grains in series, kn = k_grain/2. 3D: the same contact modulus
/// E_c = (k_grain/2)/(1 m) gives a sphere contact of mean radius `r_bar_m` the stiffness
/// kn = π R̄ E_c / 2 (a bond of area π R̄² over the length 2 R̄); kt keeps the grains' ratio.
inline ContactSprings contact_springs_from_2d_grains(int dimension, double grain_kn_N_m, double grain_kt_N_m,
                                                     double r_bar_m) {
  ContactSprings s;
  if (dimension == 2) {
    s.kn_N_m = grain_kn_N_m / 2;
    s.kt_N_m = grain_kt_N_m / 2;
  } else {
    const double ec = grain_kn_N_m / 2 / 1.0;  // Pa: the 2D contact kn over a thickness of 1 m
    s.kn_N_m = M_PI * r_bar_m * ec / 2;
    s.kt_N_m = s.kn_N_m * grain_kt_N_m / grain_kn_N_m;
  }
  return s;
}

}  // namespace sedrock::dem
