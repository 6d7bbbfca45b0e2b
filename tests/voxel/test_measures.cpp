// Verification of S2 (FFT vs direct count) and of box counting on exact fractals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sedrock/voxel/box_count.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "sedrock/voxel/two_point.hpp"

using namespace sedrock::voxel;

namespace {
LabelVolume random_spheres_volume() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(0, 0.6e-3), rad(0.05e-3, 0.1e-3);
  std::vector<Sphere> s;
  for (int i = 0; i < 25; ++i) s.push_back({{pos(rng), pos(rng), pos(rng)}, rad(rng)});
  return rasterize_spheres(s, make_lattice(box_from_region({0, 0.6e-3, 0, 0.5e-3, 0, 0.4e-3}), 10e-6)).to_volume();
}

bool in_carpet(std::int64_t i, std::int64_t j) {
  for (; i > 0 || j > 0; i /= 3, j /= 3)
    if (i % 3 == 1 && j % 3 == 1) return false;
  return true;
}
bool in_sponge(std::int64_t i, std::int64_t j, std::int64_t k) {
  for (; i > 0 || j > 0 || k > 0; i /= 3, j /= 3, k /= 3)
    if ((i % 3 == 1) + (j % 3 == 1) + (k % 3 == 1) >= 2) return false;
  return true;
}
}  // namespace

// Exact identity (tolerance: floating-point round-off of the FFT, 1e-9).
TEST(TwoPointVerification, S2ZeroIsPorosityAndFftMatchesDirectCount) {
  const LabelVolume v = random_spheres_volume();
  const auto s2 = two_point_correlation(v);
  ASSERT_FALSE(s2.s2.empty());
  EXPECT_NEAR(s2.s2[0], porosity(v), 1e-9);
  for (int a = 0; a < 3; ++a) {
    for (std::int64_t d : {1, 3, 7, 15}) {
      std::array<std::int64_t, 3> lag{0, 0, 0};
      lag[a] = d;
      EXPECT_NEAR(s2.along_axis[a][static_cast<std::size_t>(d)], two_point_direct(v, Label::pore, lag), 1e-9);
    }
  }
  // Radial bin 1 = every lag with round(|Δ|) = 1 (the 6 axis and 12 face-diagonal lags),
  // weighted by their pair counts.
  const auto& n = v.lattice.dims;
  double c = 0, m = 0;
  for (std::int64_t dz = -1; dz <= 1; ++dz)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        if (std::llround(std::sqrt(double(dx * dx + dy * dy + dz * dz))) != 1) continue;
        const double pairs = double(n[0] - std::abs(dx)) * double(n[1] - std::abs(dy)) * double(n[2] - std::abs(dz));
        c += pairs * two_point_direct(v, Label::pore, {dx, dy, dz});
        m += pairs;
      }
  EXPECT_NEAR(s2.s2[1], c / m, 1e-9);
  // Far apart, S2 tends to φ² (no long-range order); loose: a 60-voxel image is small.
  EXPECT_NEAR(s2.s2.back(), porosity(v) * porosity(v), 0.05);
}

// Known dimensions; tolerance ±0.05 (issue 3). Box sizes 1, 3, 9, ... (factor 3, the sets' own
// scale; range stated in each test). With power-of-two boxes these sets give 1.82 and 2.44
// (docs/voxel.md): the bias of mismatched scales, not of the counting.
TEST(BoxCountVerification, SierpinskiCarpet) {
  BinaryImage im;
  const std::int64_t n = 243;
  im.dims = {n, n, 1};
  im.occupied.resize(n * n);
  for (std::int64_t j = 0; j < n; ++j)
    for (std::int64_t i = 0; i < n; ++i) im.occupied[j * n + i] = in_carpet(i, j);
  BoxCountOptions o;
  o.factor = 3;
  o.max_box = 81;  // sizes 1..81
  const auto r = box_counting_dimension(im, o);
  EXPECT_NEAR(r.dimension, std::log(8.0) / std::log(3.0), 0.05);
}

TEST(BoxCountVerification, MengerSponge) {
  BinaryImage im;
  const std::int64_t n = 81;
  im.dims = {n, n, n};
  im.occupied.resize(n * n * n);
  for (std::int64_t k = 0; k < n; ++k)
    for (std::int64_t j = 0; j < n; ++j)
      for (std::int64_t i = 0; i < n; ++i) im.occupied[(k * n + j) * n + i] = in_sponge(i, j, k);
  BoxCountOptions o;
  o.factor = 3;
  o.max_box = 27;  // sizes 1..27
  const auto r = box_counting_dimension(im, o);
  EXPECT_NEAR(r.dimension, std::log(20.0) / std::log(3.0), 0.05);
}

TEST(BoxCountVerification, LineAndPlane) {
  BinaryImage line;
  line.dims = {128, 128, 1};
  line.occupied.assign(128 * 128, 0);
  for (int i = 0; i < 128; ++i) line.occupied[37 * 128 + i] = 1;
  // Loose: counted exactly. At offset 0 the row gives N(s) = 128/s (s = 1..32) and the plane
  // (64/s)² (s = 1..16); other offsets only add boxes, so the minimum is these and D = 1 and 2 up
  // to log round-off (a replay gives 1 + 4e-16, 2 − 7e-16). 0.02 only flags a broken count or fit.
  EXPECT_NEAR(box_counting_dimension(line).dimension, 1.0, 0.02);
  BinaryImage plane;
  plane.dims = {64, 64, 64};
  plane.occupied.assign(64 * 64 * 64, 0);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) plane.occupied[(21 * 64 + j) * 64 + i] = 1;
  EXPECT_NEAR(box_counting_dimension(plane).dimension, 2.0, 0.02);
  BinaryImage diagonal;  // a diagonal line in 2D: also 1
  diagonal.dims = {128, 128, 1};
  diagonal.occupied.assign(128 * 128, 0);
  for (int i = 0; i < 128; ++i) diagonal.occupied[i * 128 + i] = 1;
  EXPECT_NEAR(box_counting_dimension(diagonal).dimension, 1.0, 0.05);  // ±0.05 as for the fractals (issue 3)
}
