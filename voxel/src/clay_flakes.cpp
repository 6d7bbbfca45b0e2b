// The clay's flake process (clay.hpp, ClayModel): plates on the lattice, one seeded stream per
// grain (lining) and per 16³ cell (filling), and each voxel's first arrival.
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "sedrock/voxel/clay.hpp"
#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {

using Vec = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;
constexpr double kNever = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kLiningStream = 1, kFillingStream = 2;
constexpr std::int64_t kCell = 16;  // filling cells: voxels a side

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
/// 53 random bits as a double in the open interval (0, 1).
double open_unit(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }

std::uint64_t mix64(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
/// The stream of grain or cell `id`: independent of every other and of the order they are used in.
std::mt19937_64 stream(std::uint64_t seed, std::uint64_t kind, std::uint64_t id) {
  return std::mt19937_64(mix64(mix64(seed) ^ mix64((kind << 56) ^ id)));
}

/// A plate: centre c, axes e0 (extent [lo0, hi0]), e1 (±half1), normal n (±half_t).
struct Plate {
  Vec c, e0, e1, n;
  double lo0, hi0, half1, half_t;
};

/// A lining flake at `base` on a grain surface of outward normal `u`, with `t1` ⊥ u: normal to
/// the surface (growing into the pore) or lying on it, by p.lining_orientation.
Plate lining_plate(const Vec& base, const Vec& u, const Vec& t1, const ClayParams& p) {
  Plate plate;
  plate.c = base;
  plate.e1 = t1;
  plate.half1 = 0.5 * p.flake_width_m;
  plate.half_t = 0.5 * p.flake_thickness_m;
  if (p.lining_orientation == FlakeOrientation::normal) {
    plate.e0 = u;  // grows outward into the pore
    plate.lo0 = 0;
    plate.hi0 = p.flake_length_m;
    plate.n = cross(u, t1);
  } else {
    plate.e0 = cross(u, t1);  // lies on the surface
    plate.lo0 = -0.5 * p.flake_length_m;
    plate.hi0 = 0.5 * p.flake_length_m;
    plate.n = u;
    for (int a = 0; a < 3; ++a) plate.c[a] = base[a] + 0.5 * p.flake_thickness_m * u[a];
  }
  return plate;
}

/// Lower to `t` the time of every voxel of `box` whose centre lies in the plate and that is pore
/// in `window`. The plate's half-thickness is at least the digital plane's, |n|₁·h/2.
void cover(const Plate& p, double t, const VoxelLattice& whole, const IndexBox& box, const LabelVolume& window,
           std::vector<double>& times) {
  const double h = whole.voxel_m;
  const double half_t = std::max(p.half_t, 0.5 * h * (std::abs(p.n[0]) + std::abs(p.n[1]) + std::abs(p.n[2])));
  // The plate's bounding box: its middle ± the half extents of its three axes along each axis.
  const double mid0 = 0.5 * (p.lo0 + p.hi0), half0 = 0.5 * (p.hi0 - p.lo0);
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const double m = p.c[a] + mid0 * p.e0[a];
    const double r = std::abs(p.e0[a]) * half0 + std::abs(p.e1[a]) * p.half1 + std::abs(p.n[a]) * half_t + 1e-9 * h;
    lo[a] = std::max(box.lo[a], static_cast<std::int64_t>(std::floor((m - r - whole.origin_m[a]) / h)));
    hi[a] = std::min(box.hi[a] - 1, static_cast<std::int64_t>(std::floor((m + r - whole.origin_m[a]) / h)));
    if (lo[a] > hi[a]) return;
  }
  const IndexBox wb = index_box(window.lattice);
  auto centre = [&](int a, std::int64_t i) { return whole.origin_m[a] + (static_cast<double>(i) + 0.5) * h; };
  for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
        const Vec d{centre(0, i) - p.c[0], centre(1, j) - p.c[1], centre(2, k) - p.c[2]};
        const double s0 = dot(d, p.e0), s1 = dot(d, p.e1), st = dot(d, p.n);
        if (s0 < p.lo0 || s0 > p.hi0 || std::abs(s1) > p.half1 || std::abs(st) > half_t) continue;
        if (window.labels[wb.local(i, j, k)] != static_cast<std::uint8_t>(Label::pore)) continue;
        double& slot = times[box.local(i, j, k)];
        if (t < slot) slot = t;
      }
}

/// Distance (m) from `x` to the voxels of `box` (0 inside).
double distance_to_box_m(const Vec& x, const VoxelLattice& whole, const IndexBox& box) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double lo = whole.origin_m[a] + static_cast<double>(box.lo[a]) * whole.voxel_m;
    const double hi = whole.origin_m[a] + static_cast<double>(box.hi[a]) * whole.voxel_m;
    const double e = x[a] < lo ? lo - x[a] : (x[a] > hi ? x[a] - hi : 0.0);
    d2 += e * e;
  }
  return std::sqrt(d2);
}

void check_inside(const IndexBox& inner, const IndexBox& outer, const char* what) {
  for (int a = 0; a < 3; ++a)
    if (inner.lo[a] < outer.lo[a] || inner.hi[a] > outer.hi[a])
      throw std::logic_error(std::string("clay: the window does not hold ") + what);
}

std::int64_t round_up8(std::int64_t v) { return (v + kBlockDim - 1) / kBlockDim * kBlockDim; }

}  // namespace

ClayModel::ClayModel(const VoxelLattice& whole, const std::vector<Sphere>& spheres, const ClayParams& p)
    : whole_(whole), spheres_(&spheres), p_(p) {
  validate_clay_params(p);
  validate_spheres(spheres);
  const double n = static_cast<double>(whole.count());
  lining_target_ = std::llround(p.lining_fraction * n);
  filling_target_ = std::llround(p.filling_fraction * n);
  const double h = whole.voxel_m;
  rmax_ = max_radius_m(spheres);
  // Grains whose surface meets the image line it, at 4πR² / (length·width) flakes per unit time.
  const Box3 box = whole.covered_box();
  lining_grain_.assign(spheres.size(), 0);
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Sphere& s = spheres[i];
    double d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double c = s.centre_m[a];
      const double e = c < box.lo_m[a] ? box.lo_m[a] - c : (c > box.hi_m[a] ? c - box.hi_m[a] : 0.0);
      d2 += e * e;
    }
    if (d2 > s.radius_m * s.radius_m) continue;
    lining_grain_[i] = 1;
    lining_rate_ += 4 * kPi * s.radius_m * s.radius_m / (p.flake_length_m * p.flake_width_m);
  }
  if (lining_target_ > 0 && lining_rate_ == 0) throw InputError("clay: no grain surface in the region for pore lining");
  // Filling: one image volume of flakes per unit time.
  filling_rate_ = n * h * h * h / (p.flake_length_m * p.flake_width_m * p.flake_thickness_m);
  const double half_t = std::max(0.5 * p.flake_thickness_m, 0.5 * h * std::sqrt(3.0));
  const double lining_plate = p.lining_orientation == FlakeOrientation::normal
                                  ? p.flake_length_m + 0.5 * p.flake_width_m + half_t
                                  : 0.5 * p.flake_length_m + 0.5 * p.flake_width_m + half_t + 0.5 * p.flake_thickness_m;
  // From a surface point: the walk to the base (≤ R/2 + h/2), the plate, and a voxel of margin.
  lining_reach_m_ = 0.5 * rmax_ + 0.5 * h + lining_plate + h;
  filling_reach_m_ = (p.flakes_per_aggregate > 1 ? p.aggregate_radius_m : 0.0) + 0.5 * p.flake_length_m +
                     0.5 * p.flake_width_m + half_t;
  filling_reach_ = static_cast<std::int64_t>(std::ceil(filling_reach_m_ / h)) + 1;
  // A lining flake that covers a voxel of the lining box starts within lining_reach of it, and its
  // walk to the base reads the labels up to R/2 + h/2 further.
  const double lining_halo_m = lining_reach_m_ + 0.5 * rmax_ + 1.5 * h;
  halo_ = round_up8(filling_reach_ + static_cast<std::int64_t>(std::ceil(lining_halo_m / h)) + 1);
  if (lining_target_ > 0) index_ = std::make_shared<const SphereIndex>(spheres, 2 * rmax_);
}

double ClayModel::lining_start_time() const {
  const double h = whole_.voxel_m;
  const double per_flake = p_.flake_length_m * p_.flake_width_m * std::max(p_.flake_thickness_m, h) / (h * h * h);
  return 4.0 * static_cast<double>(lining_target_) / (lining_rate_ * per_flake);  // about half the draws find a base
}

double ClayModel::filling_start_time() const {
  const double h = whole_.voxel_m;
  const double per_flake = p_.flake_length_m * p_.flake_width_m * std::max(p_.flake_thickness_m, h) / (h * h * h);
  return 10.0 * static_cast<double>(filling_target_) / (filling_rate_ * per_flake);  // at a pore fraction of 0.2
}

std::int64_t ClayModel::lining_times(const LabelVolume& window, const IndexBox& box, double t_max,
                                     const IndexBox& anchor, std::vector<double>& times) const {
  times.assign(static_cast<std::size_t>(box.count()), kNever);
  if (lining_target_ == 0 || box.count() == 0) return 0;
  const IndexBox wb = index_box(window.lattice);
  check_inside(box, wb, "the lining's box");
  const IndexBox image = index_box(whole_);
  const double h = whole_.voxel_m;
  const double exclusion = p_.contact_exclusion_m >= 0 ? p_.contact_exclusion_m : p_.flake_length_m;
  std::vector<std::uint32_t> cand, near;
  const Box3 bm = box_lattice(whole_, box).covered_box();
  const double grow = rmax_ + lining_reach_m_;
  index_->candidates_in_box({bm.lo_m[0] - grow, bm.lo_m[1] - grow, bm.lo_m[2] - grow},
                            {bm.hi_m[0] + grow, bm.hi_m[1] + grow, bm.hi_m[2] + grow}, cand);
  std::int64_t flakes = 0;
  for (std::uint32_t g : cand) {
    if (!lining_grain_[g]) continue;
    const Sphere& s = (*spheres_)[g];
    if (distance_to_box_m(s.centre_m, whole_, box) > s.radius_m + lining_reach_m_) continue;
    const double rate = 4 * kPi * s.radius_m * s.radius_m / (p_.flake_length_m * p_.flake_width_m);
    std::mt19937_64 rng = stream(p_.seed, kLiningStream, g);
    for (double t = 0;;) {
      // Every arrival draws the same numbers, placed or not: the stream is the grain's alone.
      t += -std::log(open_unit(rng)) / rate;
      if (t > t_max) break;
      const Vec u = random_unit(rng);
      const Vec t1 = any_perpendicular(u, rng);
      const Vec q{s.centre_m[0] + s.radius_m * u[0], s.centre_m[1] + s.radius_m * u[1], s.centre_m[2] + s.radius_m * u[2]};
      if (distance_to_box_m(q, whole_, box) > lining_reach_m_) continue;
      // Not at a contact: no other grain's surface within the exclusion distance of the point.
      near.clear();
      index_->within(q, rmax_ + exclusion, near);
      bool at_contact = false;
      for (std::uint32_t j : near) {
        if (j == g) continue;
        const Sphere& o = (*spheres_)[j];
        const Vec d{q[0] - o.centre_m[0], q[1] - o.centre_m[1], q[2] - o.centre_m[2]};
        if (std::sqrt(dot(d, d)) - o.radius_m < exclusion) {
          at_contact = true;
          break;
        }
      }
      if (at_contact) continue;
      // Base: the first pore voxel outward along the normal (through cement), within R/2.
      Vec base = q;
      bool found = false;
      std::int64_t bc[3] = {0, 0, 0};
      for (double r = 0; r <= 0.5 * s.radius_m; r += 0.5 * h) {
        const Vec x{q[0] + r * u[0], q[1] + r * u[1], q[2] + r * u[2]};
        for (int a = 0; a < 3; ++a) bc[a] = static_cast<std::int64_t>(std::floor((x[a] - whole_.origin_m[a]) / h));
        if (!image.contains(bc[0], bc[1], bc[2])) break;
        if (!wb.contains(bc[0], bc[1], bc[2])) throw std::logic_error("clay: a lining flake's walk left its window");
        const std::uint8_t l = window.labels[wb.local(bc[0], bc[1], bc[2])];
        if (l == static_cast<std::uint8_t>(Label::pore)) {
          base = x;
          found = true;
          break;
        }
        if (l == static_cast<std::uint8_t>(Label::clay)) break;
      }
      if (!found) continue;
      if (anchor.contains(bc[0], bc[1], bc[2])) ++flakes;
      cover(lining_plate(base, u, t1, p_), t, whole_, box, window, times);
    }
  }
  return flakes;
}

std::int64_t ClayModel::filling_times(const LabelVolume& window, const IndexBox& box, double t_max,
                                      const IndexBox& anchor, std::vector<double>& times) const {
  times.assign(static_cast<std::size_t>(box.count()), kNever);
  if (filling_target_ == 0 || box.count() == 0) return 0;
  const IndexBox wb = index_box(window.lattice);
  const IndexBox reach = grow_within(box, filling_reach_, whole_);  // the centres that can reach the box
  check_inside(reach, wb, "the filling's centres");
  const IndexBox image = index_box(whole_);
  const double h = whole_.voxel_m;
  const int per = p_.flakes_per_aggregate;
  const double aggregate_rate_per_voxel = h * h * h / (per * p_.flake_length_m * p_.flake_width_m * p_.flake_thickness_m);
  std::int64_t cells[3], c0[3], c1[3];
  for (int a = 0; a < 3; ++a) {
    cells[a] = (whole_.dims[a] + kCell - 1) / kCell;
    c0[a] = (reach.lo[a] - image.lo[a]) / kCell;
    c1[a] = (reach.hi[a] - 1 - image.lo[a]) / kCell;
  }
  std::vector<Plate> plates(static_cast<std::size_t>(per));
  std::int64_t flakes = 0;
  for (std::int64_t cz = c0[2]; cz <= c1[2]; ++cz)
    for (std::int64_t cy = c0[1]; cy <= c1[1]; ++cy)
      for (std::int64_t cx = c0[0]; cx <= c1[0]; ++cx) {
        const std::int64_t cc[3] = {cx, cy, cz};
        std::int64_t lo[3], ext[3];
        for (int a = 0; a < 3; ++a) {
          lo[a] = image.lo[a] + cc[a] * kCell;
          ext[a] = std::min(kCell, image.hi[a] - lo[a]);
        }
        const double rate = static_cast<double>(ext[0] * ext[1] * ext[2]) * aggregate_rate_per_voxel;
        std::mt19937_64 rng = stream(p_.seed, kFillingStream, static_cast<std::uint64_t>((cz * cells[1] + cy) * cells[0] + cx));
        for (double t = 0;;) {
          t += -std::log(open_unit(rng)) / rate;
          if (t > t_max) break;
          std::int64_t v[3];
          for (int a = 0; a < 3; ++a)
            v[a] = lo[a] + std::min(ext[a] - 1, static_cast<std::int64_t>(open_unit(rng) * static_cast<double>(ext[a])));
          const Vec centre{whole_.origin_m[0] + (static_cast<double>(v[0]) + 0.5) * h,
                           whole_.origin_m[1] + (static_cast<double>(v[1]) + 0.5) * h,
                           whole_.origin_m[2] + (static_cast<double>(v[2]) + 0.5) * h};
          for (Plate& plate : plates) {
            plate.c = centre;
            if (per > 1) {
              const Vec d = random_unit(rng);
              const double r = p_.aggregate_radius_m * std::cbrt(open_unit(rng));
              for (int a = 0; a < 3; ++a) plate.c[a] += r * d[a];
            }
            plate.n = random_unit(rng);
            plate.e0 = any_perpendicular(plate.n, rng);
            plate.e1 = cross(plate.n, plate.e0);
            plate.lo0 = -0.5 * p_.flake_length_m;
            plate.hi0 = 0.5 * p_.flake_length_m;
            plate.half1 = 0.5 * p_.flake_width_m;
            plate.half_t = 0.5 * p_.flake_thickness_m;
          }
          if (!reach.contains(v[0], v[1], v[2])) continue;
          if (window.labels[wb.local(v[0], v[1], v[2])] != static_cast<std::uint8_t>(Label::pore)) continue;
          if (anchor.contains(v[0], v[1], v[2])) flakes += per;
          for (const Plate& plate : plates) cover(plate, t, whole_, box, window, times);
        }
      }
  return flakes;
}

std::int64_t ClayModel::offer_times(const LabelVolume& window, const IndexBox& box, const std::vector<double>& times,
                                    const IndexBox& part, const std::function<void(double, std::int64_t)>& offer) const {
  const IndexBox wb = index_box(window.lattice);
  std::int64_t pores = 0;
  for (std::int64_t k = part.lo[2]; k < part.hi[2]; ++k)
    for (std::int64_t j = part.lo[1]; j < part.hi[1]; ++j)
      for (std::int64_t i = part.lo[0]; i < part.hi[0]; ++i) {
        if (window.labels[wb.local(i, j, k)] != static_cast<std::uint8_t>(Label::pore)) continue;
        ++pores;
        const double t = times[box.local(i, j, k)];
        if (t != kNever) offer(t, linear_index(i, j, k));
      }
  return pores;
}

std::int64_t ClayModel::mark(LabelVolume& window, const IndexBox& box, const std::vector<double>& times,
                             const ClayCut& cut, const IndexBox& part) const {
  const IndexBox wb = index_box(window.lattice);
  std::int64_t in_part = 0;
  for (std::int64_t k = box.lo[2]; k < box.hi[2]; ++k)
    for (std::int64_t j = box.lo[1]; j < box.hi[1]; ++j)
      for (std::int64_t i = box.lo[0]; i < box.hi[0]; ++i) {
        const double t = times[box.local(i, j, k)];
        if (t == kNever || !cut.takes(t, linear_index(i, j, k))) continue;
        window.labels[wb.local(i, j, k)] = static_cast<std::uint8_t>(Label::clay);
        if (part.contains(i, j, k)) ++in_part;
      }
  return in_part;
}

}  // namespace sedrock::voxel
