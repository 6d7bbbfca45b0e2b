// The cement neck of a pair in a label image (necks.hpp).
#include "sedrock/voxel/necks.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

Neck measure_neck(const LabelVolume& volume, const Sphere& a, const Sphere& b, const std::vector<Sphere>& others,
                  int rays) {
  using V3 = Eigen::Vector3d;
  if (!(a.radius_m > 0) || !(b.radius_m > 0)) throw InputError("measure_neck: radii must be > 0");
  if (rays < 8) throw InputError("measure_neck: rays must be >= 8");
  const V3 ca(a.centre_m[0], a.centre_m[1], a.centre_m[2]), cb(b.centre_m[0], b.centre_m[1], b.centre_m[2]);
  const double d = (cb - ca).norm();
  if (!(d > 0)) throw InputError("measure_neck: the two centres coincide");
  const V3 n = (cb - ca) / d;
  // The radical plane: equal power distance |p − c|² − R² to both centres.
  const double t = (d * d + a.radius_m * a.radius_m - b.radius_m * b.radius_m) / (2 * d);
  const V3 p0 = ca + std::clamp(t, 0.0, d) * n;
  // An orthonormal basis (u, v) of the plane.
  const V3 helper = std::abs(n.x()) < 0.9 ? V3::UnitX() : V3::UnitY();
  const V3 u = n.cross(helper).normalized(), v = n.cross(u);
  const auto& lat = volume.lattice;
  const double h = lat.voxel_m, dr = 0.5 * h, dth = 2 * M_PI / rays;
  const double r_end = std::min(a.radius_m, b.radius_m);
  // Label at a point: 255 outside the image.
  auto label_at = [&](const V3& p) -> int {
    std::int64_t idx[3];
    for (int k = 0; k < 3; ++k) {
      idx[k] = static_cast<std::int64_t>(std::floor((p[k] - lat.origin_m[std::size_t(k)]) / h));
      if (idx[k] < 0 || idx[k] >= lat.dims[std::size_t(k)]) return 255;
    }
    return volume.at(idx[0], idx[1], idx[2]);
  };
  auto in_third = [&](const V3& p) {
    for (const auto& o : others) {
      const V3 c(o.centre_m[0], o.centre_m[1], o.centre_m[2]);
      if ((p - c).squaredNorm() < o.radius_m * o.radius_m) return true;
    }
    return false;
  };
  auto solid = [](int l) { return l == int(Label::grain) || l == int(Label::cement); };
  Neck out;
  const int l0 = label_at(p0);
  if (!solid(l0) || in_third(p0)) return out;
  out.bridged = true;
  for (int k = 0; k < rays; ++k) {
    const double th = (k + 0.5) * dth;
    const V3 e = std::cos(th) * u + std::sin(th) * v;
    // Samples at the centres of annuli [i dr, (i+1) dr]: each stands for (i + ½) dr² dθ of area.
    for (int i = 0; (i + 0.5) * dr < r_end; ++i) {
      const double r = (i + 0.5) * dr;
      const V3 p = p0 + r * e;
      const int l = label_at(p);
      if (!solid(l) || in_third(p)) break;
      const double da = r * dr * dth;
      out.area_m2 += da;
      (l == int(Label::cement) ? out.cement_area_m2 : out.grain_area_m2) += da;
    }
  }
  return out;
}

}  // namespace sedrock::voxel
