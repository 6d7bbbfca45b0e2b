// Power cells from CGAL's regular triangulation (weights R²): the neighbour lists and hidden flags;
// the ray/cell intersection used for Eq. 16's l(r). The only TU of the library including CGAL.
#include "sedrock/voxel/power_cells.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb0 = CGAL::Regular_triangulation_vertex_base_3<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K, Vb0>;
using Cb = CGAL::Regular_triangulation_cell_base_3<K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Rt = CGAL::Regular_triangulation_3<K, Tds>;
using WPoint = K::Weighted_point_3;
}  // namespace

std::vector<std::uint32_t> PowerCells::neighbours(std::size_t i) const {
  std::vector<std::uint32_t> n;
  for (std::uint32_t f = offsets[i]; f < offsets[i + 1]; ++f) n.push_back(faces[f].neighbour);
  return n;
}

PowerCells compute_power_cells(const std::vector<Sphere>& spheres, const Box3& domain) {
  validate_spheres(spheres);
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(domain.lo_m[a]) || !std::isfinite(domain.hi_m[a]) || !(domain.hi_m[a] > domain.lo_m[a])) {
      throw InputError("power cells: the domain box is empty, inverted or not finite");
    }
  }
  if (spheres.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw InputError("power cells: too many spheres");
  }
  PowerCells cells;
  cells.domain = domain;
  const std::size_t n = spheres.size();
  cells.hidden.assign(n, 1);
  std::vector<std::pair<WPoint, std::uint32_t>> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Sphere& s = spheres[i];
    points.emplace_back(WPoint(K::Point_3(s.centre_m[0], s.centre_m[1], s.centre_m[2]), s.radius_m * s.radius_m),
                        static_cast<std::uint32_t>(i));
  }
  Rt rt(points.begin(), points.end());
  std::vector<std::vector<std::uint32_t>> adjacency(n);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v) {
    const std::uint32_t i = v->info();
    cells.hidden[i] = 0;
    std::vector<Rt::Vertex_handle> adj;
    rt.finite_adjacent_vertices(v, std::back_inserter(adj));
    for (const auto& w : adj) adjacency[i].push_back(w->info());
    std::sort(adjacency[i].begin(), adjacency[i].end());
  }
  cells.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cells.offsets[i + 1] = cells.offsets[i] + static_cast<std::uint32_t>(adjacency[i].size());
  }
  cells.faces.reserve(cells.offsets[n]);
  for (std::size_t i = 0; i < n; ++i) {
    const Sphere& si = spheres[i];
    for (std::uint32_t j : adjacency[i]) {
      const Sphere& sj = spheres[j];
      PowerCells::Face f;
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        f.d[a] = sj.centre_m[a] - si.centre_m[a];
        d2 += f.d[a] * f.d[a];
      }
      f.b = d2 + si.radius_m * si.radius_m - sj.radius_m * sj.radius_m;
      f.neighbour = j;
      cells.faces.push_back(f);
    }
  }
  return cells;
}

std::array<double, 2> cell_ray_interval_m(const PowerCells& cells, const std::vector<Sphere>& spheres, std::size_t i,
                                          const std::array<double, 3>& u) {
  if (cells.is_hidden(i)) return {1, -1};
  const auto& c = spheres[i].centre_m;
  double t_lo = 0, t_hi = std::numeric_limits<double>::infinity();
  // Constraint a·t ≤ b.
  auto constrain = [&](double a, double b) {
    if (a > 0) {
      t_hi = std::min(t_hi, b / a);
    } else if (a < 0) {
      t_lo = std::max(t_lo, b / a);
    } else if (b < 0) {
      t_hi = -std::numeric_limits<double>::infinity();
    }
  };
  for (std::uint32_t f = cells.offsets[i]; f < cells.offsets[i + 1]; ++f) {
    const auto& face = cells.faces[f];
    constrain(2 * (u[0] * face.d[0] + u[1] * face.d[1] + u[2] * face.d[2]), face.b);
  }
  for (int a = 0; a < 3; ++a) {
    constrain(u[a], cells.domain.hi_m[a] - c[a]);    // x_a ≤ hi
    constrain(-u[a], c[a] - cells.domain.lo_m[a]);   // x_a ≥ lo
  }
  return {t_lo, t_hi};
}

double cell_exit_distance_m(const PowerCells& cells, const std::vector<Sphere>& spheres, std::size_t i,
                            const std::array<double, 3>& u) {
  const auto t = cell_ray_interval_m(cells, spheres, i, u);
  return t[0] > t[1] ? -1 : t[1];
}

double surface_to_cell_m(const PowerCells& cells, const std::vector<Sphere>& spheres, std::size_t i,
                         const std::array<double, 3>& u) {
  const auto t = cell_ray_interval_m(cells, spheres, i, u);
  const double r = spheres[i].radius_m;
  // The surface point must itself lie in the cell, so that cement grows from the grain.
  if (t[0] > t[1] || t[0] > r) return 0;
  return std::max(0.0, t[1] - r);
}

}  // namespace sedrock::voxel
