// The shear-band estimator (analysis/shear_band.hpp) on synthetic crack clouds whose band is known.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "sedrock/analysis/shear_band.hpp"

using namespace sedrock::analysis;

namespace {
constexpr double kPi = 3.14159265358979323846;
const Rect kBox{0, 0.020, 0, 0.030};  // the CI specimen: 20 mm × 30 mm, load along y

struct Cloud {
  std::vector<double> x, y;
  void add(double px, double py) {
    if (px < kBox.x0 || px > kBox.x1 || py < kBox.y0 || py > kBox.y1) return;
    x.push_back(px);
    y.push_back(py);
  }
};

/// `n` points along the line through (cx, cy) at `deg` from +y towards +x, scattered ±half_width.
void add_band(Cloud& c, std::mt19937_64& rng, int n, double cx, double cy, double deg, double half_width) {
  std::uniform_real_distribution<double> along(-0.04, 0.04), across(-half_width, half_width);
  const double t = deg * kPi / 180;
  int added = 0;
  while (added < n) {
    const double s = along(rng), w = across(rng);
    const std::size_t before = c.x.size();
    c.add(cx + s * std::sin(t) + w * std::cos(t), cy + s * std::cos(t) - w * std::sin(t));
    added += int(c.x.size() - before);
  }
}

void add_uniform(Cloud& c, std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> ux(kBox.x0, kBox.x1), uy(kBox.y0, kBox.y1);
  for (int k = 0; k < n; ++k) c.add(ux(rng), uy(rng));
}
}  // namespace

TEST(ShearBand, SlabAreaInARectangle) {
  // A slab across the box normal to y: its width times the box's width.
  EXPECT_NEAR(slab_area_in_rect(kBox, 0, 1, 0.010, 0.012), 0.002 * 0.020, 1e-12);
  // A slab wider than the box holds all of it; one outside holds none.
  EXPECT_NEAR(slab_area_in_rect(kBox, 1, 0, -1, 1), 0.020 * 0.030, 1e-12);
  EXPECT_EQ(slab_area_in_rect(kBox, 1, 0, 0.05, 0.06), 0.0);
  // At 45°, the triangle cut off by a corner: n·p < c with n = (1, 1)/√2 is x + y < c√2, legs c√2.
  const double s = 1 / std::sqrt(2.0), c = 0.005;
  EXPECT_NEAR(slab_area_in_rect(kBox, s, s, -1, c), c * c, 1e-12);
}

TEST(ShearBand, OneBandInANoisyCloud) {
  std::mt19937_64 rng(7);
  Cloud c;
  add_band(c, rng, 300, 0.010, 0.015, 35, 0.0008);
  add_uniform(c, rng, 300);
  const ShearBand b = find_shear_band(c.x, c.y, kBox, 0.0023);
  EXPECT_NEAR(b.angle_from_load_deg, 35, 2);
  EXPECT_NEAR(b.direction_deg, 35, 2);
  EXPECT_GT(double(b.points_in_band), b.expected_uniform + 200);
}

TEST(ShearBand, ConjugatePairGivesItsAngle) {
  std::mt19937_64 rng(11);
  Cloud c;
  add_band(c, rng, 250, 0.010, 0.015, 30, 0.0008);
  add_band(c, rng, 200, 0.010, 0.015, 150, 0.0008);
  add_uniform(c, rng, 200);
  const ShearBand b = find_shear_band(c.x, c.y, kBox, 0.0023);
  EXPECT_NEAR(b.angle_from_load_deg, 30, 2);
  EXPECT_NEAR(b.direction_deg, 30, 2);  // the member with more points
}

TEST(ShearBand, ShortAxialChainsDoNotMaskTheBand) {
  // Columns of tensile cracks parallel to the load (5 cracks a grain diameter apart), strewn over
  // the specimen: they dominate the orientations of crack pairs a few diameters apart, not the band.
  std::mt19937_64 rng(13);
  Cloud c;
  add_band(c, rng, 200, 0.010, 0.015, 38, 0.0008);
  std::uniform_real_distribution<double> ux(kBox.x0, kBox.x1), uy(kBox.y0, kBox.y1 - 0.0025);
  for (int k = 0; k < 60; ++k) {
    const double x = ux(rng), y = uy(rng);
    for (int j = 0; j < 5; ++j) c.add(x, y + 0.00046 * j);
  }
  const ShearBand b = find_shear_band(c.x, c.y, kBox, 0.0023);
  EXPECT_NEAR(b.angle_from_load_deg, 38, 2);
}

TEST(ShearBand, BadInputIsRefused) {
  const std::vector<double> x{0.001, 0.002, 0.003}, y{0.001, 0.002, 0.003};
  EXPECT_THROW(find_shear_band(x, {0.001, 0.002}, kBox, 0.002), std::invalid_argument);
  EXPECT_THROW(find_shear_band({0.001, 0.002}, {0.001, 0.002}, kBox, 0.002), std::invalid_argument);
  EXPECT_THROW(find_shear_band(x, y, kBox, 0), std::invalid_argument);
  EXPECT_THROW(find_shear_band(x, y, kBox, NAN), std::invalid_argument);
  EXPECT_THROW(find_shear_band(x, y, kBox, 0.002, 0), std::invalid_argument);
  EXPECT_THROW(find_shear_band(x, y, Rect{0, 0, 0, 1}, 0.002), std::invalid_argument);
}
