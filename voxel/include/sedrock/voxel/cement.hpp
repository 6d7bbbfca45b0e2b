// Quartz cement overgrowth, Eq. 16 of the paper, on the voxels of a label grid:
//   Δ(r) = (R̄/R0)^ξ · min(κ·l(r)^ζ, l(r)),  lengths in millimetres (κ in mm^(1−ζ)),
// a pore voxel becomes cement if it lies within Δ(r) of the surface of the grain whose power cell
// holds it (r: the direction from that grain's centre to the voxel centre).
#pragma once
#include <memory>
#include <vector>

#include "sedrock/voxel/geometry.hpp"
#include "sedrock/voxel/label_grid.hpp"
#include "sedrock/voxel/power_cells.hpp"

namespace sedrock::voxel {

/// @brief Eq. 16's parameters. ξ and ζ any finite value; κ ≥ 0 in mm^(1−ζ).
struct CementParams {
  double xi = 1.0;
  double zeta = 1.0;
  double kappa = 0.435;
};

/// @brief Eq. 16 in millimetres: the increment Δ (mm) for a grain of radius `radius_mm`, the pack's
/// mean radius `mean_radius_mm` and the surface-to-cell distance `l_mm` ≥ 0. Δ = 0 where l = 0
/// (also for ζ < 0, where κ·l^ζ → ∞ and the cap l wins).
double cement_increment_mm(double radius_mm, double mean_radius_mm, double l_mm, const CementParams& p);

/// @brief Check ξ, ζ, κ: finite, κ ≥ 0. Throws InputError naming the field.
void validate_cement_params(const CementParams& p);

/// @brief The geometry cementation needs, built once per pack and region: the spheres within a
/// margin of the region (6·Rmax, so that every grain that can own a region voxel has all its power
/// neighbours), their power cells clipped by `domain`, and a neighbour index.
class CementGeometry {
 public:
  /// @param spheres      the whole pack (m)
  /// @param domain       the clipping box of the power cells: the pack's box (m)
  /// @param region       the box of the image (m)
  /// @param mean_radius_m R̄ of Eq. 16, the mean radius of the whole pack (m), > 0
  CementGeometry(const std::vector<Sphere>& spheres, const Box3& domain, const Box3& region, double mean_radius_m);
  ~CementGeometry();
  CementGeometry(CementGeometry&&) noexcept;

  const std::vector<Sphere>& spheres() const;
  const PowerCells& cells() const;
  double mean_radius_m() const;
  std::size_t hidden_count() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Result of a cementation.
struct CementStats {
  std::int64_t cement_voxels = 0;  ///< voxels turned from pore to cement
  double porosity_before = 0;      ///< in [0, 1]
  double porosity_after = 0;       ///< in [0, 1]
  double kappa = 0;                ///< κ used (mm^(1−ζ))
};

/// @brief Turn pore voxels (label 0) of `grid` into cement (label 2) by Eq. 16. Other labels are
/// left alone. Parallel over blocks. Throws InputError on bad parameters.
CementStats apply_cement(LabelGrid& grid, const CementGeometry& geometry, const CementParams& params);

/// @brief The critical κ of every pore voxel of `grid` that a finite κ turns to cement (see
/// solve_kappa_for_porosity), in no particular order: what the κ solve selects from, one tile at a
/// time for an image larger than memory (voxel/tiles.hpp, KthSmallest).
std::vector<double> critical_kappas(const LabelGrid& grid, const CementGeometry& geometry, const CementParams& params);

/// @brief The rank k of the critical κ that brings a porosity `phi0` of `voxels` voxels to `target`
/// (k = ⌈(φ0 − target)·N⌉; k ≤ 0: κ = 0 already does). Throws InputError if the target is not a
/// fraction or above φ0.
std::int64_t kappa_rank_for_porosity(double phi0, std::int64_t voxels, double target);
/// @brief Throws InputError (the lowest porosity the model reaches) if `rank` exceeds the number of
/// voxels that any finite κ cements, `candidates`.
void check_kappa_rank(std::int64_t rank, std::int64_t candidates, double phi0, std::int64_t voxels, const CementParams& p,
                      double target);

/// @brief κ (mm^(1−ζ)) that brings the porosity of `grid` to `target_porosity` ∈ [0, 1] for the
/// given ξ and ζ (params.kappa is ignored). For each pore voxel the model gives a critical κ above
/// which it turns to cement (κc = gap / ((R̄/R)^ξ·l^ζ) if gap ≤ (R̄/R)^ξ·l, else never); porosity is
/// a non-increasing step function of κ, and the smallest κ reaching the target is found exactly by
/// selecting the k-th smallest κc, k = ⌈(φ_before − target)·N⌉. Throws InputError if the target is
/// above the current porosity or below the lowest porosity the model reaches (κ → ∞).
double solve_kappa_for_porosity(const LabelGrid& grid, const CementGeometry& geometry, const CementParams& params,
                                double target_porosity);

}  // namespace sedrock::voxel
