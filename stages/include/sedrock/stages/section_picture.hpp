// A labelled cross-section of a label image as a PNG: the slice coloured by label (pore white,
// grain grey, cement black, clay ochre, as voxel::label_colour), a title, the axes and the slice's
// position, a scale bar and a legend of the labels the slice holds.
#pragma once
#include <cstdint>
#include <string>

#include "sedrock/voxel/images.hpp"

namespace sedrock::app {

/// @brief The zoom the stages use for sections: 3 below 200 voxels on the smaller side, 2 below
/// 400, else 1.
int section_zoom(std::int64_t smallest_side_voxels);

/// @brief Write the slice of `volume` normal to `axis` (0 x, 1 y, 2 z) at voxel `index` to
/// `path` (atomically), each voxel a `zoom` × `zoom` block, with `title` above it (shrunk to fit)
/// and the scale bar and legend below. Throws voxel::InputError for a bad axis or index and
/// voxel::IoError when it cannot write.
void write_label_section(const std::string& path, const voxel::LabelVolume& volume, int axis, std::int64_t index,
                         const std::string& title, int zoom);

/// @brief write_label_section at the middle of `axis`, zoomed by section_zoom of the two sides the
/// slice shows, titled "`what`: section <axis> = <position> mm".
void write_middle_section(const std::string& path, const voxel::LabelVolume& volume, int axis, const std::string& what);

}  // namespace sedrock::app
