// The rules the compression tests share: the paper's 2D grain stiffnesses as the contacts of a run,
// and the run's time step. One function each, so that sedrock-biaxial and the triaxial stage cannot
// drift. (The stable step of any contact law alone is contact_law_critical_dt_s(), contact_models.hpp.)
#pragma once
#include <algorithm>
#include <cmath>

#include "sedrock/dem/contact_models.hpp"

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

/// @brief The compression tests' time step (s): 0.2 of the stiffest bonded pair's limit
/// sqrt(m_min / k_max_N_m) (the bonds stay linear under every law; the peers' benchmarks use the
/// same 0.2) and at most 0.2 of the contact law's own stable step for the smallest grain
/// (radius `r_min_m`, mass `m_min_kg`).
inline double compression_time_step_s(const MaterialSI& m, const LawSettings& contact, double r_min_m, double m_min_kg,
                                      double k_max_N_m) {
  return std::min(0.2 * std::sqrt(m_min_kg / k_max_N_m), 0.2 * contact_law_critical_dt_s(m, contact, r_min_m, m_min_kg));
}

}  // namespace sedrock::dem
