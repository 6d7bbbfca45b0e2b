// scan_pair_rows (pair_scan.hpp): a scalar form for any x86-64 and any layout, and an AVX-512
// form (eight listed pairs at once: gathered positions and radii, compressed slot lists) chosen at
// run time where the CPU has it and the axes are not periodic.
#include "sedrock/dem/pair_scan.hpp"

#include <cstdint>

#include "cpu_features.hpp"
#include "sedrock/dem/neighbor_list.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#include <immintrin.h>
#define SEDROCK_SCAN_AVX512 1
#endif

namespace sedrock::dem {
namespace {

void scan_scalar(const PairScanInput& in, int i0, int i1, PairScanOutput& out) {
  const int* __restrict off = in.offsets;
  const int* __restrict part = in.partners;
  unsigned char* __restrict kinds = in.kinds;
  int* __restrict ev = out.events;
  int* __restrict cand = out.touching;
  int* __restrict cand_row = out.touching_row;
  int ne = 0, nc = 0;
  for (int i = i0; i < i1; ++i) {
    const Vec3 xi = in.x[i];
    const double ri = in.r[i];
    for (int k = off[i]; k < off[i + 1]; ++k) {
      const unsigned char kind = kinds[k];
      if (kind == pair_kind::Bonded || kind == pair_kind::CementContact) {
        ev[ne++] = k;
        continue;
      }
      const int j = part[k];
      Vec3 d = in.x[j] - xi;
      if (in.image) d += in.shifts[in.image[k]];
      const double rs = ri + in.r[j];
      const double d2 = d.squaredNorm();
      if (d2 >= rs * rs) {
        // Test before writing: most listed pairs stay apart, and need no store.
        if (kind != pair_kind::Apart) kinds[k] = pair_kind::Apart;
        continue;
      }
      ev[ne++] = k;
      cand[nc] = k;
      out.touching_partner[nc] = j;
      out.dx[nc] = d.x();
      out.dy[nc] = d.y();
      out.dz[nc] = d.z();
      out.d2[nc] = d2;
      cand_row[nc++] = i;
    }
    out.row_end[i - i0] = ne;
  }
  out.n_events = ne;
  out.n_touching = nc;
}

#ifdef SEDROCK_SCAN_AVX512
// GCC 12's _mm512_insertf64x4 reads an "undefined" vector it declares as `__Y = __Y`, which
// -Wmaybe-uninitialized reports at every use; the lanes it leaves undefined are all overwritten.
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#define SEDROCK_AVX512_TARGET __attribute__((target("avx512f,avx512vl,avx512bw,avx512dq,popcnt,bmi2")))

/// Lanes 0-3 of (x, y, z, R) from four grains' packed rows: a 4 x 4 transpose.
SEDROCK_AVX512_TARGET inline void transpose4(__m256d a, __m256d b, __m256d c, __m256d d, __m256d& x, __m256d& y,
                                             __m256d& z, __m256d& r) {
  const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);  // (ax bx az bz), (ay by ar br)
  const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
  x = _mm256_permute2f128_pd(t0, t2, 0x20);
  z = _mm256_permute2f128_pd(t0, t2, 0x31);
  y = _mm256_permute2f128_pd(t1, t3, 0x20);
  r = _mm256_permute2f128_pd(t1, t3, 0x31);
}

/// Up to eight listed pairs from slot k0 on (n_mem of them) in lanes 0 to n_mem - 1 of a vector,
/// against their row's (x, y, z, R) in each lane (`row`, the row's index): their events and
/// touching pairs appended to `out` in lane order (which is list order), lapsed kinds set to
/// Apart. Returns the lanes that are events.
SEDROCK_AVX512_TARGET inline __mmask8 scan_chunk(const PairScanInput& in, int k0, int n_mem,
                                                 __m512d xi, __m512d yi, __m512d zi, __m512d ri, __m256i row,
                                                 PairScanOutput& out, int& ne, int& nc) {
  const double* xr = in.xr;
  const __mmask8 lanes = __mmask8((1u << n_mem) - 1);
  // The slots, partners and kinds (0 in the other lanes).
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  __m256i slot = _mm256_add_epi32(_mm256_set1_epi32(k0), iota);
  __m256i j = _mm256_maskz_loadu_epi32(lanes, in.partners + k0);
  __m256i kind = _mm256_cvtepu8_epi32(_mm_maskz_loadu_epi8(lanes, in.kinds + k0));
  alignas(32) int jj[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(jj), j);
  // The partners' packed rows, transposed to x, y, z, R (lanes 4-7 only when used).
  __m256d xl, yl, zl, rl, xh = _mm256_setzero_pd(), yh = xh, zh = xh, rh = xh;
#define SEDROCK_ROW_OF(l) _mm256_load_pd(xr + 4 * std::size_t(jj[l]))
  transpose4(SEDROCK_ROW_OF(0), SEDROCK_ROW_OF(1), SEDROCK_ROW_OF(2), SEDROCK_ROW_OF(3), xl, yl, zl, rl);
  if (lanes & 0xF0) transpose4(SEDROCK_ROW_OF(4), SEDROCK_ROW_OF(5), SEDROCK_ROW_OF(6), SEDROCK_ROW_OF(7), xh, yh, zh, rh);
#undef SEDROCK_ROW_OF
  const __m512d xj = _mm512_insertf64x4(_mm512_zextpd256_pd512(xl), xh, 1);
  const __m512d yj = _mm512_insertf64x4(_mm512_zextpd256_pd512(yl), yh, 1);
  const __m512d zj = _mm512_insertf64x4(_mm512_zextpd256_pd512(zl), zh, 1);
  const __m512d rj = _mm512_insertf64x4(_mm512_zextpd256_pd512(rl), rh, 1);
  // d = x_j - x_i and |d|² = (dx² + dy²) + dz², in the scalar form's order
  const __m512d dx = _mm512_sub_pd(xj, xi), dy = _mm512_sub_pd(yj, yi), dz = _mm512_sub_pd(zj, zi);
  const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
  const __m512d rs = _mm512_add_pd(ri, rj);
  const __mmask8 near = _mm512_mask_cmp_pd_mask(lanes, d2, _mm512_mul_pd(rs, rs), _CMP_NGE_UQ);  // !(d2 >= rs²)
  // pair_kind::Bonded and above are evaluated whatever the distance
  const __mmask8 special = _mm256_mask_cmpge_epu32_mask(lanes, kind, _mm256_set1_epi32(2));
  const __mmask8 hit = __mmask8(near & ~special);
  const __mmask8 event = __mmask8(special | hit);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.events + ne), _mm256_maskz_compress_epi32(event, slot));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.touching + nc), _mm256_maskz_compress_epi32(hit, slot));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.touching_row + nc), _mm256_maskz_compress_epi32(hit, row));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.touching_partner + nc), _mm256_maskz_compress_epi32(hit, j));
  _mm512_storeu_pd(out.dx + nc, _mm512_maskz_compress_pd(hit, dx));
  _mm512_storeu_pd(out.dy + nc, _mm512_maskz_compress_pd(hit, dy));
  _mm512_storeu_pd(out.dz + nc, _mm512_maskz_compress_pd(hit, dz));
  _mm512_storeu_pd(out.d2 + nc, _mm512_maskz_compress_pd(hit, d2));
  ne += __builtin_popcount(unsigned(event));
  nc += __builtin_popcount(unsigned(hit));
  // Apart (0) for the rest (events keep their kind): stored only where a kind changes.
  const __mmask8 lapsed = _mm256_mask_test_epi32_mask(__mmask8(lanes & ~event), kind, kind);
  if (lapsed)
    _mm_mask_storeu_epi8(in.kinds + k0, __mmask16(lapsed), _mm_setzero_si128());
  return event;
}

SEDROCK_AVX512_TARGET void scan_avx512(const PairScanInput& in, int i0, int i1, PairScanOutput& out) {
  const int* off = in.offsets;
  const double* xr = in.xr;
  int ne = 0, nc = 0;
  for (int i = i0; i < i1;) {
    const double* own = xr + 4 * std::size_t(i);
    // The rows from i whose slots fit one vector together (consecutive slots: the lanes are in
    // memory order, row i + r's from off[i + r] - off[i] on).
    const int k0 = off[i];
    int m = 1;
    while (m < 8 && i + m < i1 && off[i + m + 1] - k0 <= 8) ++m;
    if (m >= 2) {
      __m512d xi = _mm512_set1_pd(own[0]), yi = _mm512_set1_pd(own[1]);
      __m512d zi = _mm512_set1_pd(own[2]), ri = _mm512_set1_pd(own[3]);
      __m256i row = _mm256_set1_epi32(i);
      for (int r = 1; r < m; ++r) {
        const __mmask8 from = __mmask8(~((1u << (off[i + r] - k0)) - 1));  // row i + r's lanes and those after
        const double* q = own + 4 * r;
        xi = _mm512_mask_mov_pd(xi, from, _mm512_set1_pd(q[0]));
        yi = _mm512_mask_mov_pd(yi, from, _mm512_set1_pd(q[1]));
        zi = _mm512_mask_mov_pd(zi, from, _mm512_set1_pd(q[2]));
        ri = _mm512_mask_mov_pd(ri, from, _mm512_set1_pd(q[3]));
        row = _mm256_mask_mov_epi32(row, from, _mm256_set1_epi32(i + r));
      }
      const int n = off[i + m] - k0, ne0 = ne;
      const __mmask8 event = scan_chunk(in, k0, n, xi, yi, zi, ri, row, out, ne, nc);
      for (int r = 0; r < m; ++r)
        out.row_end[i + r - i0] = ne0 + __builtin_popcount(unsigned(event) & ((1u << (off[i + r + 1] - k0)) - 1));
      i += m;
      continue;
    }
    const __m512d xi = _mm512_set1_pd(own[0]), yi = _mm512_set1_pd(own[1]);
    const __m512d zi = _mm512_set1_pd(own[2]), ri = _mm512_set1_pd(own[3]);
    for (int k = off[i], end = off[i + 1]; k < end; k += 8) {
      const int n_mem = end - k < 8 ? end - k : 8;
      scan_chunk(in, k, n_mem, xi, yi, zi, ri, _mm256_set1_epi32(i), out, ne, nc);
    }
    out.row_end[i - i0] = ne;
    ++i;
  }
  out.n_events = ne;
  out.n_touching = nc;
}

#endif

}  // namespace

bool pair_scan_packs(bool periodic) {
#ifdef SEDROCK_SCAN_AVX512
  return !periodic && detail::cpu_has_avx512();
#else
  (void)periodic;
  return false;
#endif
}

void scan_pair_rows(const PairScanInput& in, int i0, int i1, PairScanOutput& out) {
#ifdef SEDROCK_SCAN_AVX512
  if (in.xr) return scan_avx512(in, i0, i1, out);
#endif
  scan_scalar(in, i0, i1, out);
}

}  // namespace sedrock::dem
