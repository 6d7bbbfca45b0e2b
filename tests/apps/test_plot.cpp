// Unit: the PNG plotting module of apps/common (canvas pixel sets, bitmap text boxes, ticks,
// a plot written as a valid PNG of the asked size, the segment map's aspect ratio).
#include <gtest/gtest.h>

#include <algorithm>

#include <png.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "plot.hpp"
#include "plot_font.hpp"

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
  int n = ink_count(d);
  EXPECT_NEAR(n, M_PI * 25, 10);  // lattice points in a disc of radius 5 (Gauss: 81); loose, 81 pinned below
  EXPECT_EQ(n, 81);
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
  EXPECT_EQ(a, b);
  // Half covered: about 128 of 255, in fact exactly: the pixel centres of rows 4 and 5 lie 0.5 px
  // from the axis, so the coverage is 0.5 − (d − r) = 0.5 and lround(255 · 0.5) = 128. The window
  // 100..160 (coverage ≈ 0.37..0.61) is loose: it asserts "partly inked, about half" and leaves
  // room for another ramp; a hard edge (0 or 255) or a gamma-correct blend (≈ 188) fails it.
  EXPECT_GT(a[0], 100);
  EXPECT_LT(a[0], 160);
  EXPECT_TRUE(is_white(c, 10, 3));
  EXPECT_TRUE(is_white(c, 10, 6));
}

TEST(PlotText, InkStaysInsideItsBoundingBox) {
  // "Hg%" has ink on all four edges of its box: H at the top-left, g's descender at the bottom,
  // % at the right, so the box must be tight, not just containing.
  for (int scale : {1, 2, 3}) {
    for (bool vertical : {false, true}) {
      Canvas c(120, 120);
      const std::string s = "Hg%";
      c.text(60, 60, s, colours::black, scale, HAlign::Centre, VAlign::Middle, vertical);
      const int w = Canvas::text_width(s, scale), h = Canvas::text_height(scale);
      EXPECT_EQ(w, (3 * 6 - 1) * scale);
      EXPECT_EQ(h, 9 * scale);
      const int bw = vertical ? h : w, bh = vertical ? w : h;
      const int x0 = 60 - bw / 2, y0 = 60 - bh / 2;
      const auto box = ink_box(c);
      EXPECT_EQ(box[0], x0) << scale << vertical;
      EXPECT_EQ(box[1], y0) << scale << vertical;
      EXPECT_EQ(box[2], x0 + bw - 1) << scale << vertical;
      EXPECT_EQ(box[3], y0 + bh - 1) << scale << vertical;
    }
  }
}

TEST(PlotText, AnchorsAndEveryAdvertisedCharacter) {
  Canvas c(200, 40);
  c.text(199, 39, "Right", colours::black, 1, HAlign::Right, VAlign::Bottom);
  const auto b = ink_box(c);
  EXPECT_LE(b[2], 199);
  EXPECT_EQ(b[0], 200 - Canvas::text_width("Right", 1));
  const std::string chars =
      "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz.,-+=()[]%/:;_<>*'\"!?^|";
  for (char ch : chars) {
    EXPECT_TRUE(font::has_glyph(static_cast<unsigned char>(ch))) << ch;
    Canvas g(10, 12);
    g.text(0, 0, std::string(1, ch), colours::black);
    EXPECT_GT(ink_count(g), 0) << ch;
  }
  for (std::uint32_t cp : {0x03C3u, 0x03B5u, 0x00B7u, 0x2212u, 0x00B2u}) EXPECT_TRUE(font::has_glyph(cp)) << cp;
  EXPECT_EQ(font::decode_utf8("σε").size(), 2u);
  EXPECT_EQ(Canvas::text_width("σ", 1), 5);
  // Distinct glyphs for look-alike pairs (a copy-paste slip in the table would merge them).
  std::set<std::vector<int>> seen;
  for (char ch : chars) {
    const auto g = font::glyph(static_cast<unsigned char>(ch));
    EXPECT_TRUE(seen.insert(std::vector<int>(g.rows, g.rows + 9)).second) << "duplicate glyph for " << ch;
  }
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
  // The series colour appears (the data were drawn), and the corners stay white (margins).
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
      if (k == colours::grey) grey_rows.push_back(y);
      if (k == colours::orange) orange_rows.push_back(y);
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
      if (c.pixel(x, y) == colours::orange) {
        min_x = std::min(min_x, x);
        ++left_of_line;
      }
  ASSERT_GT(left_of_line, 0);
  // The label's text is wider than 100 px at this size: its leftmost pixel lies that far left of
  // the line (the line itself is one orange column near x = 0.98).
  EXPECT_LT(min_x, int(0.98 * c.width()) - 100);
}
