#pragma once
/// @file shear_band.hpp
/// @brief The inclination of a shear band from the points of its cracks (paper Sec. IV, Fig. 16).
///
/// A shear band is a strip, a few grains wide and crossing the specimen, where the cracks after
/// the peak are denser than elsewhere. `find_shear_band` is a strip (Hough) transform: over every
/// orientation of a strip of width w, and every offset, it counts the points inside the strip and
/// subtracts what a uniform cloud of the same density would put there (the strip's area inside the
/// specimen's rectangle times the mean density). The strip with the largest excess is the band. A
/// conjugate pair of bands at ±θ gives θ (the stronger of the two); short chains of tensile cracks
/// parallel to the load, which dominate the orientations of nearby crack pairs, hold few points
/// per strip and do not win.

#include <vector>

namespace sedrock::analysis {

/// Axis-aligned rectangle of the specimen (m): x along the first axis, y along the load axis.
struct Rect {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

struct ShearBand {
  /// Angle between the band and the load (y) axis, degrees in [0, 90].
  double angle_from_load_deg = -1;
  /// The band's direction as an angle from +y towards +x, degrees in [0, 180): 30 and 150 are the
  /// two members of a conjugate pair at 30°.
  double direction_deg = -1;
  long points_in_band = 0;     ///< points inside the winning strip
  double expected_uniform = 0; ///< points a uniform cloud of the same density would put there
};

/// @brief The strip of width `width_m` holding the largest excess of points over a uniform cloud.
/// Orientations every `step_deg` degrees (default 1) over [0, 180); offsets every width/4. Throws
/// std::invalid_argument for x and y of different lengths, fewer than 3 points, a width or step
/// that is not positive and finite, or a rectangle without area.
ShearBand find_shear_band(const std::vector<double>& x_m, const std::vector<double>& y_m, const Rect& box,
                          double width_m, double step_deg = 1.0);

/// Area (m²) of the part of `box` where a ≤ n·p < b, for the unit normal n = (nx, ny).
double slab_area_in_rect(const Rect& box, double nx, double ny, double a, double b);

}  // namespace sedrock::analysis
