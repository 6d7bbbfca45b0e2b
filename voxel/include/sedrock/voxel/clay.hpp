// Authigenic clay (Sec. III.C, Fig. 12): pore-lining flakes on grain surfaces (none at grain
// contacts), oriented normal or parallel to the surface, and pore-filling flakes or aggregates with
// no alignment. Clay only replaces pore voxels; amounts are fractions of the bulk volume; seeded.
// The flakes arrive in time (ClayModel), so a tile computes the whole image's clay.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "sedrock/voxel/geometry.hpp"
#include "sedrock/voxel/label_grid.hpp"
#include "sedrock/voxel/sphere_index.hpp"
#include "sedrock/voxel/tiles.hpp"

namespace sedrock::voxel {

enum class FlakeOrientation { normal, parallel };

/// @brief Clay model. A flake is a thin rectangular plate length × width × thickness (m); on a
/// lattice it is the set of voxel centres within the plate, its half-thickness at least the
/// standard digital plane's (|n|₁·h/2) so that no flake has holes.
/// Largest aggregate (book) of flakes: a kaolinite book holds tens to hundreds of plates, and an
/// aggregate's cost grows with its flakes, all rasterized within its small sphere.
inline constexpr int kMaxFlakesPerAggregate = 1000;

struct ClayParams {
  double lining_fraction = 0;    ///< pore-lining clay, fraction of the bulk volume in [0, 1]
  double filling_fraction = 0;   ///< pore-filling clay, fraction of the bulk volume in [0, 1]
  double flake_length_m = 20e-6;
  double flake_width_m = 10e-6;
  double flake_thickness_m = 2e-6;
  FlakeOrientation lining_orientation = FlakeOrientation::normal;
  int flakes_per_aggregate = 1;      ///< filling: 1 = single flakes; more = aggregates (books), at most kMaxFlakesPerAggregate
  double aggregate_radius_m = 15e-6; ///< filling: flake centres drawn within this radius
  double contact_exclusion_m = -1;   ///< no lining where another grain's surface is this close; <0: flake length
  std::uint64_t seed = 1;
};

struct ClayStats {
  std::int64_t lining_voxels = 0;
  std::int64_t filling_voxels = 0;
  std::int64_t flakes = 0;  ///< flakes that arrived by the cut (each counted once, where its base or centre lies)
};

/// @brief Check the parameters (finite, fractions in [0, 1], positive sizes). Throws InputError.
void validate_clay_params(const ClayParams& p);

/// @brief Add clay (label 3) to the pore voxels of `grid`: first lining, then filling, each until
/// exactly round(fraction·N) voxels are clay (N: the grid's voxels), by the flake process of
/// ClayModel. Throws InputError if the pore space cannot hold the amount or the sites run out.
ClayStats apply_clay(LabelGrid& grid, const std::vector<Sphere>& spheres, const ClayParams& params);

/// The voxels of one clay kind: those whose (time, whole-image index) is at most (time, index).
struct ClayCut {
  double time = -1;
  std::int64_t index = -1;
  bool takes(double t, std::int64_t i) const { return t < time || (t == time && i <= index); }
};

/// @brief The clay as a process in time, so that any part of the image can be computed alone
/// (issue 22: images larger than memory, by tiles).
///
/// Flakes arrive at random times. Lining flakes: each grain whose surface meets the image draws its
/// own arrivals (a Poisson process, 4πR²/(length·width) flakes per unit time, from its own seeded
/// stream); each arrival is a surface point, uniform on the sphere, and a flake there unless
/// another grain's surface lies within contact_exclusion of it. The flake's base is the first pore
/// voxel outward along the normal (through cement, within R/2). Filling: each 16³ cell of the image
/// draws aggregates (N_cell·h³/(flakes·flake volume) per unit time) at uniform voxels of the cell;
/// one counts where that voxel is pore once the lining is in. A voxel's time is the arrival of the
/// first flake that covers it while it is pore. The lining is the `lining_target` pore voxels of
/// earliest (time, index); then the filling likewise among the pore voxels left. No flake sees
/// another, so a voxel's time depends only on the grains, the cement's labels within halo_voxels()
/// and the seed: a tile with that halo gives the whole image's times, to the bit.
class ClayModel {
 public:
  /// @brief The process over the image `whole` (its `first` may be non-zero); throws InputError on
  /// bad parameters or spheres, or when lining is asked and no grain surface meets the image.
  ClayModel(const VoxelLattice& whole, const std::vector<Sphere>& spheres, const ClayParams& params);

  const VoxelLattice& whole() const { return whole_; }
  std::int64_t lining_target() const { return lining_target_; }    ///< round(lining_fraction·N)
  std::int64_t filling_target() const { return filling_target_; }  ///< round(filling_fraction·N)
  /// Voxels of cement labels around a tile that its clay reads (the lining's reach, from a grain's
  /// surface point to the far end of its flake, plus the filling's): a multiple of 8.
  std::int64_t halo_voxels() const { return halo_; }
  /// Where a tile's lining must be known for its filling: `core` grown by the filling's reach.
  IndexBox lining_box(const IndexBox& core) const { return grow_within(core, filling_reach_, whole_); }

  /// @brief Lining times of the voxels of `box`, into `times` (dense over `box`, x fastest): the
  /// earliest arrival t ≤ t_max of a lining flake covering the voxel where `window` (labels of at
  /// least `box` grown by halo_voxels() − the filling's reach, within the image) is pore; +∞ for the
  /// others. Returns the flakes with t ≤ t_max whose base voxel lies in `anchor`.
  std::int64_t lining_times(const LabelVolume& window, const IndexBox& box, double t_max, const IndexBox& anchor,
                            std::vector<double>& times) const;
  /// @brief Filling times of the voxels of `box`, as lining_times, where `window` (the labels with
  /// the lining in, on at least lining_box(box)) is pore. Returns the aggregates' flakes with
  /// t ≤ t_max whose centre voxel lies in `anchor`.
  std::int64_t filling_times(const LabelVolume& window, const IndexBox& box, double t_max, const IndexBox& anchor,
                             std::vector<double>& times) const;

  /// @brief Offer (time, linear_index) of the voxels of `part` (⊆ `box`) that have a time, from
  /// `times` over `box`; returns the pore voxels of `part` in `window`.
  std::int64_t offer_times(const LabelVolume& window, const IndexBox& box, const std::vector<double>& times,
                           const IndexBox& part, const std::function<void(double, std::int64_t)>& offer) const;
  /// @brief Make clay, in `window`, of the voxels of `box` that `cut` takes; returns how many of
  /// them lie in `part`.
  std::int64_t mark(LabelVolume& window, const IndexBox& box, const std::vector<double>& times, const ClayCut& cut,
                    const IndexBox& part) const;
  /// A first guess of the time by which each kind has its amount (the search doubles it).
  double lining_start_time() const;
  double filling_start_time() const;
  /// The whole image's voxel index of (i, j, k) (x fastest from `whole().first`): the tie-break.
  std::int64_t linear_index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return ((k - whole_.first[2]) * whole_.dims[1] + (j - whole_.first[1])) * whole_.dims[0] + (i - whole_.first[0]);
  }

 private:
  VoxelLattice whole_;
  const std::vector<Sphere>* spheres_;
  ClayParams p_;
  std::int64_t lining_target_ = 0, filling_target_ = 0;
  std::vector<std::uint8_t> lining_grain_;  ///< 1 for the grains whose surface meets the image
  double rmax_ = 0, lining_rate_ = 0, filling_rate_ = 0;
  double lining_reach_m_ = 0;   ///< from a surface point to the farthest voxel its flake can cover
  double filling_reach_m_ = 0;  ///< from an aggregate's centre voxel to the farthest voxel it can cover
  std::int64_t filling_reach_ = 0, halo_ = 0;
  std::shared_ptr<const SphereIndex> index_;
};

/// One pass over the whole image for the cut: call `offer(time, linear_index)` for every voxel
/// with a time ≤ t_max (each voxel once) and return the number of voxels that may take the clay
/// (pore, and not lining for the filling).
using ClayPass = std::function<std::int64_t(double t_max, const std::function<void(double, std::int64_t)>& offer)>;

/// @brief The cut of the `target` earliest voxels, found in passes of `pass` (two, more while the
/// time must grow: it starts at `t_start` and doubles). `kind` ("lining", "filling") and `room`
/// (the voxels the clay still to come needs, of `bulk_voxels`) name the errors: InputError when the
/// pore space holds fewer than `room` voxels, or when the flakes stop adding clay (twice the time
/// adds under 1% to at least 1,000 voxels and ten such gains would not reach the amount, or the
/// time has grown 2^10-fold).
ClayCut choose_clay_cut(const char* kind, std::int64_t target, std::int64_t room, double bulk_voxels, double t_start,
                        const ClayPass& pass);

/// The labels of tile `t`'s window `box` before the clay (rasterized, cemented): a tiled run builds
/// them again for each pass; `last_pass` is true once per tile, in the pass that keeps its labels.
using ClayWindow = std::function<LabelVolume(std::int64_t t, const IndexBox& box, bool last_pass)>;

/// @brief The clay of the whole image `model.whole()`, tile by tile over `plan`: each tile's window
/// (the tile grown by model.halo_voxels()) comes from `window`; the lining's and then the filling's
/// cuts are chosen in two passes each over the tiles (more while the search time doubles); a last
/// pass hands each tile's labels with their clay to `done(t, labels)` in the plan's order.
/// `progress(pass, t)` follows each tile. The labels and the counts equal apply_clay on the whole
/// image, to the bit. Memory: one window, its times (8 bytes a voxel) and one bucket of the cut.
ClayStats apply_clay_by_tiles(const ClayModel& model, const TilePlan& plan, const ClayWindow& window,
                              const std::function<void(std::int64_t, const LabelVolume&)>& done,
                              const std::function<void(const char*, std::int64_t)>& progress);

}  // namespace sedrock::voxel
