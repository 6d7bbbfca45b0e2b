// Pair statistics of a pack on a cell grid.
#include "sedrock/dem/pack_stats.hpp"

#include "sedrock/dem/errors.hpp"

#include <algorithm>
#include <cmath>

namespace sedrock::dem {

double lens_volume(double a, double b, double d) {
  if (d >= a + b) return 0;
  if (d <= std::abs(a - b)) {
    const double r = std::min(a, b);
    return 4.0 / 3.0 * M_PI * r * r * r;
  }
  const double h = a + b - d;
  return M_PI * h * h * (d * d + 2 * d * b - 3 * b * b + 2 * d * a + 6 * a * b - 3 * a * a) / (12 * d);
}

double lens_area(double a, double b, double d) {
  if (d >= a + b) return 0;
  if (d <= std::abs(a - b)) {
    const double r = std::min(a, b);
    return M_PI * r * r;
  }
  const double x = (d * d + a * a - b * b) / (2 * d);
  const double y = d - x;
  return a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) - x * std::sqrt(std::max(0.0, a * a - x * x)) +
         b * b * std::acos(std::clamp(y / b, -1.0, 1.0)) - y * std::sqrt(std::max(0.0, b * b - y * y));
}

double pack_top(const Pack& pack) {
  double t = -1e300;
  for (const auto& g : pack.grains) t = std::max(t, (pack.dimension == 3 ? g.z : g.y) + g.r);
  return t;
}

std::vector<double> solid_fraction_profile_z(const Pack& pack, double bin_m) {
  if (pack.dimension != 3) throw InputError("solid-fraction profile: a 3D pack is needed");
  if (!(bin_m > 0) || !std::isfinite(bin_m)) throw InputError("solid-fraction profile: the bin must be positive");
  const double z0 = pack.box.lo[2], top = pack_top(pack);
  const double area = pack.box.extent(0) * pack.box.extent(1);
  if (!(area > 0)) throw InputError("solid-fraction profile: the box has no footprint");
  const std::size_t nb = std::size_t(std::max(1.0, std::ceil((top - z0) / bin_m)));
  if (nb > 100'000'000) throw InputError("solid-fraction profile: too many bins");
  std::vector<double> v(nb, 0.0);
  // Volume of a sphere of radius r below the plane at t (centre at 0), t in [-r, r].
  auto below = [](double r, double t) {
    t = std::clamp(t, -r, r);
    return M_PI * (r * r * t - t * t * t / 3 + 2 * r * r * r / 3);
  };
  for (const auto& g : pack.grains) {
    const long k0 = std::max(0L, long(std::floor((g.z - g.r - z0) / bin_m)));
    const long k1 = std::min(long(nb) - 1, long(std::floor((g.z + g.r - z0) / bin_m)));
    for (long k = k0; k <= k1; ++k) {
      const double a = z0 + double(k) * bin_m - g.z, b = a + bin_m;
      v[std::size_t(k)] += below(g.r, b) - below(g.r, a);
    }
  }
  for (auto& x : v) x /= area * bin_m;
  return v;
}

double pack_top_half_density(const Pack& pack, double bin_m) {
  const std::vector<double> f = solid_fraction_profile_z(pack, bin_m);
  const std::size_t nb = f.size();
  if (nb < 10) throw InputError("pack surface: the pack is lower than 10 slabs of " + format_g(bin_m) + " m");
  std::vector<double> mid(f.begin() + std::ptrdiff_t(nb / 5), f.begin() + std::ptrdiff_t(4 * nb / 5));
  std::nth_element(mid.begin(), mid.begin() + std::ptrdiff_t(mid.size() / 2), mid.end());
  const double half = 0.5 * mid[mid.size() / 2];
  const double z0 = pack.box.lo[2];
  // From the top down: the highest slab at or above half the bulk value; the surface lies between
  // its centre and the next slab's, where the profile crosses the half.
  for (std::size_t k = nb - 1; k-- > 0;)
    if (f[k] >= half) {
      const double zk = z0 + (double(k) + 0.5) * bin_m;
      return zk + bin_m * (f[k] - half) / (f[k] - f[k + 1]);
    }
  return pack_top(pack);  // not reached: the median slab is at or above half
}

Pack with_periodic_images(const Pack& pack, std::vector<int>* original, double margin_m) {
  Pack out = pack;
  if (original) {
    original->resize(pack.grains.size());
    for (std::size_t i = 0; i < pack.grains.size(); ++i) (*original)[i] = int(i);
  }
  for (int a = 0; a < 3; ++a) {
    if (!pack.periodic[std::size_t(a)]) continue;
    const double lo = pack.box.lo[std::size_t(a)], hi = pack.box.hi[std::size_t(a)], len = hi - lo;
    // Images of the images already made on earlier axes too: that covers the corners.
    const std::size_t n = out.grains.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Grain g = out.grains[i];
      const double c = a == 0 ? g.x : a == 1 ? g.y : g.z;
      double shift = 0;
      if (c - g.r - margin_m < lo) shift = len;
      else if (c + g.r + margin_m > hi) shift = -len;
      if (shift == 0) continue;
      Grain im = g;
      (a == 0 ? im.x : a == 1 ? im.y : im.z) += shift;
      out.grains.push_back(im);
      if (original) original->push_back((*original)[i]);
    }
  }
  return out;
}

std::vector<double> radii(const Pack& pack) {
  std::vector<double> r;
  r.reserve(pack.grains.size());
  for (const auto& g : pack.grains) r.push_back(g.r);
  return r;
}

OverlapStats overlap_stats(const Pack& pack_in, double tol) {
  OverlapStats s;
  // A periodic pack: its images join the grid. A pair (i, j) is counted from an original grain i
  // to an original j > i, or to an image of an original j > i, so that a pair across the boundary
  // (seen as i-image(j) and j-image(i)) counts once; volumes are of the originals only.
  double r_max = 0;
  for (const auto& g : pack_in.grains) r_max = std::max(r_max, g.r);
  std::vector<int> orig;
  const Pack pack = with_periodic_images(pack_in, &orig, r_max + std::max(tol, 0.0));
  const std::size_t n_orig = pack_in.grains.size();
  const auto& G = pack.grains;
  const int dim = pack.dimension;
  if (G.empty()) return s;
  double rmax = 0;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& g : G) {
    rmax = std::max(rmax, g.r);
    const double c[3] = {g.x, g.y, g.z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  for (const auto& g : pack_in.grains)
    s.grain_volume_m3 += dim == 3 ? 4.0 / 3.0 * M_PI * g.r * g.r * g.r : M_PI * g.r * g.r;
  double h = 2 * rmax + tol;
  int nc[3];
  auto dims = [&] {
    for (int a = 0; a < 3; ++a) nc[a] = (a == 2 && dim == 2) ? 1 : std::max(1, int((hi[a] - lo[a]) / h) + 1);
  };
  dims();
  while (double(nc[0]) * nc[1] * nc[2] > 8.0 * double(G.size()) + 1000) {
    h *= 1.5;
    dims();
  }
  std::vector<std::vector<int>> cells(std::size_t(nc[0]) * nc[1] * nc[2]);
  auto cidx = [&](const Grain& g, int* c) {
    const double x[3] = {g.x, g.y, g.z};
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int((x[a] - lo[a]) / h), 0, nc[a] - 1);
  };
  for (std::size_t i = 0; i < G.size(); ++i) {
    int c[3];
    cidx(G[i], c);
    cells[std::size_t((c[2] * nc[1] + c[1]) * nc[0] + c[0])].push_back(int(i));
  }
  double sum_ov = 0;
  long n_ov = 0;
  for (std::size_t i = 0; i < n_orig; ++i) {
    int c[3];
    cidx(G[i], c);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int X = c[0] + dx, Y = c[1] + dy, Z = c[2] + dz;
          if (X < 0 || Y < 0 || Z < 0 || X >= nc[0] || Y >= nc[1] || Z >= nc[2]) continue;
          for (int j : cells[std::size_t((Z * nc[1] + Y) * nc[0] + X)]) {
            if (orig[std::size_t(j)] <= int(i)) continue;
            const Grain& a = G[i];
            const Grain& b = G[std::size_t(j)];
            const double d = std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
            const double ov = a.r + b.r - d;
            if (ov + tol > 0) ++s.contacts;
            if (ov > 0) {
              sum_ov += ov;
              ++n_ov;
              s.max_overlap_m = std::max(s.max_overlap_m, ov);
              s.lens_volume_m3 += dim == 3 ? lens_volume(a.r, b.r, d) : lens_area(a.r, b.r, d);
            }
          }
        }
  }
  s.mean_overlap_m = n_ov ? sum_ov / double(n_ov) : 0;
  s.coordination = 2.0 * double(s.contacts) / double(n_orig);
  return s;
}

}  // namespace sedrock::dem
