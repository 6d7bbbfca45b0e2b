// drift_rows (verlet_kernels.hpp): the first half kick and the drift as one vector loop.
#include "verlet_kernels.hpp"

#include <cstddef>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define SEDROCK_VERLET_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SEDROCK_VERLET_CLONES
#endif

namespace sedrock::dem::detail {
namespace {

template <bool PackX, bool PackM>
SEDROCK_VERLET_CLONES void drift_loop(const DriftArrays& a, int lo, int hi, double dt, double half, double damp_v,
                                      double damp_w, double& worst_io, long& bad_io) {
  double* __restrict x = a.x;
  double* __restrict v = a.v;
  double* __restrict w = a.w;
  double* __restrict f = a.f;
  double* __restrict t = a.t;
  const double* __restrict im = a.inv_m;
  const double* __restrict ii = a.inv_I;
  const double* __restrict r = a.r;
  const double* __restrict ref = a.ref;
  double* __restrict xr = a.xr;
  double* __restrict mo = a.motion;
  double worst = worst_io;
  long bad = 0;
#pragma omp simd reduction(max : worst) reduction(+ : bad)
  for (int i = lo; i < hi; ++i) {
    const std::size_t q = 3 * std::size_t(i);
    const double hm = half * im[i], hI = half * ii[i];
    // v(n+1/2) = v(n)(1 - α dt/2) + (dt/2 / m) F, component by component as Eigen does it
    const double v0 = v[q] * damp_v + hm * f[q], v1 = v[q + 1] * damp_v + hm * f[q + 1];
    const double v2 = v[q + 2] * damp_v + hm * f[q + 2];
    v[q] = v0, v[q + 1] = v1, v[q + 2] = v2;
    const double w0 = w[q] * damp_w + hI * t[q], w1 = w[q + 1] * damp_w + hI * t[q + 1];
    const double w2 = w[q + 2] * damp_w + hI * t[q + 2];
    w[q] = w0, w[q + 1] = w1, w[q + 2] = w2;
    f[q] = 0, f[q + 1] = 0, f[q + 2] = 0;
    t[q] = 0, t[q + 1] = 0, t[q + 2] = 0;
    const double x0 = x[q] + dt * v0, x1 = x[q + 1] + dt * v1, x2 = x[q + 2] + dt * v2;
    x[q] = x0, x[q + 1] = x1, x[q + 2] = x2;
    if constexpr (PackX) {
      double* p = xr + 4 * std::size_t(i);
      p[0] = x0, p[1] = x1, p[2] = x2, p[3] = r[i];
    }
    if constexpr (PackM) {  // pack_motion (contact_batch.hpp)
      double* p = mo + 8 * std::size_t(i);
      p[0] = v0, p[1] = v1, p[2] = v2, p[3] = r[i];
      p[4] = w0, p[5] = w1, p[6] = w2, p[7] = im[i];
    }
    // |x − x_ref|² as Eigen's squaredNorm: (d0² + d1²) + d2²
    const double d0 = x0 - ref[q], d1 = x1 - ref[q + 1], d2 = x2 - ref[q + 2];
    const double s = (d0 * d0 + d1 * d1) + d2 * d2;
    bad += !(s < 1e300) ? 1 : 0;
    worst = worst < s ? s : worst;  // std::max(worst, s)
  }
  worst_io = worst;
  bad_io = bad;
}

}  // namespace

DriftFound drift_rows(const DriftArrays& a, int lo, int hi, double dt, double half, double damp_v, double damp_w,
                      double worst_d2) {
  DriftFound out;
  out.worst_d2 = worst_d2;
  double& wst = out.worst_d2;
  long& bad = out.nonfinite;
  if (a.xr && a.motion) drift_loop<true, true>(a, lo, hi, dt, half, damp_v, damp_w, wst, bad);
  else if (a.xr) drift_loop<true, false>(a, lo, hi, dt, half, damp_v, damp_w, wst, bad);
  else if (a.motion) drift_loop<false, true>(a, lo, hi, dt, half, damp_v, damp_w, wst, bad);
  else drift_loop<false, false>(a, lo, hi, dt, half, damp_v, damp_w, wst, bad);
  return out;
}

}  // namespace sedrock::dem::detail
