// Random sequential addition on a cell grid: each trial checks only nearby grains.
#include "sedrock/dem/placement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sedrock/dem/errors.hpp"

namespace sedrock::dem {

double solid_fraction(const std::vector<double>& radii, const Box& box, int dim) {
  double v = 0;
  for (double r : radii) v += dim == 3 ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r;
  const double bv = dim == 3 ? box.extent(0) * box.extent(1) * box.extent(2) : box.extent(0) * box.extent(1);
  return v / bv;
}

Pack place_random(const std::vector<double>& radii_in, Box box, Random& rng, const PlacementOptions& opt) {
  const int dim = opt.dimension;
  const int up = dim - 1;  // vertical axis: z in 3D, y in 2D
  if (radii_in.empty()) throw InputError("placement: no grains to place");
  if (!(opt.max_solid_fraction > 0 && opt.max_solid_fraction < 1))
    throw InputError("placement: 'max_placement_solid_fraction' must lie in (0, 1), got " +
                     std::to_string(opt.max_solid_fraction));
  double rmax = 0;
  for (double r : radii_in) {
    if (!std::isfinite(r) || !(r > 0)) throw InputError("placement: radius must be finite and positive");
    rmax = std::max(rmax, r);
  }
  for (int a = 0; a < dim; ++a)
    if (!(box.extent(a) > 2 * rmax))
      throw InputError("placement: the box is not wider than the largest grain along axis " + std::to_string(a));
  const double frac = solid_fraction(radii_in, box, dim);
  if (frac > opt.max_solid_fraction) {
    if (!opt.grow_height) {
      std::ostringstream s;
      s << "more grains than fit: solid fraction " << frac << " in the placement box exceeds "
        << opt.max_solid_fraction << " (random placement jams near 0.38)";
      throw InputError(s.str());
    }
    box.hi[std::size_t(up)] = box.lo[std::size_t(up)] + box.extent(up) * frac / opt.max_solid_fraction;
  }
  std::vector<double> radii = radii_in;
  std::vector<std::size_t> order(radii.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return radii[a] > radii[b]; });

  const double h = 2 * rmax;
  int nc[3] = {1, 1, 1};
  for (int a = 0; a < dim; ++a) nc[a] = std::max(1, int(box.extent(a) / h));
  std::vector<std::vector<int>> cells(std::size_t(nc[0]) * nc[1] * nc[2]);
  auto cell = [&](const double* x, int* c) {
    for (int a = 0; a < 3; ++a) {
      c[a] = a < dim ? int((x[a] - box.lo[std::size_t(a)]) / (box.extent(a) / nc[a])) : 0;
      c[a] = std::clamp(c[a], 0, nc[a] - 1);
    }
  };
  Pack pack;
  pack.dimension = dim;
  pack.box = box;
  pack.has_box = true;
  pack.grains.resize(radii.size());
  std::vector<char> placed(radii.size(), 0);
  for (std::size_t oi : order) {
    const double r = radii[oi];
    bool ok = false;
    for (int t = 0; t < opt.max_attempts_per_grain && !ok; ++t) {
      double x[3] = {0, 0, 0};
      for (int a = 0; a < dim; ++a)
        x[a] = opt.periodic[std::size_t(a)] ? rng.uniform(box.lo[std::size_t(a)], box.hi[std::size_t(a)])
                                            : rng.uniform(box.lo[std::size_t(a)] + r, box.hi[std::size_t(a)] - r);
      int c[3];
      cell(x, c);
      ok = true;
      for (int dz = (dim == 3 ? -1 : 0); dz <= (dim == 3 ? 1 : 0) && ok; ++dz)
        for (int dy = -1; dy <= 1 && ok; ++dy)
          for (int dx = -1; dx <= 1 && ok; ++dx) {
            int X = c[0] + dx, Y = c[1] + dy, Z = c[2] + dz;
            // A periodic axis wraps the neighbour cell; the distance is then the minimum image.
            if (opt.periodic[0]) X = (X + nc[0]) % nc[0];
            if (opt.periodic[1]) Y = (Y + nc[1]) % nc[1];
            if (opt.periodic[2]) Z = (Z + nc[2]) % nc[2];
            if (X < 0 || Y < 0 || Z < 0 || X >= nc[0] || Y >= nc[1] || Z >= nc[2]) continue;
            for (int j : cells[std::size_t((Z * nc[1] + Y) * nc[0] + X)]) {
              const Grain& g = pack.grains[std::size_t(j)];
              double dd[3] = {g.x - x[0], g.y - x[1], g.z - x[2]};
              for (int a = 0; a < 3; ++a)
                if (opt.periodic[std::size_t(a)]) dd[a] -= box.extent(a) * std::round(dd[a] / box.extent(a));
              const double ddx = dd[0], ddy = dd[1], ddz = dd[2];
              const double rs = g.r + r;
              if (ddx * ddx + ddy * ddy + ddz * ddz < rs * rs) {
                ok = false;
                break;
              }
            }
          }
      if (ok) {
        pack.grains[oi] = Grain{std::int64_t(oi), x[0], x[1], x[2], r};
        cells[std::size_t((c[2] * nc[1] + c[1]) * nc[0] + c[0])].push_back(int(oi));
        placed[oi] = 1;
      }
    }
    if (!ok) {
      std::ostringstream s;
      s << "more grains than fit: random placement could not place grain " << oi << " (radius " << r
        << " m) after " << opt.max_attempts_per_grain << " attempts; use a taller box";
      throw InputError(s.str());
    }
  }
  return pack;
}

}  // namespace sedrock::dem
