// Region/lattice construction and sphere-list checks.
#include "sedrock/voxel/geometry.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

bool Box3::contains(const Box3& other, double tolerance_m) const {
  for (int a = 0; a < 3; ++a) {
    if (other.lo_m[a] < lo_m[a] - tolerance_m || other.hi_m[a] > hi_m[a] + tolerance_m) return false;
  }
  return true;
}

Box3 box_from_region(const std::array<double, 6>& r) {
  Box3 b;
  for (int a = 0; a < 3; ++a) {
    b.lo_m[a] = r[2 * a];
    b.hi_m[a] = r[2 * a + 1];
  }
  return b;
}

std::array<double, 6> region_from_box(const Box3& b) {
  return {b.lo_m[0], b.hi_m[0], b.lo_m[1], b.hi_m[1], b.lo_m[2], b.hi_m[2]};
}

Box3 VoxelLattice::covered_box() const {
  Box3 b;
  for (int a = 0; a < 3; ++a) {
    b.lo_m[a] = origin_m[a] + static_cast<double>(first[a]) * voxel_m;
    b.hi_m[a] = origin_m[a] + static_cast<double>(first[a] + dims[a]) * voxel_m;
  }
  return b;
}

VoxelLattice make_lattice(const Box3& region, double voxel_m, std::int64_t max_voxels) {
  static const char* axis_name[3] = {"x", "y", "z"};
  if (!std::isfinite(voxel_m) || voxel_m <= 0) {
    std::ostringstream m;
    m << "voxel size must be finite and positive (got " << voxel_m << " m)";
    throw InputError(m.str());
  }
  VoxelLattice lat;
  lat.voxel_m = voxel_m;
  long double total = 1;
  for (int a = 0; a < 3; ++a) {
    const double lo = region.lo_m[a], hi = region.hi_m[a];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      throw InputError(std::string("region ") + axis_name[a] + " bounds must be finite");
    }
    if (!(hi > lo)) {
      std::ostringstream m;
      m << "region " << axis_name[a] << " is empty or inverted (" << lo << " .. " << hi << " m)";
      throw InputError(m.str());
    }
    // In long double and without a conversion to an integer type first: 1 mm / 1e-300 m does not
    // fit in any integer, and llround of it is undefined.
    const long double n = std::roundl(static_cast<long double>(hi - lo) / static_cast<long double>(voxel_m));
    if (!(n >= 1)) {
      std::ostringstream m;
      m << "voxel size " << voxel_m << " m is larger than the region along " << axis_name[a] << " ("
        << (hi - lo) << " m): not even one voxel";
      throw InputError(m.str());
    }
    lat.origin_m[a] = lo;
    lat.dims[a] = static_cast<std::int64_t>(std::min<long double>(n, 1e18L));
    total *= n;
  }
  if (total > static_cast<long double>(max_voxels)) {
    // Refused before anything is allocated; the label image alone takes 4 bytes a voxel.
    std::ostringstream m;
    m << "voxel size " << voxel_m << " m gives " << static_cast<double>(total) << " voxels, more than the limit of "
      << (max_voxels == kMaxVoxels ? std::string("2^31") : std::to_string(max_voxels))
      << " (the label image alone would need "
      << static_cast<double>(total) * 4.0 / (1024.0 * 1024.0 * 1024.0)
      << " GiB); use a larger voxel, a smaller region, or a tiled run (--max-memory)";
    throw InputError(m.str());
  }
  return lat;
}

void validate_spheres(const std::vector<Sphere>& spheres) {
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Sphere& s = spheres[i];
    for (double c : s.centre_m) {
      if (!std::isfinite(c)) {
        throw InputError("sphere " + std::to_string(i) + ": centre is not finite");
      }
    }
    if (!std::isfinite(s.radius_m) || s.radius_m <= 0) {
      throw InputError("sphere " + std::to_string(i) + ": radius must be finite and positive");
    }
  }
}

Box3 sphere_bounds(const std::vector<Sphere>& spheres) {
  Box3 b;
  if (spheres.empty()) return b;
  for (int a = 0; a < 3; ++a) {
    b.lo_m[a] = std::numeric_limits<double>::infinity();
    b.hi_m[a] = -std::numeric_limits<double>::infinity();
  }
  for (const Sphere& s : spheres) {
    for (int a = 0; a < 3; ++a) {
      b.lo_m[a] = std::min(b.lo_m[a], s.centre_m[a] - s.radius_m);
      b.hi_m[a] = std::max(b.hi_m[a], s.centre_m[a] + s.radius_m);
    }
  }
  return b;
}

double mean_radius_m(const std::vector<Sphere>& spheres) {
  if (spheres.empty()) return 0;
  double sum = 0;
  for (const Sphere& s : spheres) sum += s.radius_m;
  return sum / static_cast<double>(spheres.size());
}

}  // namespace sedrock::voxel
