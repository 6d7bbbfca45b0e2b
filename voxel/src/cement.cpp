// Eq. 16 cement overgrowth on voxels: owner cell by least power distance, l(r) from the owner's
// power-cell faces, and the κ solver.
#include "sedrock/voxel/cement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <tbb/enumerable_thread_specific.h>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/sphere_index.hpp"

namespace sedrock::voxel {

double cement_increment_mm(double radius_mm, double mean_radius_mm, double l_mm, const CementParams& p) {
  if (!(l_mm > 0)) return 0;
  const double size_factor = std::pow(mean_radius_mm / radius_mm, p.xi);
  return size_factor * std::min(p.kappa * std::pow(l_mm, p.zeta), l_mm);
}

void validate_cement_params(const CementParams& p) {
  if (!std::isfinite(p.xi)) throw InputError("cement parameter xi must be finite");
  if (!std::isfinite(p.zeta)) throw InputError("cement parameter zeta must be finite");
  if (!std::isfinite(p.kappa) || p.kappa < 0) throw InputError("cement parameter kappa must be finite and >= 0");
}

struct CementGeometry::Impl {
  std::vector<Sphere> spheres;
  PowerCells cells;
  double mean_radius_m = 0;
  double rmax = 0;
  double search_gap = 0;  ///< Gcut: owners are exact among block candidates when the nearest gap ≤ this
  std::unique_ptr<SphereIndex> index;
};

CementGeometry::CementGeometry(const std::vector<Sphere>& spheres, const Box3& domain, const Box3& region,
                               double mean_radius_m)
    : impl_(std::make_unique<Impl>()) {
  validate_spheres(spheres);
  if (!std::isfinite(mean_radius_m) || mean_radius_m <= 0) {
    throw InputError("cement: mean grain radius must be finite and positive");
  }
  if (spheres.empty()) throw InputError("cement: no grains");
  const double rmax = max_radius_m(spheres);
  const double margin = 6 * rmax;
  for (const Sphere& s : spheres) {
    double d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double c = s.centre_m[a];
      const double e = c < region.lo_m[a] ? region.lo_m[a] - c : (c > region.hi_m[a] ? c - region.hi_m[a] : 0.0);
      d2 += e * e;
    }
    if (d2 <= margin * margin) impl_->spheres.push_back(s);
  }
  if (impl_->spheres.empty()) throw InputError("cement: no grains near the region");
  impl_->cells = compute_power_cells(impl_->spheres, domain);
  impl_->mean_radius_m = mean_radius_m;
  impl_->rmax = rmax;
  impl_->search_gap = rmax;
  impl_->index = std::make_unique<SphereIndex>(impl_->spheres, 2 * rmax);
}
CementGeometry::~CementGeometry() = default;
CementGeometry::CementGeometry(CementGeometry&&) noexcept = default;
const std::vector<Sphere>& CementGeometry::spheres() const { return impl_->spheres; }
const PowerCells& CementGeometry::cells() const { return impl_->cells; }
double CementGeometry::mean_radius_m() const { return impl_->mean_radius_m; }
std::size_t CementGeometry::hidden_count() const {
  return static_cast<std::size_t>(std::count(impl_->cells.hidden.begin(), impl_->cells.hidden.end(), 1));
}

namespace {

/// What Eq. 16 needs at one pore voxel centre: its owner's gap, l and size factor (mm).
struct VoxelCementInput {
  bool has_owner = false;
  double gap_mm = 0;          ///< distance from the owner's surface
  double l_mm = 0;            ///< owner's surface-to-cell distance along the ray through the voxel
  double radius_mm = 0;       ///< owner's radius
  std::size_t owner = 0;      ///< owner's index in CementGeometry::spheres()
};

/// (R̄/R)^ξ for every sphere, computed once.
std::vector<double> size_factors(const CementGeometry::Impl& g, double xi) {
  std::vector<double> f(g.spheres.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = std::pow(g.mean_radius_m / g.spheres[i].radius_m, xi);
  return f;
}

/// l^ζ with exact fast paths for the paper's ζ ∈ {1, 0, −1}.
inline double power_of(double l, double zeta) {
  if (zeta == 1.0) return l;
  if (zeta == 0.0) return 1.0;
  if (zeta == -1.0) return 1.0 / l;
  return std::pow(l, zeta);
}

/// Owner = least power distance among non-hidden candidates. Exact when the owner's gap is ≤ Gcut:
/// the true nearest-surface gap is then ≤ Gcut too, and the true owner's centre lies within
/// Rmax + gap of p, inside the block's candidate ball. Otherwise the search is widened to
/// Rmax + gap around p itself (the owner's gap bounds the nearest gap from above).
VoxelCementInput evaluate_voxel(const CementGeometry::Impl& g, const std::array<double, 3>& p,
                                const std::vector<std::uint32_t>& candidates, std::vector<std::uint32_t>& scratch) {
  const std::vector<std::uint32_t>* cand = &candidates;
  for (int pass = 0; pass < 2; ++pass) {
    double best_power = std::numeric_limits<double>::infinity();
    double best_d2 = 0;
    std::int64_t owner = -1;
    for (std::uint32_t s : *cand) {
      if (g.cells.is_hidden(s)) continue;
      const Sphere& sp = g.spheres[s];
      const double dx = p[0] - sp.centre_m[0], dy = p[1] - sp.centre_m[1], dz = p[2] - sp.centre_m[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      const double power = d2 - sp.radius_m * sp.radius_m;
      if (power < best_power) {
        best_power = power;
        best_d2 = d2;
        owner = s;
      }
    }
    if (owner >= 0 && best_power <= 0) return {};  // inside a grain: not pore (the grid disagrees; leave it)
    const double gap = owner >= 0 ? std::sqrt(best_d2) - g.spheres[static_cast<std::size_t>(owner)].radius_m
                                  : std::numeric_limits<double>::infinity();
    if (pass == 0 && !(gap <= g.search_gap)) {
      scratch.clear();
      const double radius = std::isfinite(gap) ? g.rmax + gap
                                               : 1e3 * (g.cells.domain.extent_m(0) + g.cells.domain.extent_m(1) +
                                                        g.cells.domain.extent_m(2));
      g.index->within(p, radius, scratch);
      cand = &scratch;
      continue;
    }
    if (owner < 0) return {};
    const Sphere& o = g.spheres[static_cast<std::size_t>(owner)];
    std::array<double, 3> u{p[0] - o.centre_m[0], p[1] - o.centre_m[1], p[2] - o.centre_m[2]};
    const double dist = std::sqrt(best_d2);
    for (double& c : u) c /= dist;
    VoxelCementInput in;
    in.has_owner = true;
    in.gap_mm = (dist - o.radius_m) * 1e3;
    in.l_mm = surface_to_cell_m(g.cells, g.spheres, static_cast<std::size_t>(owner), u) * 1e3;
    in.radius_mm = o.radius_m * 1e3;
    in.owner = static_cast<std::size_t>(owner);
    return in;
  }
  return {};
}

/// Run `per_voxel(labels[li], input)` on every pore voxel of block (bx, by, bz); true if any call
/// returned true.
template <class PerVoxel>
bool cement_block(const VoxelLattice& lat, const CementGeometry::Impl& g, std::int64_t bx, std::int64_t by,
                  std::int64_t bz, std::uint8_t* labels, PerVoxel& per_voxel) {
  bool any_pore = false;
  for (int t = 0; t < kBlockVoxels; ++t) any_pore = any_pore || labels[t] == 0;
  if (!any_pore) return false;
  const double h = lat.voxel_m;
  const double half_diag = 0.5 * std::sqrt(3.0) * (kBlockDim - 1) * h;
  const std::int64_t i0 = bx * kBlockDim, j0 = by * kBlockDim, k0 = bz * kBlockDim;
  const std::array<double, 3> centre{lat.centre_m(0, i0) + 0.5 * (kBlockDim - 1) * h,
                                     lat.centre_m(1, j0) + 0.5 * (kBlockDim - 1) * h,
                                     lat.centre_m(2, k0) + 0.5 * (kBlockDim - 1) * h};
  thread_local std::vector<std::uint32_t> cand, scratch;
  cand.clear();
  g.index->within(centre, half_diag + g.rmax + g.search_gap, cand);
  bool changed = false;
  for (int z = 0; z < kBlockDim; ++z)
    for (int y = 0; y < kBlockDim; ++y)
      for (int x = 0; x < kBlockDim; ++x) {
        const std::int64_t i = i0 + x, j = j0 + y, k = k0 + z;
        if (i >= lat.dims[0] || j >= lat.dims[1] || k >= lat.dims[2]) continue;
        std::uint8_t& label = labels[block_local_index(x, y, z)];
        if (label != 0) continue;
        const std::array<double, 3> p{lat.centre_m(0, i), lat.centre_m(1, j), lat.centre_m(2, k)};
        const VoxelCementInput in = evaluate_voxel(g, p, cand, scratch);
        if (!in.has_owner) continue;
        changed = per_voxel(label, in) || changed;
      }
  return changed;
}

double pore_fraction(const LabelGrid& grid) {
  const auto c = grid.label_counts();
  return static_cast<double>(c[0]) / static_cast<double>(grid.lattice().count());
}

}  // namespace

CementStats apply_cement(LabelGrid& grid, const CementGeometry& geometry, const CementParams& params) {
  validate_cement_params(params);
  const auto& g = geometry.impl();
  CementStats stats;
  stats.kappa = params.kappa;
  const auto before = grid.label_counts();
  stats.porosity_before = static_cast<double>(before[0]) / static_cast<double>(grid.lattice().count());
  // gap ≤ f·min(κ·l^ζ, l)  ⇔  l > 0, gap ≤ f·l and gap/(f·l^ζ) ≤ κ: the second form is the one the
  // κ solver inverts, so a solved κ reproduces the solver's voxel count exactly.
  const std::vector<double> factor = size_factors(g, params.xi);
  auto per_voxel = [&](std::uint8_t& label, const VoxelCementInput& in) {
    const double f = factor[in.owner];
    if (in.l_mm > 0 && in.gap_mm <= f * in.l_mm && in.gap_mm / (f * power_of(in.l_mm, params.zeta)) <= params.kappa) {
      label = static_cast<std::uint8_t>(Label::cement);
      return true;
    }
    return false;
  };
  const VoxelLattice& lat = grid.lattice();
  grid.update_blocks([&](std::int64_t bx, std::int64_t by, std::int64_t bz, std::uint8_t* labels) {
    return cement_block(lat, g, bx, by, bz, labels, per_voxel);
  });
  const auto after = grid.label_counts();
  stats.cement_voxels = after[2] - before[2];
  stats.porosity_after = static_cast<double>(after[0]) / static_cast<double>(grid.lattice().count());
  return stats;
}

std::vector<double> critical_kappas(const LabelGrid& grid_in, const CementGeometry& geometry, const CementParams& p) {
  validate_cement_params(p);
  const auto& g = geometry.impl();
  // Every pore voxel's critical κ (read-only pass, one vector per thread, joined in thread order).
  tbb::enumerable_thread_specific<std::vector<double>> per_thread;
  const std::vector<double> factor = size_factors(g, p.xi);
  const VoxelLattice& lat = grid_in.lattice();
  grid_in.visit_blocks([&](std::int64_t bx, std::int64_t by, std::int64_t bz, const std::uint8_t* block) {
    std::uint8_t labels[kBlockVoxels];
    std::copy(block, block + kBlockVoxels, labels);
    std::vector<double>& out = per_thread.local();
    auto per_voxel = [&](std::uint8_t&, const VoxelCementInput& in) {
      const double f = factor[in.owner];
      if (!(in.l_mm > 0) || in.gap_mm > f * in.l_mm) return false;
      out.push_back(in.gap_mm / (f * power_of(in.l_mm, p.zeta)));
      return false;
    };
    cement_block(lat, g, bx, by, bz, labels, per_voxel);
  });
  std::vector<double> kc;
  for (const auto& v : per_thread) kc.insert(kc.end(), v.begin(), v.end());
  return kc;
}

std::int64_t kappa_rank_for_porosity(double phi0, std::int64_t voxels, double target) {
  if (!std::isfinite(target) || target < 0 || target > 1) {
    throw InputError("target porosity must be a fraction in [0, 1]");
  }
  const double n = static_cast<double>(voxels);
  if (target > phi0 + 0.5 / n) {
    std::ostringstream msg;
    msg << "target porosity " << target << " is unreachable: the porosity before cementation is " << phi0
        << " and cement only lowers it";
    throw InputError(msg.str());
  }
  return static_cast<std::int64_t>(std::ceil((phi0 - target) * n - 1e-9));
}

void check_kappa_rank(std::int64_t rank, std::int64_t candidates, double phi0, std::int64_t voxels, const CementParams& p,
                      double target) {
  if (rank <= static_cast<std::int64_t>(candidates)) return;
  std::ostringstream msg;
  msg << "target porosity " << target << " is unreachable for xi=" << p.xi << ", zeta=" << p.zeta
      << ": even kappa -> infinity (cement up to (Rmean/R)^xi * l in every cell) leaves porosity "
      << phi0 - static_cast<double>(candidates) / static_cast<double>(voxels);
  throw InputError(msg.str());
}

double solve_kappa_for_porosity(const LabelGrid& grid_in, const CementGeometry& geometry, const CementParams& params,
                                double target) {
  CementParams p = params;
  p.kappa = 0;
  validate_cement_params(p);
  const std::int64_t n = grid_in.lattice().count();
  const double phi0 = pore_fraction(grid_in);
  const std::int64_t need = kappa_rank_for_porosity(phi0, n, target);
  std::vector<double> kc = critical_kappas(grid_in, geometry, p);
  if (need <= 0) return 0.0;
  check_kappa_rank(need, static_cast<std::int64_t>(kc.size()), phi0, n, p, target);
  auto nth = kc.begin() + (need - 1);
  std::nth_element(kc.begin(), nth, kc.end());
  return *nth;
}

}  // namespace sedrock::voxel
