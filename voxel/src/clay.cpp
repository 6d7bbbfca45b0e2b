// Clay flakes on grain surfaces (lining) and in pores (filling), rasterized as oriented plates.
#include "sedrock/voxel/clay.hpp"

#include <cmath>
#include <random>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/sphere_index.hpp"

namespace sedrock::voxel {

namespace {
using Vec = std::array<double, 3>;
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec normalised(Vec a) {
  const double n = std::sqrt(dot(a, a));
  for (double& x : a) x /= n;
  return a;
}
Vec random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, 1);
  for (;;) {
    Vec v{g(rng), g(rng), g(rng)};
    if (dot(v, v) > 1e-12) return normalised(v);
  }
}
Vec any_perpendicular(const Vec& u, std::mt19937_64& rng) {
  for (;;) {
    const Vec t = cross(u, random_unit(rng));
    if (dot(t, t) > 1e-6) return normalised(t);
  }
}

/// A plate: centre c, axes e0 (extent [lo0, hi0]), e1 (±half1), normal n (±half_t).
struct Plate {
  Vec c, e0, e1, n;
  double lo0, hi0, half1, half_t;
};

/// Turn pore voxels inside the plate into clay, at most `budget`; returns how many.
std::int64_t rasterize_plate(LabelGrid& grid, const Plate& p, std::int64_t budget) {
  const VoxelLattice& lat = grid.lattice();
  const double h = lat.voxel_m;
  const double half_t = std::max(p.half_t, 0.5 * h * (std::abs(p.n[0]) + std::abs(p.n[1]) + std::abs(p.n[2])));
  const double reach = std::max({std::abs(p.lo0), std::abs(p.hi0)}) + p.half1 + half_t;
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((p.c[a] - reach - lat.origin_m[a]) / h)));
    hi[a] = std::min<std::int64_t>(lat.dims[a] - 1,
                                   static_cast<std::int64_t>(std::floor((p.c[a] + reach - lat.origin_m[a]) / h)));
  }
  std::int64_t added = 0;
  for (std::int64_t k = lo[2]; k <= hi[2] && added < budget; ++k)
    for (std::int64_t j = lo[1]; j <= hi[1] && added < budget; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0] && added < budget; ++i) {
        const Vec d{lat.centre_m(0, i) - p.c[0], lat.centre_m(1, j) - p.c[1], lat.centre_m(2, k) - p.c[2]};
        const double s0 = dot(d, p.e0), s1 = dot(d, p.e1), st = dot(d, p.n);
        if (s0 < p.lo0 || s0 > p.hi0 || std::abs(s1) > p.half1 || std::abs(st) > half_t) continue;
        if (grid.get(i, j, k) != Label::pore) continue;
        grid.set(i, j, k, Label::clay);
        ++added;
      }
  return added;
}

bool voxel_of(const VoxelLattice& lat, const Vec& x, std::int64_t c[3]) {
  for (int a = 0; a < 3; ++a) {
    c[a] = static_cast<std::int64_t>(std::floor((x[a] - lat.origin_m[a]) / lat.voxel_m));
    if (c[a] < 0 || c[a] >= lat.dims[a]) return false;
  }
  return true;
}
}  // namespace

void validate_clay_params(const ClayParams& p) {
  auto fraction = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0 || v > 1) throw InputError(std::string("clay ") + name + " must be a fraction in [0, 1]");
  };
  auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0) throw InputError(std::string("clay ") + name + " must be finite and positive");
  };
  fraction(p.lining_fraction, "lining_fraction");
  fraction(p.filling_fraction, "filling_fraction");
  positive(p.flake_length_m, "flake_length_m");
  positive(p.flake_width_m, "flake_width_m");
  positive(p.flake_thickness_m, "flake_thickness_m");
  positive(p.aggregate_radius_m, "aggregate_radius_m");
  if (p.flakes_per_aggregate < 1 || p.flakes_per_aggregate > kMaxFlakesPerAggregate)
    throw InputError("clay flakes_per_aggregate must lie in 1.." + std::to_string(kMaxFlakesPerAggregate) + ", got " +
                     std::to_string(p.flakes_per_aggregate));
  if (!std::isfinite(p.contact_exclusion_m)) throw InputError("clay contact_exclusion_m must be finite");
}

namespace {

// Give up after this many consecutive draws that add no clay (the sites are used up).
constexpr std::int64_t max_idle = 20000;

/// A lining flake at `base` on a grain surface of outward normal `u`: normal to the surface
/// (growing into the pore) or lying on it, by p.lining_orientation.
Plate lining_plate(const Vec& base, const Vec& u, const ClayParams& p, std::mt19937_64& rng) {
const Vec t1 = any_perpendicular(u, rng);
Plate plate;
plate.c = base;
if (p.lining_orientation == FlakeOrientation::normal) {
  plate.e0 = u;  // grows outward into the pore
  plate.lo0 = 0;
  plate.hi0 = p.flake_length_m;
  plate.e1 = t1;
  plate.half1 = 0.5 * p.flake_width_m;
  plate.n = cross(u, t1);
  plate.half_t = 0.5 * p.flake_thickness_m;
} else {
  plate.e0 = t1;  // lies on the surface
  plate.lo0 = -0.5 * p.flake_length_m;
  plate.hi0 = 0.5 * p.flake_length_m;
  plate.e1 = cross(u, t1);
  plate.half1 = 0.5 * p.flake_width_m;
  plate.n = u;
  plate.c = {base[0] + 0.5 * p.flake_thickness_m * u[0], base[1] + 0.5 * p.flake_thickness_m * u[1],
             base[2] + 0.5 * p.flake_thickness_m * u[2]};
  plate.half_t = 0.5 * p.flake_thickness_m;
}
  return plate;
}

/// Pore-lining clay: flakes at random points of the grain surfaces (grains drawn ∝ R²), away from
/// the grain contacts, until `target` voxels are clay.
void place_lining(LabelGrid& grid, const std::vector<Sphere>& spheres, const ClayParams& p, std::int64_t target,
                  std::mt19937_64& rng, std::uniform_real_distribution<double>& u01, ClayStats& stats) {
  const VoxelLattice& lat = grid.lattice();
  const Box3 box = lat.covered_box();
  const std::int64_t lining_target = target;
  // Grains whose surface meets the region, drawn ∝ R².
  std::vector<std::size_t> cand;
  std::vector<double> cumulative;
  double total = 0;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Sphere& s = spheres[i];
    double d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double c = s.centre_m[a];
      const double e = c < box.lo_m[a] ? box.lo_m[a] - c : (c > box.hi_m[a] ? c - box.hi_m[a] : 0.0);
      d2 += e * e;
    }
    if (d2 > s.radius_m * s.radius_m) continue;
    cand.push_back(i);
    total += s.radius_m * s.radius_m;
    cumulative.push_back(total);
  }
  if (cand.empty()) throw InputError("clay: no grain surface in the region for pore lining");
  const double rmax = max_radius_m(spheres);
  const SphereIndex index(spheres, 2 * rmax);
  const double exclusion = p.contact_exclusion_m >= 0 ? p.contact_exclusion_m : p.flake_length_m;
  std::vector<std::uint32_t> near;
  std::int64_t attempts = 0;
  while (stats.lining_voxels < lining_target) {
    if (++attempts > max_idle) {
      throw InputError("clay: could not place the pore lining after " + std::to_string(stats.lining_voxels) +
                       " voxels: no free grain surface left (lower lining_fraction or the flake size)");
    }
    const double pick = u01(rng) * total;
    const std::size_t g = cand[static_cast<std::size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), pick) -
                                                        cumulative.begin())];
    const Sphere& s = spheres[g];
    const Vec u = random_unit(rng);
    const Vec q{s.centre_m[0] + s.radius_m * u[0], s.centre_m[1] + s.radius_m * u[1], s.centre_m[2] + s.radius_m * u[2]};
    // Not at a contact: no other grain within the exclusion distance of the surface point.
    near.clear();
    index.within(q, rmax + exclusion, near);
    bool at_contact = false;
    for (std::uint32_t j : near) {
      if (j == g) continue;
      const Sphere& o = spheres[j];
      const Vec d{q[0] - o.centre_m[0], q[1] - o.centre_m[1], q[2] - o.centre_m[2]};
      if (std::sqrt(dot(d, d)) - o.radius_m < exclusion) {
        at_contact = true;
        break;
      }
    }
    if (at_contact) continue;
    // Base: first pore voxel outward along the normal (through cement), within 0.5 R.
    Vec base = q;
    bool found = false;
    for (double t = 0; t <= 0.5 * s.radius_m; t += 0.5 * lat.voxel_m) {
      const Vec x{q[0] + t * u[0], q[1] + t * u[1], q[2] + t * u[2]};
      std::int64_t c[3];
      if (!voxel_of(lat, x, c)) break;
      const Label l = grid.get(c[0], c[1], c[2]);
      if (l == Label::pore) {
        base = x;
        found = true;
        break;
      }
      if (l == Label::clay) break;
    }
    if (!found) continue;
    const Plate plate = lining_plate(base, u, p, rng);
    const std::int64_t added = rasterize_plate(grid, plate, lining_target - stats.lining_voxels);
    if (added > 0) {
      ++stats.flakes;
      attempts = 0;
    }
    stats.lining_voxels += added;
  }
}

/// Pore-filling clay: flakes (or aggregates of flakes) of random orientation at random pore
/// voxels until `target` voxels are clay.
void place_filling(LabelGrid& grid, const ClayParams& p, std::int64_t target, std::mt19937_64& rng,
                   std::uniform_real_distribution<double>& u01, ClayStats& stats) {
  const VoxelLattice& lat = grid.lattice();
  const std::int64_t filling_target = target;
  std::uniform_int_distribution<std::int64_t> pick_i(0, lat.dims[0] - 1), pick_j(0, lat.dims[1] - 1),
      pick_k(0, lat.dims[2] - 1);
  std::int64_t attempts = 0;
  while (stats.filling_voxels < filling_target) {
    if (++attempts > max_idle) throw InputError("clay: could not place the pore filling (no pore voxel found)");
    const std::int64_t i = pick_i(rng), j = pick_j(rng), k = pick_k(rng);
    if (grid.get(i, j, k) != Label::pore) continue;
    const Vec centre{lat.centre_m(0, i), lat.centre_m(1, j), lat.centre_m(2, k)};
    for (int f = 0; f < p.flakes_per_aggregate && stats.filling_voxels < filling_target; ++f) {
      Vec c = centre;
      if (p.flakes_per_aggregate > 1) {
        const Vec d = random_unit(rng);
        const double r = p.aggregate_radius_m * std::cbrt(u01(rng));
        for (int a = 0; a < 3; ++a) c[a] += r * d[a];
      }
      Plate plate;
      plate.c = c;
      plate.n = random_unit(rng);
      plate.e0 = any_perpendicular(plate.n, rng);
      plate.e1 = cross(plate.n, plate.e0);
      plate.lo0 = -0.5 * p.flake_length_m;
      plate.hi0 = 0.5 * p.flake_length_m;
      plate.half1 = 0.5 * p.flake_width_m;
      plate.half_t = 0.5 * p.flake_thickness_m;
      const std::int64_t added = rasterize_plate(grid, plate, filling_target - stats.filling_voxels);
      if (added > 0) {
        ++stats.flakes;
        attempts = 0;
      }
      stats.filling_voxels += added;
    }
  }
}

}  // namespace

ClayStats apply_clay(LabelGrid& grid, const std::vector<Sphere>& spheres, const ClayParams& p) {
  validate_clay_params(p);
  validate_spheres(spheres);
  ClayStats stats;
  const VoxelLattice& lat = grid.lattice();
  const double n = static_cast<double>(lat.count());
  std::int64_t lining_target = std::llround(p.lining_fraction * n);
  std::int64_t filling_target = std::llround(p.filling_fraction * n);
  if (lining_target + filling_target == 0) return stats;
  const auto counts = grid.label_counts();
  if (lining_target + filling_target > counts[0]) {
    throw InputError("clay: lining_fraction + filling_fraction exceeds the pore fraction left (" +
                     std::to_string(static_cast<double>(counts[0]) / n) + ")");
  }
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> u01(0, 1);
  if (lining_target > 0) place_lining(grid, spheres, p, lining_target, rng, u01, stats);
  if (filling_target > 0) place_filling(grid, p, filling_target, rng, u01, stats);
  return stats;
}

}  // namespace sedrock::voxel
