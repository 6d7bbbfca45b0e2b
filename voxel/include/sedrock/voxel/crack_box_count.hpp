// Box counting of crack sets given as geometry, not as a picture: line segments in 2D and discs in
// 3D (or their centres), with exact segment–box and disc–box tests. For each box size a, N(a) is
// the number of boxes of a grid over the specimen that the set actually meets, minimised (or
// averaged) over a set of grid offsets. Work is proportional to cracks × boxes per crack: only
// the boxes inside a crack's bounding box are tested, never the whole grid.
// (The voxel-image version is box_count.hpp; the fit of D is sedrock::analysis.)
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace sedrock::voxel {

/// A 2D line segment with endpoints a, b (m).
struct Segment2 {
  std::array<double, 2> a{0, 0}, b{0, 0};
};

/// A 3D disc: centre (m), unit normal, radius (m).
struct Disc3 {
  std::array<double, 3> centre{0, 0, 0};
  std::array<double, 3> normal{0, 0, 1};
  double radius = 0;
};

/// An axis-aligned rectangle (2D) or box (3D) [lo, hi] (m); in 2D only the first two axes count.
struct AlignedBox {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  double extent(int axis) const { return hi[axis] - lo[axis]; }
};

/// @brief True if the segment meets the closed rectangle [lo, hi] (Liang–Barsky clipping; a
/// segment that only touches an edge or a corner meets it).
bool segment_intersects_box_2(const Segment2& s, const std::array<double, 2>& lo, const std::array<double, 2>& hi);

/// @brief True if the disc meets the closed box [lo, hi]: the disc's plane cuts the box in a
/// convex polygon (the plane's crossings of the box edges, hulled in the plane) and that polygon
/// comes within `radius` of the centre. Exact up to rounding. The normal must be a unit vector.
bool disc_intersects_box_3(const Disc3& d, const std::array<double, 3>& lo, const std::array<double, 3>& hi);

/// How the counts of the shifted grids are combined.
enum class OffsetStatistic { Minimum, Mean };

/// @brief Options of the counts. For a box size a the grid is shifted by o = (i·a/m, j·a/m[, k·a/m])
/// for i, j, k < m = `offsets` (m² grids in 2D, m³ in 3D): the grid's first box starts at
/// specimen.lo − o, and the grid has ⌈(extent + o)/a⌉ boxes along each axis, so it covers the
/// specimen. Boxes are closed (a crack on a grid line meets the boxes on both sides; the minimum
/// over offsets removes this double count).
struct CrackBoxCountOptions {
  std::vector<double> box_sizes_m;  ///< the sizes a (m), each > 0
  int offsets = 4;                  ///< m >= 1 grid offsets per axis
  OffsetStatistic statistic = OffsetStatistic::Minimum;
};

/// N(a) at one box size.
struct BoxCountAt {
  double box_size_m = 0;
  double count = 0;        ///< N(a): the minimum (or mean) over the offsets
  double grid_boxes = 0;   ///< boxes of the grid that gave `count` (the mean of all grids for Mean)
  double occupied_fraction() const { return grid_boxes > 0 ? count / grid_boxes : 0; }
};

/// @brief N(a) of a set of 2D segments in the rectangle `specimen` (axes 0 and 1). Parts of a
/// segment outside the grid are not counted. Throws InputError if a segment's midpoint lies
/// outside the specimen, on a non-finite segment, an empty specimen, a size <= 0, offsets < 1,
/// or a grid of more than 2^62 boxes.
std::vector<BoxCountAt> box_count_segments_2(const std::vector<Segment2>& segments, const AlignedBox& specimen,
                                             const CrackBoxCountOptions& options);

/// @brief N(a) of a set of 3D discs in the box `specimen`. Throws InputError as
/// box_count_segments_2 (a disc's centre outside the specimen, a normal that is not a unit vector).
std::vector<BoxCountAt> box_count_discs_3(const std::vector<Disc3>& discs, const AlignedBox& specimen,
                                          const CrackBoxCountOptions& options);

/// @brief N(a) of points (crack centres): the boxes holding at least one point, a box being
/// half-open [lo, lo + a) except the last along each axis, which is closed. `dimension` 2 uses
/// axes 0 and 1 only. Throws InputError if a point lies outside the specimen.
std::vector<BoxCountAt> box_count_points(const std::vector<std::array<double, 3>>& points, const AlignedBox& specimen,
                                         int dimension, const CrackBoxCountOptions& options);

/// @brief The geometric series a_max, a_max/f, a_max/f², … down to the last size >= a_min
/// (relative slack 1e-9). Throws InputError unless 0 < a_min <= a_max and f > 1.
std::vector<double> geometric_box_sizes(double a_max, double a_min, double factor);

}  // namespace sedrock::voxel
