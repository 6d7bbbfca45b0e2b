// Measures of a pack that the depositional apps report: voxel porosity in a region (through
// sedrock::voxel, the paper's centre-in-solid convention), the paper's region and layer for a
// footprint, a porosity profile along the vertical, and the size curve.
#pragma once
#include <array>
#include <vector>

#include "sedrock/dem/pack.hpp"
#include "sedrock/voxel/geometry.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

using Region = std::array<double, 6>;  ///< x0,x1,y0,y1,z0,z1 (m)

/// The pack's grains as voxel spheres, with their periodic images (dem::with_periodic_images).
std::vector<voxel::Sphere> spheres_of(const dem::Pack& pack);
/// The box that clips the grains' power cells: the pack box, widened by 2 Rmax along a periodic
/// axis to hold the images' centres (the period's faces are no walls).
voxel::Box3 power_cell_domain(const dem::Pack& pack);

/// @brief Voxel porosity of `region` at voxel size `voxel_m` (fraction in [0, 1]). A periodic
/// pack's grains are seen with their images (dem::with_periodic_images). The region is rasterized
/// by tiles of at most 2^26 voxels, so that a region of any size is measured in bounded memory.
double voxel_porosity(const dem::Pack& pack, const Region& region, double voxel_m);

/// @brief Check, before any work, that `voxel_m` voxelizes `region` (at least one voxel a side, at
/// most 2^31 in all); throws dem::InputError naming `field`. An empty region is not checked.
void check_voxel_size(const Region& region, double voxel_m, const std::string& field);

/// True if every axis of the region has positive extent.
bool region_is_valid(const Region& r);

/// Porosity as JSON, or null (with a warning on stderr naming `what`) when the region is empty,
/// e.g. the golden layer of a footprint narrower than 1 mm.
Json porosity_or_null(const dem::Pack& pack, const Region& region, double voxel_m, const std::string& what);

/// @brief Porosity profile along z over the footprint of `region`, for z in [z0, z1] of the
/// pack, in bins of `bin_m`. Returns pairs (z centre, porosity).
std::vector<std::array<double, 2>> porosity_profile_z(const dem::Pack& pack, const Region& region,
                                                      double z0, double z1, double bin_m, double voxel_m);

/// The paper's fixed region x, y, z in [2.2, 2.8] mm, moved to the centre of the pack's footprint.
Region paper_region(const dem::Box& box);
/// The golden layer: z in [2.2, 2.8] mm, x and y from 0.5 mm inside the side walls; a periodic
/// axis has no wall, and the layer spans the whole period along it.
Region paper_layer(const dem::Box& box, const std::array<bool, 3>& periodic = {false, false, false});

Json region_json(const Region& r);

/// @brief A picture of the pack: the section through the middle of `region` normal to `axis`
/// (0 x, 1 y, 2 z), rasterized at `voxel_m` (grains and their periodic images), written as a PNG
/// (pore white, grain grey, with a scale bar and a legend) to `path`, atomically, titled
/// "`what`: section <axis> = <position> mm".
void write_section_png(const dem::Pack& pack, const Region& region, int axis, double voxel_m, const std::string& path,
                       const std::string& what = "grains");

/// @brief The vertical strain the grains starting in `region` (centres inside it in `before`) saw:
/// 1 - b, with b the least-squares slope of their final heights (`after`, matched by id) against
/// their initial ones. Lateral walls are fixed, so it is their slab's volumetric strain too. The
/// second value is the number of grains tracked (a strain of NaN if fewer than 10).
std::pair<double, long> tracked_vertical_strain(const dem::Pack& before, const dem::Pack& after, const Region& region);
/// d10, d50, d90 of the radii (m), for the input/output size curve report.
Json size_curve_json(const std::vector<double>& radii);

}  // namespace sedrock::app
