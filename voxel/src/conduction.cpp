// Formation factor by a finite-volume Laplace solve on the pore voxels (conduction.hpp).
// Sums (dot products, the current) are taken over fixed blocks of nodes and added in block order,
// so a solve gives the same bits on any number of threads.
#include "sedrock/voxel/conduction.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {

constexpr std::int64_t kBlock = 8192;
constexpr std::int32_t kNone = -1, kInlet = -2, kOutlet = -3;

struct Laplacian {
  std::int64_t n = 0;
  std::vector<std::int32_t> nb;   // 6 per node: neighbour node, or kNone / kInlet / kOutlet
  std::vector<std::int8_t> jump;  // 6 per node: +1 / −1 where the link crosses the periodic seam along the axis
  std::vector<double> diag, rhs;
};

Laplacian build_laplacian(const PoreGraph& pg, bool periodic, int nt) {
  Laplacian m;
  m.n = pg.node_count();
  const std::int64_t n = m.n;
  m.nb.assign(static_cast<std::size_t>(6 * n), kNone);
  m.jump.assign(static_cast<std::size_t>(6 * n), 0);
  m.diag.assign(static_cast<std::size_t>(n), 0.0);
  m.rhs.assign(static_cast<std::size_t>(n), 0.0);
  const auto& d = pg.dims;
  const int ax = pg.axis;
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::int64_t node = 0; node < n; ++node) {
    const auto& c = pg.coords[node];
    double diag = 0, rhs = 0;
    for (int a = 0; a < 3; ++a)
      for (int s = -1; s <= 1; s += 2) {
        const int slot = 2 * a + (s > 0);
        std::array<std::int64_t, 3> w{c[0], c[1], c[2]};
        w[a] += s;
        std::int8_t jump = 0;
        if (w[a] < 0 || w[a] >= d[a]) {
          if (a == ax && !periodic) {  // an electrode half a voxel away
            m.nb[6 * node + slot] = w[a] < 0 ? kInlet : kOutlet;
            diag += 2.0;
            if (w[a] < 0) rhs += 2.0;  // V_in = 1, V_out = 0
            continue;
          }
          if (!pg.wraps[a] || d[a] < 2) continue;
          w[a] = (w[a] + d[a]) % d[a];
          if (a == ax) jump = static_cast<std::int8_t>(s);
        }
        const std::int32_t other = pg.node_of_voxel[pg.voxel_index(w[0], w[1], w[2])];
        if (other < 0) continue;
        m.nb[6 * node + slot] = other;
        m.jump[6 * node + slot] = jump;
        diag += 1.0;
        // Potential falls by 1 per period along +axis: Φ(neighbour across +seam) = Φ_m − 1.
        rhs -= jump;
      }
    m.diag[node] = diag;
    m.rhs[node] = rhs;
  }
  return m;
}

/// y = A x over all nodes.
void apply(const Laplacian& m, const std::vector<double>& x, std::vector<double>& y, int nt) {
  const std::int64_t n = m.n;
  const std::int32_t* nb = m.nb.data();
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::int64_t i = 0; i < n; ++i) {
    double s = m.diag[i] * x[i];
    for (int l = 0; l < 6; ++l) {
      const std::int32_t j = nb[6 * i + l];
      if (j >= 0) s -= x[j];
    }
    y[i] = s;
  }
}

/// Σ a·b, in fixed blocks.
double dot(const std::vector<double>& a, const std::vector<double>& b, std::vector<double>& partial, int nt) {
  const std::int64_t n = static_cast<std::int64_t>(a.size());
  const std::int64_t nb = static_cast<std::int64_t>(partial.size());
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::int64_t blk = 0; blk < nb; ++blk) {
    double s = 0;
    const std::int64_t e = std::min(n, (blk + 1) * kBlock);
    for (std::int64_t i = blk * kBlock; i < e; ++i) s += a[i] * b[i];
    partial[blk] = s;
  }
  double s = 0;
  for (double v : partial) s += v;
  return s;
}

}  // namespace

std::int64_t conduction_memory_bytes(std::int64_t nodes, std::int64_t domain_voxels) {
  // six links and jumps, five vectors (x, r, z, p, Ap) plus diagonal and rhs, coordinates, voxel map
  return nodes * (6 * 4 + 6 + 7 * 8 + 12) + domain_voxels * (4 + 1);
}

ConductionResult solve_conduction(const LabelVolume& volume, int axis, const TransportBoundaries& b,
                                  const ConductionOptions& o) {
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance)) throw InputError("conduction.tolerance must be finite and positive");
  if (o.max_iterations < 1) throw InputError("conduction.max_iterations must be at least 1");
  ConductionResult r;
  const PoreGraph pg = build_pore_graph(volume, axis, b, 0);
  r.percolates = pg.percolates;
  if (!pg.percolates) {
    r.converged = true;
    r.formation_factor = std::numeric_limits<double>::infinity();
    r.message = std::string("no connected pore path along ") + "xyz"[axis] + ": no current, F infinite";
    return r;
  }
  const int nt = static_cast<int>(std::clamp<std::int64_t>(pg.node_count() / 16384, 1,
                                                           o.threads > 0 ? o.threads : omp_get_max_threads()));
  const Laplacian m = build_laplacian(pg, b.periodic, nt);
  const std::int64_t n = m.n;
  r.nodes = n;
  const double L = static_cast<double>(pg.sample_length);
  std::vector<double> x(static_cast<std::size_t>(n)), res(n), z(n), p(n), ap(n);
  std::vector<double> partial(static_cast<std::size_t>((n + kBlock - 1) / kBlock));
  for (std::int64_t i = 0; i < n; ++i)  // the uniform drop, a good start between electrodes
    x[i] = b.periodic ? 0.0 : 1.0 - (pg.coords[i][axis] + 0.5) / L;
  apply(m, x, ap, nt);
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::int64_t i = 0; i < n; ++i) {
    res[i] = m.rhs[i] - ap[i];
    z[i] = res[i] / m.diag[i];
    p[i] = z[i];
  }
  const double b_norm = std::sqrt(dot(m.rhs, m.rhs, partial, nt));
  double rz = dot(res, z, partial, nt);
  r.residual = std::sqrt(dot(res, res, partial, nt)) / b_norm;
  long it = 0;
  while (r.residual >= o.tolerance && it < o.max_iterations) {
    apply(m, p, ap, nt);
    const double alpha = rz / dot(p, ap, partial, nt);
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::int64_t i = 0; i < n; ++i) {
      x[i] += alpha * p[i];
      res[i] -= alpha * ap[i];
      z[i] = res[i] / m.diag[i];
    }
    ++it;
    r.residual = std::sqrt(dot(res, res, partial, nt)) / b_norm;
    if (!std::isfinite(r.residual)) break;
    const double rz_new = dot(res, z, partial, nt);
    const double beta = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::int64_t i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
    if (o.progress && it % 100 == 0 && !o.progress(it, r.residual)) break;
  }
  r.iterations = it;
  r.converged = std::isfinite(r.residual) && r.residual < o.tolerance;
  if (!r.converged)
    r.message = "conduction not converged after " + std::to_string(it) + " iterations (residual " +
                std::to_string(r.residual) + ", tolerance " + std::to_string(o.tolerance) + ")";
  // The current through the sample: into it from the inlet electrode, or across the seam.
  std::vector<double> current(static_cast<std::size_t>(n), 0.0);
  for (std::int64_t i = 0; i < n; ++i)
    for (int l = 0; l < 6; ++l) {
      const std::int32_t j = m.nb[6 * i + l];
      if (!b.periodic && j == kInlet) current[i] += 2.0 * (1.0 - x[i]);
      if (b.periodic && j >= 0 && m.jump[6 * i + l] > 0) current[i] += x[i] - x[j] + 1.0;
    }
  std::vector<double> ones(static_cast<std::size_t>(n), 1.0);
  const double I = dot(current, ones, partial, nt);
  const double area = static_cast<double>(volume.lattice.count()) / L;
  r.conductivity_ratio = I * L / area;  // ΔV = 1 over L
  r.formation_factor = r.conductivity_ratio > 0 ? 1.0 / r.conductivity_ratio : std::numeric_limits<double>::infinity();
  return r;
}

}  // namespace sedrock::voxel
