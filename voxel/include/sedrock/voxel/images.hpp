// Image output of label volumes: multi-page uint8 TIFF (with scale for Fiji/ImageJ and tifffile),
// PNG cross-sections in the style of the paper's Figs. 10–11. (The .vdb is LabelGrid::write_vdb.)
// Every writer writes `path.tmp` and renames it, so no partial file is left under the final name.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

/// @brief Write the labels as a multi-page uint8 TIFF, one page per z slice (page k = voxels with
/// index k), x along image columns, y along rows. Scale in ImageJ's convention (what Fiji reads and
/// tifffile's imagej writer produces): XResolution = YResolution = 1/h in pixels per micron with
/// ResolutionUnit = none, and the first page's ImageDescription an ImageJ header (images, slices,
/// unit=micron, spacing = h in µm, xorigin/yorigin/zorigin in pixels), followed by
/// `sedrock_voxel_m=`, `sedrock_origin_m=x,y,z` (lower corner of voxel 0, m) and the label legend.
/// Throws IoError.
void write_tiff(const std::string& path, const LabelVolume& volume);

/// @brief Read a multi-page uint8 TIFF: the labels, the voxel size (sedrock's `sedrock_voxel_m`,
/// else ImageJ's `spacing` with `unit` micron/um/mm/nm/m, else 0 = unknown) and the origin
/// (`sedrock_origin_m`, else 0). Throws IoError naming the file and the page or field for an
/// unreadable or truncated file, pages of different sizes, a page that is not 8-bit single-channel,
/// or a description field that is not a number. Label values are not checked (check_labels).
LabelVolume read_tiff(const std::string& path);

/// @brief The lattice of a TIFF (dims, voxel size, origin) without reading its pixels: what a
/// caller checks before it allocates. Throws as read_tiff.
VoxelLattice read_tiff_lattice(const std::string& path);

/// @brief Throw IoError naming `what` and the first voxel whose label is not 0..3.
void check_labels(const LabelVolume& volume, const std::string& what);

/// @brief RGB colour of each label in pictures: pore white, grain grey, cement black, clay ochre.
std::array<std::uint8_t, 3> label_colour(std::uint8_t label);

/// @brief An 8-bit RGB picture (row-major, top row first).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3·width·height
  void set(int x, int y, const std::array<std::uint8_t, 3>& c) {
    const std::size_t o = 3 * (static_cast<std::size_t>(y) * width + x);
    rgb[o] = c[0]; rgb[o + 1] = c[1]; rgb[o + 2] = c[2];
  }
};

/// @brief The slice of `volume` normal to `axis` at index `index`, coloured by label_colour and
/// magnified `scale` times (nearest neighbour). Image rows run along the second remaining axis,
/// flipped so that it points up.
RgbImage cross_section(const LabelVolume& volume, int axis, std::int64_t index, int scale = 1);

/// @brief Write an RGB PNG. Throws IoError.
void write_png(const std::string& path, const RgbImage& image);

/// @brief Rename `tmp` to `path` (atomic on POSIX); throws IoError.
void commit_file(const std::string& tmp, const std::string& path);

}  // namespace sedrock::voxel
