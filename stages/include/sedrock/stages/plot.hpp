// PNG pictures for the apps, drawn with cairo: a Canvas (lines, circles, rectangles, text in
// DejaVu Sans), an XY Plot (linear or log10 axes, nice ticks, series, legend, reference lines), a
// map of line segments in physical coordinates (crack maps), and the furniture every picture
// needs: a colour bar, a legend of swatches, a scale bar. Pixels are written through
// voxel::write_png (atomic), so there is one PNG writer in the project.
//
// Coordinates: pixel (i, j) is the unit square whose centre is (i, j); x to the right, y down.
// Without anti-aliasing a shape covers the pixels whose centre lies inside it; with it (cairo's
// grey anti-aliasing) edge pixels are blended by the covered fraction. Text is always
// anti-aliased, unhinted (its metrics scale linearly with its size).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sedrock/voxel/images.hpp"

namespace sedrock::app {

using Colour = std::array<std::uint8_t, 3>;

namespace colours {
inline constexpr Colour black{0, 0, 0};
inline constexpr Colour white{255, 255, 255};
inline constexpr Colour grey{128, 128, 128};
inline constexpr Colour light_grey{220, 220, 220};
inline constexpr Colour red{214, 39, 40};
inline constexpr Colour blue{31, 119, 180};
inline constexpr Colour green{44, 160, 44};
inline constexpr Colour orange{255, 127, 14};
/// The i-th colour of a ten-colour qualitative palette (wraps around).
Colour palette(std::size_t i);
/// A colour from blue (t = 0) through green to red (t = 1); t is clamped to [0, 1].
Colour ramp(double t);
}  // namespace colours

enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Bottom };

/// The text size at scale 1: the font's em in pixels. Scale 2 is twice that.
inline constexpr double kFontPixels = 10.0;

/// @brief An RGB raster drawn by cairo. Drawing outside the canvas (or outside the clip
/// rectangle) is clipped. Movable, not copyable.
class Canvas {
 public:
  Canvas(int width, int height, Colour background = colours::white);
  ~Canvas();
  Canvas(Canvas&&) noexcept;
  Canvas& operator=(Canvas&&) noexcept;
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// The pixels drawn so far, as an RGB image (a copy).
  voxel::RgbImage image() const;
  Colour pixel(int x, int y) const;

  /// Anti-aliased edges for lines, circles and discs (off by default: exact pixel sets).
  void set_antialias(bool on) { antialias_ = on; }
  bool antialias() const { return antialias_; }
  /// Restrict drawing to pixels x in [x0, x1], y in [y0, y1] (inclusive).
  void set_clip(int x0, int y0, int x1, int y1);
  void reset_clip();
  /// The clip rectangle {x0, y0, x1, y1}.
  std::array<int, 4> clip() const { return clip_; }

  /// @brief Segment of width `width` px with round caps: the pixels whose centre lies within
  /// width/2 of the segment. A 1-px line from (0,0) to (10,0) sets the 11 pixels (0..10, 0).
  void line(double x0, double y0, double x1, double y1, Colour c, double width = 1.0);
  /// Polyline through consecutive points (round joins).
  void polyline(const std::vector<std::array<double, 2>>& points, Colour c, double width = 1.0);
  /// Circle outline of radius r (px) and stroke width `width`.
  void circle(double cx, double cy, double r, Colour c, double width = 1.0);
  /// Filled disc of radius r (px).
  void disc(double cx, double cy, double r, Colour c);
  /// Rectangle outline through the pixel centres (x0, y0) and (x1, y1), stroke `width` px.
  void rect(int x0, int y0, int x1, int y1, Colour c, int width = 1);
  /// Filled rectangle: pixels x in [x0, x1], y in [y0, y1] (inclusive).
  void fill_rect(int x0, int y0, int x1, int y1, Colour c);
  /// @brief Draw `image` with its top-left pixel at (x, y), each of its pixels a `zoom` × `zoom`
  /// block (nearest neighbour, no smoothing).
  void draw_image(int x, int y, const voxel::RgbImage& image, int zoom = 1);

  /// @brief Text in DejaVu Sans at `scale` (scale 1: kFontPixels px em), anchored at (x, y) by
  /// (h, v) of its box: width text_width, from the font's ascent (Top) to its descent (Bottom).
  /// UTF-8 (σ, ε, ·, −, ², µ, ζ … are in the font). `vertical` rotates it a quarter turn
  /// counter-clockwise (reading upwards), for a y-axis label.
  void text(double x, double y, const std::string& s, Colour c, double scale = 1, HAlign h = HAlign::Left,
            VAlign v = VAlign::Top, bool vertical = false);
  /// Width (px) of the horizontal text's box: its advance.
  static double text_width(const std::string& s, double scale = 1);
  /// Height (px) of a line of text: the font's ascent plus descent.
  static double text_height(double scale = 1);
  /// @brief The largest scale, at most `scale`, at which `s` is at most `max_width` px wide
  /// (never below a third of `scale`: a title then overruns rather than vanishes).
  static double fit_scale(const std::string& s, double scale, double max_width);

  /// @brief Write the canvas as a PNG (atomically). Throws voxel::IoError.
  void write(const std::string& path) const;

 private:
  struct Cairo;  // the cairo surface and context
  std::unique_ptr<Cairo> cairo_;
  int width_ = 0, height_ = 0;
  bool antialias_ = false;
  std::array<int, 4> clip_{};
  void begin(Colour c, bool antialias) const;
};

enum class AxisScale { Linear, Log10 };

/// One entry of a legend of swatches.
struct LegendEntry {
  std::string label;
  Colour colour;
};

/// @brief A legend box at (x, y) (its top-left corner): a filled swatch and the label per entry,
/// in one row (`horizontal`) or one column. Returns its {width, height} in px.
std::array<int, 2> draw_legend(Canvas& canvas, int x, int y, const std::vector<LegendEntry>& entries,
                               double scale = 1, bool horizontal = true);
/// The {width, height} in px that draw_legend would take.
std::array<int, 2> legend_size(const std::vector<LegendEntry>& entries, double scale = 1, bool horizontal = true);

/// @brief A vertical colour bar in the pixel rectangle [x0, x1] × [y0, y1], colours::ramp from
/// `lo` (bottom) to `hi` (top) on a linear or log10 scale, with nice ticks and their values to its
/// right and `label` above it. Throws std::invalid_argument if !(lo < hi) (or lo <= 0 on log10).
void draw_colour_bar(Canvas& canvas, int x0, int y0, int x1, int y1, double lo, double hi, AxisScale scale,
                     const std::string& label, double text_scale = 1);

/// @brief A scale bar whose left end is at (x, y): the longest 1-2-5 × 10^k micrometres not over
/// `max_px` pixels at `px_per_m`, a black bar with end ticks and its length written under it.
/// Returns its length in metres. Throws std::invalid_argument if px_per_m or max_px is not positive.
double draw_scale_bar(Canvas& canvas, int x, int y, double px_per_m, double max_px, double text_scale = 1);

enum class Marker { None, Disc, Circle, Square, Triangle, Cross, Plus };

/// One data series of a Plot.
struct Series {
  std::string label;  ///< legend text; empty: not in the legend
  std::vector<double> x, y;
  Colour colour = colours::black;
  bool draw_line = true;
  double line_width = 2.0;
  Marker marker = Marker::None;
  double marker_size = 4.0;  ///< radius (px)
};

/// A horizontal or vertical reference line across the plot area.
struct ReferenceLine {
  bool vertical = true;
  double value = 0;
  Colour colour = colours::grey;
  std::string label;  ///< written beside the line, inside the plot area
};

/// @brief Nice tick positions covering [lo, hi]: multiples of 1, 2 or 5 × 10^k, about `target`
/// of them (linear); for log10 axes the decades (or 1-2-5 within them when the range is short).
std::vector<double> nice_ticks(double lo, double hi, AxisScale scale, int target = 6);
/// Label text of each tick: the shortest decimal that tells neighbouring ticks apart (e.g. 0.005,
/// 2.5, 1e-05 in exponent form for very large or small values).
std::vector<std::string> tick_labels(const std::vector<double>& ticks, AxisScale scale);

/// @brief An XY chart written as PNG: title, axis labels, linear or log10 axes with nice ticks,
/// series (lines and/or markers), reference lines and a legend in the emptiest corner.
/// Ranges come from the data (with 4% padding on linear axes) unless set; on a log axis points
/// with a value <= 0 are skipped.
class Plot {
 public:
  explicit Plot(int width = 800, int height = 600) : width_(width), height_(height) {}
  Plot& title(const std::string& t) { title_ = t; return *this; }
  Plot& x_label(const std::string& t) { x_label_ = t; return *this; }
  Plot& y_label(const std::string& t) { y_label_ = t; return *this; }
  Plot& x_axis(AxisScale s) { x_scale_ = s; return *this; }
  Plot& y_axis(AxisScale s) { y_scale_ = s; return *this; }
  Plot& x_range(double lo, double hi);
  Plot& y_range(double lo, double hi);
  /// Add a series with the next palette colour; the returned reference can be customised.
  Series& add_series(const std::string& label, std::vector<double> x, std::vector<double> y);
  Plot& vline(double x, const std::string& label = "", Colour c = colours::grey);
  Plot& hline(double y, const std::string& label = "", Colour c = colours::grey);

  /// Draw into a new canvas of the plot's size.
  Canvas render() const;
  /// @brief Render and write as PNG (atomically). Throws voxel::IoError.
  void write(const std::string& path) const;

 private:
  int width_, height_;
  std::string title_, x_label_, y_label_;
  AxisScale x_scale_ = AxisScale::Linear, y_scale_ = AxisScale::Linear;
  bool x_fixed_ = false, y_fixed_ = false;
  double x_lo_ = 0, x_hi_ = 1, y_lo_ = 0, y_hi_ = 1;
  std::vector<Series> series_;
  std::vector<ReferenceLine> refs_;
};

/// A line segment in physical coordinates (m, or any unit shared with its extent) and its colour.
struct MapSegment {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  Colour colour = colours::black;
};

/// @brief Draw `segments` mapped from the physical rectangle `extent` = {x_lo, x_hi, y_lo, y_hi}
/// into the pixel rectangle [px0, px1] × [py0, py1], aspect ratio preserved and centred, physical
/// y pointing up; the rectangle `extent` is outlined in `outline`. Segments are clipped to the
/// pixel rectangle. Returns the scale in pixels per physical unit. Throws std::invalid_argument
/// if the extent or the pixel rectangle is empty.
double draw_segment_map(Canvas& canvas, int px0, int py0, int px1, int py1, const std::array<double, 4>& extent,
                        const std::vector<MapSegment>& segments, double line_width = 1.0,
                        Colour outline = colours::black);

}  // namespace sedrock::app
