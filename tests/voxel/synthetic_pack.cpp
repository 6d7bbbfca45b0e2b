// Over-compressed random pack by overlap relaxation in a periodic cube (see synthetic_pack.hpp).
#include "synthetic_pack.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace sedrock::voxel::testing {

SyntheticPack make_compressed_pack(int count, double rmin, double rmax, double eta, std::uint64_t seed,
                                   double margin, int iterations) {
  constexpr double kPi = 3.14159265358979323846;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ur(rmin, rmax), u01(0, 1);
  std::vector<double> r(count);
  double vol = 0;
  for (double& x : r) {
    x = ur(rng);
    vol += 4.0 / 3.0 * kPi * x * x * x;
  }
  const double L = std::cbrt(vol / eta);
  std::vector<std::array<double, 3>> c(count), disp(count);
  for (auto& p : c)
    for (double& x : p) x = u01(rng) * L;
  auto wrap = [L](double d) { return d - L * std::round(d / L); };
  double max_overlap = 0;
  for (int it = 0; it < iterations; ++it) {
    for (auto& d : disp) d = {0, 0, 0};
    max_overlap = 0;
    for (int i = 0; i < count; ++i)
      for (int j = i + 1; j < count; ++j) {
        const double dx = wrap(c[j][0] - c[i][0]), dy = wrap(c[j][1] - c[i][1]), dz = wrap(c[j][2] - c[i][2]);
        const double sum = r[i] + r[j];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 >= sum * sum) continue;
        const double d = std::sqrt(d2);
        const double delta = sum - d;
        max_overlap = std::max(max_overlap, delta / std::min(r[i], r[j]));
        const double s = 0.25 * delta / std::max(d, 1e-12);
        disp[i][0] -= s * dx; disp[i][1] -= s * dy; disp[i][2] -= s * dz;
        disp[j][0] += s * dx; disp[j][1] += s * dy; disp[j][2] += s * dz;
      }
    for (int i = 0; i < count; ++i)
      for (int a = 0; a < 3; ++a) {
        c[i][a] += disp[i][a];
        c[i][a] -= L * std::floor(c[i][a] / L);
      }
  }
  SyntheticPack pack;
  pack.side_m = L;
  pack.max_overlap_fraction = max_overlap;
  double rsum = 0;
  for (double x : r) rsum += x;
  pack.mean_radius_m = rsum / count;
  for (int a = 0; a < 3; ++a) {
    pack.domain.lo_m[a] = -margin;
    pack.domain.hi_m[a] = L + margin;
  }
  for (int i = 0; i < count; ++i)
    for (int ix = -1; ix <= 1; ++ix)
      for (int iy = -1; iy <= 1; ++iy)
        for (int iz = -1; iz <= 1; ++iz) {
          const std::array<double, 3> p{c[i][0] + ix * L, c[i][1] + iy * L, c[i][2] + iz * L};
          bool keep = true;
          for (int a = 0; a < 3; ++a) keep = keep && p[a] >= -margin && p[a] <= L + margin;
          if (keep) pack.spheres.push_back({p, r[i]});
        }
  return pack;
}

}  // namespace sedrock::voxel::testing
