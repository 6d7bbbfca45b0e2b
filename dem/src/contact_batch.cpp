// The vector loops over a ContactBatch (contact_batch.hpp): the pairs' geometry and the linear
// law. Each is compiled for AVX-512, AVX2 and the baseline x86-64, the best one chosen when the
// library is loaded, and the geometry has an AVX-512 form that reads the packed motion rows
// (PairSources::motion) where the CPU has it; the lanes do the scalar pair loop's operations in its order (no fused
// multiply-add: dem/ is compiled with -ffp-contract=off), so every choice gives the same bits.
#include "sedrock/dem/contact_batch.hpp"

#include <cmath>
#include <cstdint>

#include "cpu_features.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define SEDROCK_BATCH_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SEDROCK_BATCH_CLONES
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#include <immintrin.h>
#define SEDROCK_GEOMETRY_AVX512 1  // the geometry from the packed motion rows (batch_geometry_packs)
#endif

namespace sedrock::dem {

void ContactBatch::reserve(int n) {
  if (n <= capacity_) return;
  const int cap = (n + 7) / 8 * 8;  // whole vectors of 8 doubles per field
  storage_.assign(std::size_t(FieldCount) * std::size_t(cap) + 8, 0.0);
  auto addr = reinterpret_cast<std::uintptr_t>(storage_.data());
  offset_ = ((64 - addr % 64) % 64) / sizeof(double);
  index_.assign(3 * (std::size_t(cap) + 8), 0);
  capacity_ = cap;
  count_ = 0;
}

void ContactBatch::pad() {
  if (count_ == 0) return;
  const int last = count_ - 1;
  for (int c = count_; c < vector_count(); ++c) {
    a()[c] = a()[last];
    b()[c] = b()[last];
    slot()[c] = slot()[last];
    for (Field f : {Dx, Dy, Dz, D2}) (*this)[f][c] = (*this)[f][last];
  }
}

namespace {
using F = ContactBatch::Field;

// `NeedMass` a template argument: a select inside the loop (m_eff or 0) is control flow that keeps
// GCC from vectorizing it.
template <bool NeedMass>
SEDROCK_BATCH_CLONES void geometry_kernel(int n, int cap, double* __restrict base, const int* __restrict ia,
                                          const int* __restrict ib, const PairSources& src) {
  auto at = [&](F f) { return base + std::size_t(f) * std::size_t(cap); };
  const double* __restrict v = src.v[0].data();
  const double* __restrict w = src.w[0].data();
  const double* __restrict r = src.r;
  const double* __restrict im = src.inv_m;
  const double *__restrict ddx = at(F::Dx), *__restrict ddy = at(F::Dy), *__restrict ddz = at(F::Dz);
  const double* __restrict dd2 = at(F::D2);
  double *__restrict nx = at(F::Nx), *__restrict ny = at(F::Ny), *__restrict nz = at(F::Nz);
  double *__restrict ov = at(F::Overlap), *__restrict reff = at(F::Reff), *__restrict meff = at(F::Meff);
  double *__restrict vrx = at(F::VRx), *__restrict vry = at(F::VRy), *__restrict vrz = at(F::VRz);
  double *__restrict lra = at(F::RA), *__restrict lrb = at(F::RB);
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    const std::size_t i = std::size_t(ia[c]), j = std::size_t(ib[c]);
    const double dx = ddx[c], dy = ddy[c], dz = ddz[c], d2 = dd2[c];
    const double ra = r[i], rb = r[j], rs = ra + rb;
    const double dist = std::sqrt(d2);
    const double inv = 1.0 / dist;
    const double n0 = dx * inv, n1 = dy * inv, n2 = dz * inv;
    nx[c] = n0;
    ny[c] = n1;
    nz[c] = n2;
    ov[c] = rs - dist;
    // (R_A ω_A + R_B ω_B) × n, Eigen's cross product term by term
    const double w0 = ra * w[3 * i] + rb * w[3 * j];
    const double w1 = ra * w[3 * i + 1] + rb * w[3 * j + 1];
    const double w2 = ra * w[3 * i + 2] + rb * w[3 * j + 2];
    const double c0 = w1 * n2 - w2 * n1;
    const double c1 = w2 * n0 - w0 * n2;
    const double c2 = w0 * n1 - w1 * n0;
    vrx[c] = (v[3 * j] - v[3 * i]) - c0;
    vry[c] = (v[3 * j + 1] - v[3 * i + 1]) - c1;
    vrz[c] = (v[3 * j + 2] - v[3 * i + 2]) - c2;
    reff[c] = ra * rb / rs;
    lra[c] = ra;
    lrb[c] = rb;
    if constexpr (NeedMass) meff[c] = 1.0 / (im[i] + im[j]);
    else meff[c] = 0.0;
  }
}

SEDROCK_BATCH_CLONES void linear_kernel(int n, int cap, double* __restrict base, const int* __restrict slot,
                                        const double* __restrict shear, double dt, double kn, double kt,
                                        double friction, double cohesion, double beta, double gamma_n) {
  auto at = [&](F f) { return base + std::size_t(f) * std::size_t(cap); };
  const double *__restrict nx = at(F::Nx), *__restrict ny = at(F::Ny), *__restrict nz = at(F::Nz);
  const double *__restrict ov = at(F::Overlap), *__restrict meff = at(F::Meff);
  const double *__restrict vrx = at(F::VRx), *__restrict vry = at(F::VRy), *__restrict vrz = at(F::VRz);
  double *__restrict sx = at(F::Sx), *__restrict sy = at(F::Sy), *__restrict sz = at(F::Sz);
  double *__restrict fx = at(F::Fx), *__restrict fy = at(F::Fy), *__restrict fz = at(F::Fz);
  const double damp_beta_kn = beta * kn, damp_beta_kt = beta * kt, minus_kt = -kt;
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    // linear_contact() (contact_law.hpp), operation by operation; Eigen's dot is (x0 y0 + x1 y1) + x2 y2.
    const double n0 = nx[c], n1 = ny[c], n2 = nz[c];
    const double vn = (vrx[c] * n0 + vry[c] * n1) + vrz[c] * n2;
    const double vt0 = vrx[c] - vn * n0, vt1 = vry[c] - vn * n1, vt2 = vrz[c] - vn * n2;
    const double fn_spring = kn * ov[c];
    const double damp_n = gamma_n * meff[c] + damp_beta_kn;
    const double normal = fn_spring - damp_n * vn;
    // advance_tangential_history(): rotated into the tangent plane (length kept), then + v_t dt
    const std::size_t h = 3 * std::size_t(slot[c]);
    double s0 = shear[h], s1 = shear[h + 1], s2 = shear[h + 2];
    const double s2_old = (s0 * s0 + s1 * s1) + s2 * s2;
    const double sn = (s0 * n0 + s1 * n1) + s2 * n2;
    const double p0 = s0 - sn * n0, p1 = s1 - sn * n1, p2 = s2 - sn * n2;
    const double s2_new = (p0 * p0 + p1 * p1) + p2 * p2;
    const double keep = s2_new > 0 ? std::sqrt(s2_old / s2_new) : 1.0;
    const bool rotate = s2_old > 0;
    s0 = rotate ? p0 * keep : s0;
    s1 = rotate ? p1 * keep : s1;
    s2 = rotate ? p2 * keep : s2;
    s0 = s0 + vt0 * dt;
    s1 = s1 + vt1 * dt;
    s2 = s2 + vt2 * dt;
    double f0 = minus_kt * s0, f1 = minus_kt * s1, f2 = minus_kt * s2;
    const double limit = cohesion + friction * (fn_spring < 0.0 ? 0.0 : fn_spring);
    const double ft2 = (f0 * f0 + f1 * f1) + f2 * f2;
    const bool slip = ft2 > limit * limit;
    const double scale = slip ? limit / std::sqrt(ft2) : 1.0;
    f0 = slip ? f0 * scale : f0;
    f1 = slip ? f1 * scale : f1;
    f2 = slip ? f2 * scale : f2;
    sx[c] = slip ? s0 * scale : s0;
    sy[c] = slip ? s1 * scale : s1;
    sz[c] = slip ? s2 * scale : s2;
    f0 = f0 - damp_beta_kt * vt0;
    f1 = f1 - damp_beta_kt * vt1;
    f2 = f2 - damp_beta_kt * vt2;
    fx[c] = normal * n0 + f0;
    fy[c] = normal * n1 + f1;
    fz[c] = normal * n2 + f2;
  }
}
#ifdef SEDROCK_GEOMETRY_AVX512
// GCC 12's AVX-512 intrinsics read an "undefined" vector they declare as `__Y = __Y`, which
// -Wmaybe-uninitialized reports at every use (as in pair_scan.cpp); no lane of it is used.
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#define SEDROCK_AVX512_TARGET __attribute__((target("avx512f,avx512vl,avx512dq")))

/// Eight rows of 8 doubles (one grain's motion row each) into eight vectors of one field each.
SEDROCK_AVX512_TARGET inline void transpose8(__m512d r[8]) {
  __m512d t[8], u[8];
  for (int k = 0; k < 4; ++k) {
    t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);  // (a0 b0 a2 b2 a4 b4 a6 b6)
    t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);  // (a1 b1 a3 b3 a5 b5 a7 b7)
  }
  const __m512i lo2 = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), hi2 = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
  for (int k = 0; k < 2; ++k) {
    u[4 * k] = _mm512_permutex2var_pd(t[4 * k], lo2, t[4 * k + 2]);
    u[4 * k + 1] = _mm512_permutex2var_pd(t[4 * k + 1], lo2, t[4 * k + 3]);
    u[4 * k + 2] = _mm512_permutex2var_pd(t[4 * k], hi2, t[4 * k + 2]);
    u[4 * k + 3] = _mm512_permutex2var_pd(t[4 * k + 1], hi2, t[4 * k + 3]);
  }
  const __m512i lo4 = _mm512_setr_epi64(0, 1, 2, 3, 8, 9, 10, 11), hi4 = _mm512_setr_epi64(4, 5, 6, 7, 12, 13, 14, 15);
  for (int f = 0; f < 4; ++f) {
    r[f] = _mm512_permutex2var_pd(u[f], lo4, u[f + 4]);
    r[f + 4] = _mm512_permutex2var_pd(u[f], hi4, u[f + 4]);
  }
}

/// The geometry kernel above from the packed motion rows, eight pairs at a time (n a multiple of
/// 8: the batch's vector_count()), each lane the same operations in the same order. Unaligned
/// loads and stores: a copied batch need not be aligned (they cost nothing more where it is).
template <bool NeedMass>
SEDROCK_AVX512_TARGET void geometry_packed(int n, int cap, double* __restrict base, const int* __restrict ia,
                                           const int* __restrict ib, const double* __restrict motion) {
  auto at = [&](F f) { return base + std::size_t(f) * std::size_t(cap); };
  const __m512d one = _mm512_set1_pd(1.0);
  for (int c = 0; c < n; c += 8) {
    __m512d A[8], B[8];  // after the transposes: v_x, v_y, v_z, R, ω_x, ω_y, ω_z, 1/m of the 8 A and B grains
    for (int l = 0; l < 8; ++l) {
      A[l] = _mm512_loadu_pd(motion + 8 * std::size_t(ia[c + l]));
      B[l] = _mm512_loadu_pd(motion + 8 * std::size_t(ib[c + l]));
    }
    transpose8(A);
    transpose8(B);
    const __m512d dx = _mm512_loadu_pd(at(F::Dx) + c), dy = _mm512_loadu_pd(at(F::Dy) + c);
    const __m512d dz = _mm512_loadu_pd(at(F::Dz) + c), d2 = _mm512_loadu_pd(at(F::D2) + c);
    const __m512d ra = A[3], rb = B[3], rs = _mm512_add_pd(ra, rb);
    const __m512d dist = _mm512_sqrt_pd(d2);
    const __m512d inv = _mm512_div_pd(one, dist);
    const __m512d n0 = _mm512_mul_pd(dx, inv), n1 = _mm512_mul_pd(dy, inv), n2 = _mm512_mul_pd(dz, inv);
    _mm512_storeu_pd(at(F::Nx) + c, n0);
    _mm512_storeu_pd(at(F::Ny) + c, n1);
    _mm512_storeu_pd(at(F::Nz) + c, n2);
    _mm512_storeu_pd(at(F::Overlap) + c, _mm512_sub_pd(rs, dist));
    const __m512d w0 = _mm512_add_pd(_mm512_mul_pd(ra, A[4]), _mm512_mul_pd(rb, B[4]));
    const __m512d w1 = _mm512_add_pd(_mm512_mul_pd(ra, A[5]), _mm512_mul_pd(rb, B[5]));
    const __m512d w2 = _mm512_add_pd(_mm512_mul_pd(ra, A[6]), _mm512_mul_pd(rb, B[6]));
    const __m512d c0 = _mm512_sub_pd(_mm512_mul_pd(w1, n2), _mm512_mul_pd(w2, n1));
    const __m512d c1 = _mm512_sub_pd(_mm512_mul_pd(w2, n0), _mm512_mul_pd(w0, n2));
    const __m512d c2 = _mm512_sub_pd(_mm512_mul_pd(w0, n1), _mm512_mul_pd(w1, n0));
    _mm512_storeu_pd(at(F::VRx) + c, _mm512_sub_pd(_mm512_sub_pd(B[0], A[0]), c0));
    _mm512_storeu_pd(at(F::VRy) + c, _mm512_sub_pd(_mm512_sub_pd(B[1], A[1]), c1));
    _mm512_storeu_pd(at(F::VRz) + c, _mm512_sub_pd(_mm512_sub_pd(B[2], A[2]), c2));
    _mm512_storeu_pd(at(F::Reff) + c, _mm512_div_pd(_mm512_mul_pd(ra, rb), rs));
    _mm512_storeu_pd(at(F::RA) + c, ra);
    _mm512_storeu_pd(at(F::RB) + c, rb);
    if constexpr (NeedMass) _mm512_storeu_pd(at(F::Meff) + c, _mm512_div_pd(one, _mm512_add_pd(A[7], B[7])));
    else _mm512_storeu_pd(at(F::Meff) + c, _mm512_setzero_pd());
  }
}

#endif

SEDROCK_BATCH_CLONES void torque_kernel(int n, int cap, double* __restrict base) {
  auto at = [&](F f) { return base + std::size_t(f) * std::size_t(cap); };
  const double *__restrict nx = at(F::Nx), *__restrict ny = at(F::Ny), *__restrict nz = at(F::Nz);
  const double *__restrict fx = at(F::Fx), *__restrict fy = at(F::Fy), *__restrict fz = at(F::Fz);
  double *__restrict tax = at(F::TAx), *__restrict tay = at(F::TAy), *__restrict taz = at(F::TAz);
  double *__restrict tbx = at(F::TBx), *__restrict tby = at(F::TBy), *__restrict tbz = at(F::TBz);
  const double *__restrict lra = at(F::RA), *__restrict lrb = at(F::RB);
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    // tq = −(n × F), Eigen's cross product term by term; then the lever arms
    const double n0 = nx[c], n1 = ny[c], n2 = nz[c], f0 = fx[c], f1 = fy[c], f2 = fz[c];
    const double t0 = -(n1 * f2 - n2 * f1), t1 = -(n2 * f0 - n0 * f2), t2 = -(n0 * f1 - n1 * f0);
    const double ra = lra[c], rb = lrb[c];
    tax[c] = ra * t0;
    tay[c] = ra * t1;
    taz[c] = ra * t2;
    tbx[c] = rb * t0;
    tby[c] = rb * t1;
    tbz[c] = rb * t2;
  }
}
}  // namespace

void batch_torques(ContactBatch& b) {
  if (b.count() == 0) return;
  torque_kernel(b.vector_count(), b.capacity(), b[ContactBatch::Dx]);
}

bool batch_geometry_packs() {
#ifdef SEDROCK_GEOMETRY_AVX512
  return detail::cpu_has_avx512();
#else
  return false;
#endif
}

void batch_pair_geometry(ContactBatch& b, const PairSources& src, bool need_mass) {
  if (b.count() == 0) return;
#ifdef SEDROCK_GEOMETRY_AVX512
  if (src.motion && detail::cpu_has_avx512()) {
    if (need_mass) geometry_packed<true>(b.vector_count(), b.capacity(), b[ContactBatch::Dx], b.a(), b.b(), src.motion);
    else geometry_packed<false>(b.vector_count(), b.capacity(), b[ContactBatch::Dx], b.a(), b.b(), src.motion);
    return;
  }
#endif
  if (need_mass) geometry_kernel<true>(b.vector_count(), b.capacity(), b[ContactBatch::Dx], b.a(), b.b(), src);
  else geometry_kernel<false>(b.vector_count(), b.capacity(), b[ContactBatch::Dx], b.a(), b.b(), src);
}

void linear_contact_batch(ContactBatch& b, const Vec3* shear, double dt, const ContactParams& p) {
  if (b.count() == 0) return;
  linear_kernel(b.vector_count(), b.capacity(), b[ContactBatch::Dx], b.slot(), shear[0].data(), dt, p.kn, p.kt, p.friction,
                p.cohesion, p.beta, p.gamma_n);
}

}  // namespace sedrock::dem
