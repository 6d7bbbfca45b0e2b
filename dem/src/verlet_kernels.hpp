// The first half kick and the drift of System::step_with (system_step.cpp) for the common case --
// 3D, no local damping, a Verlet reference -- as one vector loop over the grains, compiled for
// AVX-512, AVX2 and the baseline x86-64 (the best chosen when the library loads). Each lane does
// the scalar loop's operations in its order (dem/ is compiled with -ffp-contract=off), so every
// choice gives the scalar loop's bits. Private to the dem library.
#pragma once

namespace sedrock::dem::detail {

/// The grains' arrays the drift reads and writes (solver units), each Vec3 array as 3 doubles a grain.
struct DriftArrays {
  double* x;              ///< positions, advanced
  double* v;              ///< velocities, kicked
  double* w;              ///< spins, kicked
  double* f;              ///< forces, read by the kick and then zeroed for the force pass
  double* t;              ///< torques, the same
  const double* inv_m;    ///< 1/m
  const double* inv_I;    ///< 1/I
  const double* r;        ///< radii (for the packed table)
  const double* ref;      ///< positions at the last list build (the Verlet check)
  double* xr;             ///< the vector scan's packed (x, y, z, R), or null
  double* motion;         ///< the batch geometry's packed (v, R, ω, 1/m) (pack_motion), or null
};

/// What the drift found: the largest squared displacement since the list build (max with the
/// `worst_d2` passed in), and how many grains have a displacement that is not finite and < 1e300.
struct DriftFound {
  double worst_d2 = 0;
  long nonfinite = 0;
};

/// @brief Grains [lo, hi): v = v damp_v + (half/m) F, ω = ω damp_w + (half/I) T, x += dt v, their
/// forces and torques set to zero, their packed rows written (`a.xr` and `a.motion`, where not
/// null), and the Verlet check.
DriftFound drift_rows(const DriftArrays& a, int lo, int hi, double dt, double half, double damp_v, double damp_w,
                      double worst_d2);

}  // namespace sedrock::dem::detail
