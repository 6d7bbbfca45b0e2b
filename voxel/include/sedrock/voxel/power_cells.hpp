// Power (Laguerre) cells of a sphere pack: the polyhedron each grain is inscribed in (Eq. 16's l).
// Built from CGAL's Regular_triangulation_3 with weights R² (CGAL stays inside power_cells.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "sedrock/voxel/geometry.hpp"

namespace sedrock::voxel {

/// @brief The clipped power cells of a sphere list. Cell i = {x : |x−ci|²−Ri² ≤ |x−cj|²−Rj² ∀j}
/// ∩ domain. Its faces lie on the radical planes with its neighbours in the regular triangulation,
/// at (d² + Ri² − Rj²)/(2d) from centre i (for touching spheres: the contact point). A sphere whose
/// weighted point CGAL reports hidden has an empty cell (hidden[i] = 1): it keeps its volume but owns
/// no pore and grows no cement.
struct PowerCells {
  /// One face constraint of cell i, in ray form: along x = ci + t·u, the cell needs 2t(u·d) ≤ b,
  /// d = cj − ci (m), b = |d|² + Ri² − Rj² (m²).
  struct Face {
    std::array<double, 3> d{0, 0, 0};
    double b = 0;
    std::uint32_t neighbour = 0;
  };
  Box3 domain;                           ///< the clipping box (m)
  std::vector<std::uint8_t> hidden;      ///< per sphere: 1 if its cell is empty
  std::vector<std::uint32_t> offsets;    ///< faces of cell i are faces[offsets[i] .. offsets[i+1])
  std::vector<Face> faces;

  std::size_t size() const { return hidden.size(); }
  bool is_hidden(std::size_t i) const { return hidden[i] != 0; }
  /// Indices of the power neighbours of sphere i.
  std::vector<std::uint32_t> neighbours(std::size_t i) const;
};

/// @brief Power cells of `spheres` clipped by `domain` (the pack's box). Throws InputError on bad
/// spheres or an empty domain. Duplicate centres of equal radius: one of them is hidden.
PowerCells compute_power_cells(const std::vector<Sphere>& spheres, const Box3& domain);

/// @brief Distance (m) from centre of sphere i along the unit vector `u` to where the ray leaves
/// its clipped cell; a negative value if the ray does not meet the cell (or the cell is empty).
/// If the centre lies outside its own cell (only for very deep overlaps of unequal spheres) the
/// exit point of the part of the ray inside the cell is returned.
double cell_exit_distance_m(const PowerCells& cells, const std::vector<Sphere>& spheres, std::size_t i,
                            const std::array<double, 3>& u);

/// @brief The interval [t_in, t_out] (m) of the ray x = ci + t·u, t ≥ 0, inside cell i; t_in > t_out
/// when the ray misses the cell (always for a hidden sphere).
std::array<double, 2> cell_ray_interval_m(const PowerCells& cells, const std::vector<Sphere>& spheres, std::size_t i,
                                          const std::array<double, 3>& u);

/// @brief Eq. 16's l(r): distance (m) from the surface of sphere i to its cell boundary along the
/// unit vector `u`, clamped at 0 (overlapping grains, hidden spheres). If the surface point
/// ci + Ri·u is not in the cell (a centre outside its own cell, possible only for very deep overlaps
/// of unequal spheres) l = 0: cement grows only from the grain's own surface.
double surface_to_cell_m(const PowerCells& cells, const std::vector<Sphere>& spheres, std::size_t i,
                         const std::array<double, 3>& u);

}  // namespace sedrock::voxel
