// S2(r) by zero-padded FFT autocorrelation (FFTW), and the direct count it is checked against.
#include "sedrock/voxel/two_point.hpp"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <mutex>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {
std::mutex g_fftw_planner;  // FFTW planning is not thread-safe
}

TwoPointCorrelation two_point_correlation(const LabelVolume& v, Label phase, std::int64_t max_lag) {
  const auto& n = v.lattice.dims;
  if (v.labels.empty()) throw InputError("two-point correlation: empty image");
  std::int64_t smallest = 0;
  for (int a = 0; a < 3; ++a)
    if (n[a] > 1) smallest = smallest == 0 ? n[a] : std::min(smallest, n[a]);
  if (max_lag < 0) max_lag = smallest / 2;
  // Zero padding to n + max_lag (even) per axis: a circular lag Δ ≤ max_lag then never wraps a
  // product back into the image, so C(Δ) counts only pairs inside it.
  std::array<std::int64_t, 3> p;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t pad = std::min(max_lag, n[a] - 1);
    p[a] = n[a] > 1 ? n[a] + pad + ((n[a] + pad) % 2) : 1;
  }
  const std::int64_t total = p[0] * p[1] * p[2];
  const std::int64_t complex_count = p[2] * p[1] * (p[0] / 2 + 1);
  double* in = fftw_alloc_real(static_cast<std::size_t>(total));
  fftw_complex* out = fftw_alloc_complex(static_cast<std::size_t>(complex_count));
  if (!in || !out) {
    fftw_free(in);
    fftw_free(out);
    throw InputError("two-point correlation: cannot allocate the padded FFT arrays");
  }
  fftw_plan fwd, bwd;
  {
    std::lock_guard<std::mutex> lock(g_fftw_planner);
    fwd = fftw_plan_dft_r2c_3d(int(p[2]), int(p[1]), int(p[0]), in, out, FFTW_ESTIMATE);
    bwd = fftw_plan_dft_c2r_3d(int(p[2]), int(p[1]), int(p[0]), out, in, FFTW_ESTIMATE);
  }
  std::fill(in, in + total, 0.0);
  const auto want = static_cast<std::uint8_t>(phase);
  for (std::int64_t k = 0; k < n[2]; ++k)
    for (std::int64_t j = 0; j < n[1]; ++j)
      for (std::int64_t i = 0; i < n[0]; ++i)
        in[(k * p[1] + j) * p[0] + i] = v.at(i, j, k) == want ? 1.0 : 0.0;
  fftw_execute(fwd);
  for (std::int64_t c = 0; c < complex_count; ++c) {
    out[c][0] = out[c][0] * out[c][0] + out[c][1] * out[c][1];
    out[c][1] = 0;
  }
  fftw_execute(bwd);  // in[Δ mod p] = total · C(Δ)
  auto corr = [&](std::int64_t dx, std::int64_t dy, std::int64_t dz) {
    const std::int64_t ix = (dx + p[0]) % p[0], iy = (dy + p[1]) % p[1], iz = (dz + p[2]) % p[2];
    return in[(iz * p[1] + iy) * p[0] + ix] / static_cast<double>(total);
  };
  auto pairs = [&](std::int64_t dx, std::int64_t dy, std::int64_t dz) {
    return static_cast<double>((n[0] - std::abs(dx)) * (n[1] - std::abs(dy)) * (n[2] - std::abs(dz)));
  };
  TwoPointCorrelation res;
  res.voxel_m = v.lattice.voxel_m;
  std::array<std::int64_t, 3> lim;
  for (int a = 0; a < 3; ++a) lim[a] = std::min(max_lag, n[a] - 1);
  std::vector<double> csum(static_cast<std::size_t>(max_lag + 1), 0.0), nsum(csum.size(), 0.0);
  for (std::int64_t dz = -lim[2]; dz <= lim[2]; ++dz)
    for (std::int64_t dy = -lim[1]; dy <= lim[1]; ++dy)
      for (std::int64_t dx = -lim[0]; dx <= lim[0]; ++dx) {
        const double r = std::sqrt(double(dx * dx + dy * dy + dz * dz));
        const auto b = static_cast<std::size_t>(std::llround(r));
        if (b >= csum.size()) continue;
        csum[b] += corr(dx, dy, dz);
        nsum[b] += pairs(dx, dy, dz);
      }
  for (std::size_t b = 0; b < csum.size(); ++b) {
    if (nsum[b] <= 0) continue;
    res.r_voxels.push_back(static_cast<double>(b));
    res.s2.push_back(csum[b] / nsum[b]);
  }
  for (int a = 0; a < 3; ++a) {
    for (std::int64_t d = 0; d <= lim[a]; ++d) {
      std::array<std::int64_t, 3> lag{0, 0, 0};
      lag[a] = d;
      res.along_axis[a].push_back(corr(lag[0], lag[1], lag[2]) / pairs(lag[0], lag[1], lag[2]));
    }
  }
  {
    std::lock_guard<std::mutex> lock(g_fftw_planner);
    fftw_destroy_plan(fwd);
    fftw_destroy_plan(bwd);
  }
  fftw_free(in);
  fftw_free(out);
  return res;
}

double two_point_direct(const LabelVolume& v, Label phase, const std::array<std::int64_t, 3>& lag) {
  const auto& n = v.lattice.dims;
  const auto want = static_cast<std::uint8_t>(phase);
  std::int64_t both = 0, positions = 0;
  for (std::int64_t k = 0; k < n[2]; ++k)
    for (std::int64_t j = 0; j < n[1]; ++j)
      for (std::int64_t i = 0; i < n[0]; ++i) {
        const std::int64_t i2 = i + lag[0], j2 = j + lag[1], k2 = k + lag[2];
        if (i2 < 0 || j2 < 0 || k2 < 0 || i2 >= n[0] || j2 >= n[1] || k2 >= n[2]) continue;
        ++positions;
        both += (v.at(i, j, k) == want && v.at(i2, j2, k2) == want);
      }
  if (positions == 0) throw InputError("two-point correlation: lag larger than the image");
  return static_cast<double>(both) / static_cast<double>(positions);
}

}  // namespace sedrock::voxel
