// Unit: the pictures of sedrock::stages (plot.hpp, section_picture.hpp), drawn by cairo (canvas pixel sets, text boxes and
// the font, ticks, a plot written as a valid PNG of the asked size, titles that fit, the segment
// map's aspect ratio, the legend, colour bar and scale bar, the labelled section).
#include <gtest/gtest.h>

#include <algorithm>

#include <png.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "sedrock/stages/plot.hpp"
#include "sedrock/stages/section_picture.hpp"

using namespace sedrock::app;
namespace fs = std::filesystem;

namespace {

bool is_white(const Canvas& c, int x, int y) { return c.pixel(x, y) == colours::white; }

/// Bounding box {x0, y0, x1, y1} of the non-white pixels; x0 > x1 if there are none.
std::array<int, 4> ink_box(const Canvas& c) {
  std::array<int, 4> b{c.width(), c.height(), -1, -1};
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x)
      if (!is_white(c, x, y)) {
        b[0] = std::min(b[0], x);
        b[1] = std::min(b[1], y);
        b[2] = std::max(b[2], x);
        b[3] = std::max(b[3], y);
      }
  return b;
}

/// True if `k` is `target` blended over white with weight >= `min_alpha` (anti-aliased text and
/// lines are such blends), within 3 levels per channel.
bool tinted(Colour k, Colour target, double min_alpha = 0.5) {
  double a = -1;
  for (int ch = 0; ch < 3; ++ch)
    if (target[ch] < 200) {
      a = (255.0 - k[ch]) / (255.0 - target[ch]);
      break;
    }
  if (a < min_alpha || a > 1.02) return false;
  for (int ch = 0; ch < 3; ++ch)
    if (std::abs(k[ch] - (255.0 * (1 - a) + target[ch] * a)) > 3) return false;
  return true;
}

int ink_count(const Canvas& c) {
  int n = 0;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) n += !is_white(c, x, y);
  return n;
}

/// Read a PNG with libpng's simplified API; returns false if it is not a readable PNG.
bool read_png(const std::string& path, int& w, int& h, std::vector<std::uint8_t>& rgb) {
  png_image im{};
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path.c_str())) return false;
  im.format = PNG_FORMAT_RGB;
  rgb.resize(PNG_IMAGE_SIZE(im));
  if (!png_image_finish_read(&im, nullptr, rgb.data(), 0, nullptr)) return false;
  w = static_cast<int>(im.width);
  h = static_cast<int>(im.height);
  return true;
}

}  // namespace

TEST(PlotCanvas, HorizontalLineSetsExactlyItsPixels) {
  Canvas c(20, 5);
  c.line(0, 0, 10, 0, colours::black, 1.0);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 20; ++x) {
      const bool expected = y == 0 && x <= 10;
      EXPECT_EQ(!is_white(c, x, y), expected) << "pixel " << x << "," << y;
    }
  EXPECT_EQ(c.pixel(5, 0), colours::black);
}

TEST(PlotCanvas, ThickLineHasRoundCaps) {
  // Width 3: pixel centres within 1.5 of the segment from (10,5) to (10,15): columns 9..11 of rows
  // 5..15, plus one cap row at each end (distances 1, sqrt 2 <= 1.5); (10, 3) is 2 away.
  Canvas c(21, 21);
  c.line(10, 5, 10, 15, colours::black, 3.0);
  EXPECT_EQ(ink_count(c), 3 * 11 + 2 * 3);
  EXPECT_FALSE(is_white(c, 9, 4));
  EXPECT_TRUE(is_white(c, 10, 3));
  EXPECT_TRUE(is_white(c, 12, 10));
}

TEST(PlotCanvas, DiagonalLineIsConnectedAndThin) {
  Canvas c(40, 40);
  c.line(2, 3, 35, 20, colours::black, 1.0);  // slope 17/33 < 1: one pixel per column
  for (int x = 2; x <= 35; ++x) {
    int n = 0;
    for (int y = 0; y < 40; ++y) n += !is_white(c, x, y);
    EXPECT_GE(n, 1) << "column " << x;
    EXPECT_LE(n, 2) << "column " << x;
  }
  EXPECT_TRUE(is_white(c, 1, 3));
  EXPECT_TRUE(is_white(c, 36, 20));
}

TEST(PlotCanvas, ClipAndDiscs) {
  Canvas c(30, 30);
  c.set_clip(10, 10, 19, 19);
  c.disc(15, 15, 40, colours::red);  // covers everything, but only the clip is painted
  EXPECT_EQ(ink_count(c), 100);
  c.reset_clip();
  Canvas d(30, 30);
  d.disc(15, 15, 5, colours::black);
  // The pixel centres inside a radius-5 disc: 69 strictly inside, 12 more on the circle itself
  // ((±5, 0), (±3, ±4), …), which cairo's arc (a Bézier approximation) may take or leave. Every
  // centre within 4.5 is inked and none beyond 5.5.
  const int n = ink_count(d);
  EXPECT_GE(n, 69);
  EXPECT_LE(n, 81);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 30; ++x) {
      const double r = std::hypot(x - 15, y - 15);
      if (r < 4.5) EXPECT_FALSE(is_white(d, x, y)) << x << "," << y;
      if (r > 5.5) EXPECT_TRUE(is_white(d, x, y)) << x << "," << y;
    }
  Canvas e(30, 30);
  e.circle(15, 15, 8, colours::black, 1.0);
  EXPECT_TRUE(is_white(e, 15, 15));
  EXPECT_FALSE(is_white(e, 23, 15));
  EXPECT_FALSE(is_white(e, 15, 7));
}

TEST(PlotCanvas, AntialiasedLineBlendsEdges) {
  Canvas c(20, 10);
  c.set_antialias(true);
  c.line(0, 4.5, 19, 4.5, colours::black, 1.0);  // between two rows: both half covered
  const Colour a = c.pixel(10, 4), b = c.pixel(10, 5);
  // The two rows share the line's ink: coverages sum to one within 5% (cairo samples each pixel
  // on a grid, so the halves differ by a few levels).
  EXPECT_NEAR((255.0 - a[0]) / 255 + (255.0 - b[0]) / 255, 1.0, 0.05);
  EXPECT_NEAR(a[0], b[0], 25);
  // Half covered: the line spans y 4.0..5.0, the upper half of row 4's square [3.5, 4.5] and the
  // lower half of row 5's, so each is blended at 0.5: about 128 of 255. The window 100..160
  // (coverage ≈ 0.37..0.61) asserts "partly inked, about half"; a hard edge (0 or 255) or a
  // gamma-correct blend (≈ 188) fails it.
  for (const Colour& k : {a, b}) {
    EXPECT_GT(k[0], 100);
    EXPECT_LT(k[0], 160);
    EXPECT_TRUE(tinted(k, colours::black, 0.35));
  }
  EXPECT_TRUE(is_white(c, 10, 3));
  EXPECT_TRUE(is_white(c, 10, 6));
}

TEST(PlotText, InkStaysInsideItsBoundingBox) {
  // "Hg%" has ink near all four edges of its box (H at the top-left, g's descender at the bottom,
  // % at the right): the box holds the ink, and the ink fills most of the box's width.
  for (double scale : {1.0, 2.0, 3.0}) {
    for (bool vertical : {false, true}) {
      Canvas c(160, 160);
      const std::string s = "Hg%";
      c.text(80, 80, s, colours::black, scale, HAlign::Centre, VAlign::Middle, vertical);
      const double w = Canvas::text_width(s, scale), h = Canvas::text_height(scale);
      EXPECT_NEAR(h, scale * Canvas::text_height(1), 1e-9) << "metrics scale linearly (unhinted)";
      const double bw = vertical ? h : w, bh = vertical ? w : h;
      const double x0 = 80 - bw / 2, y0 = 80 - bh / 2;
      const auto box = ink_box(c);
      ASSERT_LE(box[0], box[2]) << "no ink at scale " << scale;
      EXPECT_GE(box[0], std::floor(x0) - 1) << scale << vertical;
      EXPECT_GE(box[1], std::floor(y0) - 1) << scale << vertical;
      EXPECT_LE(box[2], std::ceil(x0 + bw) + 1) << scale << vertical;
      EXPECT_LE(box[3], std::ceil(y0 + bh) + 1) << scale << vertical;
      const double ink_long = vertical ? box[3] - box[1] + 1 : box[2] - box[0] + 1;
      EXPECT_GT(ink_long, 0.8 * w) << scale << vertical;  // the text reads along its long side
    }
  }
}

TEST(PlotText, AnchorsAndTheCharactersThePicturesUse) {
  Canvas c(200, 40);
  c.text(199, 39, "Right", colours::black, 1, HAlign::Right, VAlign::Bottom);
  const auto b = ink_box(c);
  EXPECT_LE(b[2], 199);
  EXPECT_GE(b[0], 199 - Canvas::text_width("Right", 1) - 1);
  EXPECT_LE(b[0], 199 - 0.8 * Canvas::text_width("Right", 1));
  // Every character the apps write, Greek and symbols included, has ink (a font without a glyph
  // draws an empty box or nothing; DejaVu Sans has them all).
  for (const std::string ch : {"0", "9", "A", "z", "%", "(", "σ", "ε", "·", "−", "²", "µ", "ξ", "ζ", "κ", "φ"}) {
    Canvas g(30, 30);
    g.text(4, 4, ch, colours::black, 1.5);
    EXPECT_GT(ink_count(g), 3) << ch;
    EXPECT_GT(Canvas::text_width(ch, 1), 2) << ch;
  }
  // Wider text is wider, and two strings' widths add (no kerning between them at the join here).
  EXPECT_GT(Canvas::text_width("WWWW", 1), Canvas::text_width("iiii", 1));
  EXPECT_NEAR(Canvas::text_width("ab", 1), Canvas::text_width("a", 1) + Canvas::text_width("b", 1), 0.5);
}

TEST(PlotText, FitScaleShrinksOnlyWhatDoesNotFit) {
  const std::string t = "a title of some length";
  const double w = Canvas::text_width(t, 2);
  EXPECT_DOUBLE_EQ(Canvas::fit_scale(t, 2, w + 1), 2);
  const double s = Canvas::fit_scale(t, 2, w / 2);
  EXPECT_NEAR(Canvas::text_width(t, s), w / 2, 0.5);
  EXPECT_DOUBLE_EQ(Canvas::fit_scale(t, 2, 1), 2.0 / 3);  // never below a third
}

TEST(PlotTicks, NiceLinearAndLogTicks) {
  auto t = nice_ticks(0, 0.0071, AxisScale::Linear, 7);
  ASSERT_EQ(t.size(), 8u);
  EXPECT_DOUBLE_EQ(t.front(), 0);
  EXPECT_NEAR(t.back(), 0.007, 1e-15);  // 7 steps of 0.001: round-off only
  auto l = tick_labels(t, AxisScale::Linear);
  EXPECT_EQ(l[0], "0");
  EXPECT_EQ(l[1], "0.001");
  EXPECT_EQ(l[7], "0.007");
  t = nice_ticks(-3.2, 11, AxisScale::Linear, 6);
  EXPECT_EQ(tick_labels(t, AxisScale::Linear), (std::vector<std::string>{"-2", "0", "2", "4", "6", "8", "10"}));
  t = nice_ticks(1e-4, 0.05, AxisScale::Log10, 6);
  EXPECT_EQ(tick_labels(t, AxisScale::Log10), (std::vector<std::string>{"1e-4", "0.001", "0.01"}));
  t = nice_ticks(1.5, 30, AxisScale::Log10, 6);  // one decade only: 1-2-5 steps
  EXPECT_EQ(tick_labels(t, AxisScale::Log10), (std::vector<std::string>{"2", "5", "10", "20"}));
  t = nice_ticks(2e5, 9e5, AxisScale::Linear, 4);
  EXPECT_EQ(tick_labels(t, AxisScale::Linear), (std::vector<std::string>{"2e5", "4e5", "6e5", "8e5"}));
}

TEST(PlotChart, WritesAValidPngOfTheAskedSize) {
  Plot p(640, 480);
  p.title("log N against log 1/a").x_label("1/a (1/m)").y_label("N(a)");
  p.x_axis(AxisScale::Log10).y_axis(AxisScale::Log10);
  std::vector<double> x, y;
  for (int k = 0; k < 6; ++k) {
    x.push_back(std::pow(2.0, k) * 25);
    y.push_back(3 * std::pow(2.0, 1.2 * k));
  }
  auto& s = p.add_series("D = 1.20", x, y);
  s.marker = Marker::Disc;
  p.add_series("slope 1", x, x).colour = colours::grey;
  p.vline(200, "a = 5 mm");
  const std::string path = (fs::temp_directory_path() / "sedrock_plot_test.png").string();
  p.write(path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  ASSERT_TRUE(read_png(path, w, h, rgb));
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  const Canvas c = p.render();
  EXPECT_EQ(rgb, c.image().rgb);  // what was written is what was drawn
  // The series colour appears (the data were drawn: 2-px lines cover whole pixels), and the
  // corners stay white (margins).
  int blue = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    blue += rgb[i] == colours::palette(0)[0] && rgb[i + 1] == colours::palette(0)[1] && rgb[i + 2] == colours::palette(0)[2];
  EXPECT_GT(blue, 100);
  EXPECT_TRUE(is_white(c, 0, 0));
  EXPECT_TRUE(is_white(c, 639, 479));
  fs::remove(path);
}

TEST(PlotChart, RejectsBadInput) {
  Plot p(100, 100);
  EXPECT_THROW(p.add_series("bad", {1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(p.x_range(1, 1), std::invalid_argument);
  Plot tiny(30, 30);
  tiny.title("t").x_label("x").y_label("y");
  EXPECT_THROW(tiny.render(), std::invalid_argument);
}

TEST(PlotMap, SegmentMapKeepsAspectRatio) {
  // A 40 × 60 specimen into a 201 × 201 pixel square: 200/60 px per unit, centred horizontally.
  Canvas c(201, 201);
  const double scale = draw_segment_map(c, 0, 0, 200, 200, {0, 40, 0, 60},
                                        {{0, 30, 40, 30, colours::red}}, 1.0, colours::black);
  EXPECT_DOUBLE_EQ(scale, 200.0 / 60.0);
  const double width_px = 40 * scale;  // 133.3
  const double x0 = 100 - width_px / 2;
  // The outline's corners; the red segment at mid-height from edge to edge.
  EXPECT_FALSE(is_white(c, static_cast<int>(std::lround(x0)), 0));
  EXPECT_FALSE(is_white(c, static_cast<int>(std::lround(x0)), 200));
  EXPECT_TRUE(is_white(c, static_cast<int>(std::lround(x0)) - 3, 100));
  int red_cols = 0;
  for (int x = 0; x < 201; ++x) red_cols += c.pixel(x, 100) == colours::red;
  EXPECT_NEAR(red_cols, width_px, 3);  // the segment's end caps and the outline columns
  EXPECT_THROW(draw_segment_map(c, 0, 0, 200, 200, {0, 0, 0, 1}, {}), std::invalid_argument);
}

TEST(PlotChart, LabelsOfCloseVerticalLinesDoNotOverlap) {
  // The compression test marks its peak and the paper's 0.614% with two vertical lines; when they
  // nearly coincide the second label goes one line lower instead of over the first.
  Plot p(640, 480);
  p.x_range(0, 1).y_range(0, 1);
  p.add_series("floor", {0.0, 1.0}, {0.0, 0.0});
  p.vline(0.500, "peak", colours::grey);
  p.vline(0.505, "paper's peak 0.614%", colours::orange);
  const Canvas c = p.render();
  std::vector<int> grey_rows, orange_rows;
  for (int y = 0; y < 240; ++y)      // the upper half: labels only (the series lies at y = 0)
    for (int x = 340; x < 480; ++x) {  // right of both lines (x = 0.5 lies near the middle), left of the legend
      const Colour k = c.pixel(x, y);
      if (tinted(k, colours::grey, 0.8)) grey_rows.push_back(y);
      if (tinted(k, colours::orange, 0.8)) orange_rows.push_back(y);
    }
  ASSERT_FALSE(grey_rows.empty());
  ASSERT_FALSE(orange_rows.empty());
  EXPECT_LT(*std::max_element(grey_rows.begin(), grey_rows.end()),
            *std::min_element(orange_rows.begin(), orange_rows.end()));
}

TEST(PlotChart, LabelOfAVerticalLineNearTheRightEdgeGoesLeftOfIt) {
  // The paper's 0.614% on a curve that ends at 0.62%: drawn right of its line the label would be
  // cut by the frame; it goes to the left of the line, whole.
  Plot p(640, 480);
  p.x_range(0, 1).y_range(0, 1);
  p.add_series("floor", {0.0, 1.0}, {0.0, 0.0});
  p.vline(0.98, "paper's peak 0.614%", colours::orange);
  const Canvas c = p.render();
  int left_of_line = 0, min_x = c.width();
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < c.width(); ++x)
      if (tinted(c.pixel(x, y), colours::orange, 0.8)) {
        min_x = std::min(min_x, x);
        ++left_of_line;
      }
  ASSERT_GT(left_of_line, 0);
  // The label's text is wider than 100 px at this size: its leftmost pixel lies that far left of
  // the line (the line itself is one orange column near x = 0.98).
  EXPECT_LT(min_x, int(0.98 * c.width()) - 100);
}

TEST(PlotChart, ALongTitleIsShrunkToFitItsFrame) {
  // A title twice as wide as the canvas at the plot's text size would be cut at both sides; it is
  // drawn smaller, whole, inside the canvas.
  const std::string title(90, 'W');
  Plot p(640, 480);
  p.title(title).x_label("x").y_label("y");
  p.add_series("s", {0.0, 1.0}, {0.0, 1.0});
  ASSERT_GT(Canvas::text_width(title, 2), 2 * 640);
  const Canvas c = p.render();
  std::array<int, 4> title_ink{c.width(), c.height(), -1, -1};
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < c.width(); ++x)
      if (!is_white(c, x, y)) {
        title_ink[0] = std::min(title_ink[0], x);
        title_ink[2] = std::max(title_ink[2], x);
      }
  ASSERT_LE(title_ink[0], title_ink[2]);
  EXPECT_GT(title_ink[0], 0);
  EXPECT_LT(title_ink[2], c.width() - 1);
  EXPECT_GT(title_ink[2] - title_ink[0], c.width() / 2);  // still a title, not a dot
}

TEST(PlotFurniture, ColourBarRunsBlueToRedWithTicks) {
  Canvas c(200, 300);
  draw_colour_bar(c, 20, 40, 39, 279, 1e-6, 1e-3, AxisScale::Log10, "m/s");
  EXPECT_EQ(c.pixel(30, 279), colours::ramp(0));
  EXPECT_EQ(c.pixel(30, 40), colours::ramp(1));
  EXPECT_EQ(c.pixel(30, 160), colours::ramp((279 - 160) / 239.0));
  // Four decades' tick labels right of the bar: ink there, at the bottom and top ticks' heights.
  int right_ink = 0;
  for (int y = 270; y <= 288; ++y)
    for (int x = 48; x < 200; ++x) right_ink += !is_white(c, x, y);
  EXPECT_GT(right_ink, 10);
  EXPECT_THROW(draw_colour_bar(c, 20, 40, 39, 279, 0, 1, AxisScale::Log10, ""), std::invalid_argument);
  EXPECT_THROW(draw_colour_bar(c, 20, 40, 39, 279, 1, 1, AxisScale::Linear, ""), std::invalid_argument);
}

TEST(PlotFurniture, ScaleBarIsANiceLengthOfTheRightPixels) {
  Canvas c(400, 60);
  // 5 µm voxels zoomed 2×: 4e5 px/m; at most 150 px is 375 µm: the bar is 200 µm = 80 px.
  const double len = draw_scale_bar(c, 10, 20, 4e5, 150);
  EXPECT_DOUBLE_EQ(len, 200e-6);
  EXPECT_EQ(c.pixel(10, 20), colours::black);
  EXPECT_EQ(c.pixel(89, 20), colours::black);
  EXPECT_TRUE(is_white(c, 91, 20));
  EXPECT_DOUBLE_EQ(draw_scale_bar(c, 10, 20, 1e3, 90), 0.05);  // 1 px/mm, 90 px: 50 mm
  EXPECT_THROW(draw_scale_bar(c, 10, 20, 0, 100), std::invalid_argument);
}

TEST(PlotFurniture, LegendDrawsEachSwatchAndMeasuresWhatItDraws) {
  Canvas c(400, 60);
  const std::vector<LegendEntry> e{{"pore", colours::white}, {"cement", colours::black}, {"clay", {204, 140, 40}}};
  const auto size = draw_legend(c, 5, 5, e);
  EXPECT_EQ(size, legend_size(e));
  const auto box = ink_box(c);
  EXPECT_EQ(box[0], 5);
  EXPECT_EQ(box[1], 5);
  EXPECT_EQ(box[2], 5 + size[0]);
  EXPECT_EQ(box[3], 5 + size[1]);
  int clay = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 400; ++x) clay += c.pixel(x, y) == Colour{204, 140, 40};
  EXPECT_GT(clay, 20);
}

TEST(PlotSection, LabelledSectionHasTheSliceTheLegendAndTheScaleBar) {
  // A 40 × 1 × 30 image: grain in the left half, cement in one column, pore elsewhere, no clay.
  sedrock::voxel::LabelVolume v;
  v.lattice.voxel_m = 5e-6;
  v.lattice.dims = {40, 1, 30};
  v.labels.assign(40 * 30, 0);
  for (int k = 0; k < 30; ++k)
    for (int i = 0; i < 40; ++i) v.labels[std::size_t(k) * 40 + i] = i < 20 ? 1 : (i == 25 ? 2 : 0);
  const std::string path = (fs::temp_directory_path() / "sedrock_section_test.png").string();
  write_label_section(path, v, 1, 0, "test section", 3);
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  ASSERT_TRUE(read_png(path, w, h, rgb));
  fs::remove(path);
  EXPECT_GE(w, 40 * 3);
  EXPECT_GT(h, 30 * 3 + 40);  // the title above, the scale bar and legend below
  // The slice at zoom 3, with its top-left voxel at (16, 40): grain grey at the left, the cement
  // column black at x = 16 + 25·3 .. +2, pore white right of it.
  auto at = [&](int x, int y) {
    const std::size_t o = 3 * (std::size_t(y) * w + x);
    return Colour{rgb[o], rgb[o + 1], rgb[o + 2]};
  };
  EXPECT_EQ(at(16 + 10 * 3, 40 + 45), sedrock::voxel::label_colour(1));
  EXPECT_EQ(at(16 + 25 * 3 + 1, 40 + 45), sedrock::voxel::label_colour(2));
  EXPECT_EQ(at(16 + 30 * 3, 40 + 45), sedrock::voxel::label_colour(0));
  // The legend names only the labels present: no clay ochre anywhere.
  int clay = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) clay += at(x, y) == sedrock::voxel::label_colour(3);
  EXPECT_EQ(clay, 0);
  EXPECT_THROW(write_label_section(path, v, 1, 1, "bad index", 1), std::exception);
}
