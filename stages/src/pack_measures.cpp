// Region porosity and profiles through the voxel library.
#include "sedrock/stages/pack_measures.hpp"

#include <limits>

#include <unordered_map>

#include <cmath>
#include <iostream>
#include <sstream>

#include "sedrock/stages/section_picture.hpp"

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/dem/size_distribution.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/images.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "sedrock/voxel/tiles.hpp"

namespace sedrock::app {

std::vector<voxel::Sphere> spheres_of(const dem::Pack& pack_in) {
  const dem::Pack pack = dem::with_periodic_images(pack_in);
  std::vector<voxel::Sphere> s;
  s.reserve(pack.grains.size());
  for (const auto& g : pack.grains) s.push_back(voxel::Sphere{{g.x, g.y, g.z}, g.r});
  return s;
}

voxel::Box3 power_cell_domain(const dem::Pack& pack) {
  voxel::Box3 d{pack.box.lo, pack.box.hi};
  double r_max = 0;
  for (const auto& g : pack.grains) r_max = std::max(r_max, g.r);
  for (std::size_t a = 0; a < 3; ++a)
    if (pack.periodic[a]) {
      d.lo_m[a] -= 2 * r_max;
      d.hi_m[a] += 2 * r_max;
    }
  return d;
}

namespace {
/// The pore fraction of `region` at `voxel_m`, rasterized by tiles of at most 2^26 voxels (about
/// 300 MB at a time): the same count as the whole region's grid, for regions of any size.
double pore_fraction(const std::vector<voxel::Sphere>& spheres, const Region& region, double voxel_m) {
  const auto lattice = voxel::make_lattice(voxel::box_from_region(region), voxel_m, std::numeric_limits<std::int64_t>::max());
  const voxel::TilePlan plan = voxel::plan_tiles(lattice, std::int64_t{1} << 26);
  std::int64_t pores = 0;
  for (std::int64_t t = 0; t < plan.tiles(); ++t)
    pores += voxel::rasterize_spheres(spheres, voxel::tile_lattice(lattice, plan, t)).label_counts()[0];
  return static_cast<double>(pores) / static_cast<double>(lattice.count());
}
}  // namespace

double voxel_porosity(const dem::Pack& pack, const Region& region, double voxel_m) {
  return pore_fraction(spheres_of(pack), region, voxel_m);
}

std::vector<std::array<double, 2>> porosity_profile_z(const dem::Pack& pack, const Region& region, double z0,
                                                      double z1, double bin_m, double voxel_m) {
  std::vector<std::array<double, 2>> out;
  const auto spheres = spheres_of(pack);
  for (double z = z0; z + bin_m <= z1 + 1e-12; z += bin_m) {
    Region r = region;
    r[4] = z;
    r[5] = z + bin_m;
    out.push_back({z + 0.5 * bin_m, pore_fraction(spheres, r, voxel_m)});
  }
  return out;
}

void check_voxel_size(const Region& region, double voxel_m, const std::string& field) {
  if (!std::isfinite(voxel_m) || !(voxel_m > 0))
    throw dem::InputError("'" + field + "' must be finite and positive, got " + std::to_string(voxel_m));
  if (!region_is_valid(region)) return;
  try {
    (void)voxel::make_lattice(voxel::box_from_region(region), voxel_m);
  } catch (const voxel::InputError& e) {
    throw dem::InputError("'" + field + "': " + e.what());
  }
}

bool region_is_valid(const Region& r) { return r[1] > r[0] && r[3] > r[2] && r[5] > r[4]; }

Json porosity_or_null(const dem::Pack& pack, const Region& region, double voxel_m, const std::string& what) {
  if (!region_is_valid(region)) {
    std::cerr << "warning: the " << what << " is empty for this footprint; its porosity is null\n";
    return Json(nullptr);
  }
  return Json(voxel_porosity(pack, region, voxel_m));
}

Region paper_region(const dem::Box& b) {
  const double cx = 0.5 * (b.lo[0] + b.hi[0]), cy = 0.5 * (b.lo[1] + b.hi[1]);
  return {cx - 0.3e-3, cx + 0.3e-3, cy - 0.3e-3, cy + 0.3e-3, b.lo[2] + 2.2e-3, b.lo[2] + 2.8e-3};
}

Region paper_layer(const dem::Box& b, const std::array<bool, 3>& periodic) {
  const double ix = periodic[0] ? 0.0 : 0.5e-3, iy = periodic[1] ? 0.0 : 0.5e-3;
  return {b.lo[0] + ix, b.hi[0] - ix, b.lo[1] + iy, b.hi[1] - iy, b.lo[2] + 2.2e-3, b.lo[2] + 2.8e-3};
}

void write_section_png(const dem::Pack& pack, const Region& region, int axis, double voxel_m, const std::string& path,
                       const std::string& what) {
  Region slab = region;
  const double mid = 0.5 * (region[std::size_t(2 * axis)] + region[std::size_t(2 * axis + 1)]);
  slab[std::size_t(2 * axis)] = mid - 0.5 * voxel_m;
  slab[std::size_t(2 * axis + 1)] = mid + 0.5 * voxel_m;
  const auto lattice = voxel::make_lattice(voxel::box_from_region(slab), voxel_m);
  const auto vol = voxel::rasterize_spheres(spheres_of(pack), lattice).to_volume();
  std::int64_t smallest = 1 << 30;
  for (int a = 0; a < 3; ++a)
    if (a != axis) smallest = std::min(smallest, lattice.dims[std::size_t(a)]);
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  std::ostringstream t;
  t.precision(4);
  t << what << ": section " << kAxis[axis] << " = " << mid * 1e3 << " mm";
  write_label_section(path, vol, axis, 0, t.str(), section_zoom(smallest));
}

Json region_json(const Region& r) { return Json::array({r[0], r[1], r[2], r[3], r[4], r[5]}); }

Json size_curve_json(const std::vector<double>& radii) {
  const auto q = dem::radius_quantiles(radii, {0.1, 0.5, 0.9});
  if (q.size() != 3) return Json::object();
  return Json{{"r10_m", q[0]}, {"r50_m", q[1]}, {"r90_m", q[2]}};
}

std::pair<double, long> tracked_vertical_strain(const dem::Pack& before, const dem::Pack& after, const Region& region) {
  std::unordered_map<std::int64_t, double> z_after;
  z_after.reserve(after.grains.size());
  for (const auto& g : after.grains) z_after[g.id] = g.z;
  double sz = 0, sz2 = 0, sw = 0, szw = 0;
  long n = 0;
  for (const auto& g : before.grains) {
    if (g.x < region[0] || g.x >= region[1] || g.y < region[2] || g.y >= region[3] || g.z < region[4] || g.z >= region[5])
      continue;
    const auto it = z_after.find(g.id);
    if (it == z_after.end()) continue;
    sz += g.z;
    sz2 += g.z * g.z;
    sw += it->second;
    szw += g.z * it->second;
    ++n;
  }
  if (n < 10) return {std::nan(""), n};
  const double var = sz2 / double(n) - (sz / double(n)) * (sz / double(n));
  const double cov = szw / double(n) - (sz / double(n)) * (sw / double(n));
  return {var > 0 ? 1 - cov / var : std::nan(""), n};
}

}  // namespace sedrock::app
