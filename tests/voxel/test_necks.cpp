// Verification of the neck measure (necks.hpp) against closed forms: the overlap disk of two
// interpenetrating spheres, π (R² − (R − δ/2)²), and a cement cylinder bridging a gap, π rc².
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/necks.hpp"
#include "sedrock/voxel/rasterize.hpp"

using namespace sedrock::voxel;

namespace {
constexpr double kR = 100e-6, kH = 2e-6;  // radius and voxel (m): the neck radius is 10-16 voxels

LabelVolume image_of(const std::vector<Sphere>& s, double rc_cement = 0) {
  const Box3 box{{-kR - 10e-6, -kR - 10e-6, -kR - 10e-6}, {3 * kR + 10e-6, kR + 10e-6, kR + 10e-6}};
  LabelGrid g = rasterize_spheres(s, make_lattice(box, kH));
  if (rc_cement > 0) {
    // A cylinder of cement of radius rc along the x axis between the two centres (pore voxels only).
    const auto& l = g.lattice();
    for (std::int64_t k = 0; k < l.dims[2]; ++k)
      for (std::int64_t j = 0; j < l.dims[1]; ++j)
        for (std::int64_t i = 0; i < l.dims[0]; ++i) {
          const double x = l.centre_m(0, i), y = l.centre_m(1, j), z = l.centre_m(2, k);
          if (x > s[0].centre_m[0] && x < s[1].centre_m[0] && y * y + z * z < rc_cement * rc_cement &&
              g.get(i, j, k) == Label::pore)
            g.set(i, j, k, Label::cement);
        }
  }
  return g.to_volume();
}
}  // namespace

TEST(NeckVerification, OverlapDiskOfInterpenetratingGrains) {
  const double delta = 10e-6;
  const std::vector<Sphere> s{{{0, 0, 0}, kR}, {{2 * kR - delta, 0, 0}, kR}};
  const Neck n = measure_neck(image_of(s), s[0], s[1], {});
  const double a2 = kR * kR - (kR - delta / 2) * (kR - delta / 2);
  EXPECT_TRUE(n.bridged);
  // The disk's rim is resolved to about half a voxel: 2·(h/2)/a = 6% of the area.
  EXPECT_NEAR(n.area_m2, M_PI * a2, 0.08 * M_PI * a2);
  EXPECT_EQ(n.cement_area_m2, 0.0);
  EXPECT_NEAR(n.grain_area_m2, n.area_m2, 1e-24);
}

TEST(NeckVerification, CementCylinderAcrossAGap) {
  const double gap = 4e-6, rc = 20e-6;
  const std::vector<Sphere> s{{{0, 0, 0}, kR}, {{2 * kR + gap, 0, 0}, kR}};
  const Neck bare = measure_neck(image_of(s), s[0], s[1], {});
  EXPECT_FALSE(bare.bridged);
  EXPECT_EQ(bare.area_m2, 0.0);
  const Neck n = measure_neck(image_of(s, rc), s[0], s[1], {});
  EXPECT_TRUE(n.bridged);
  // The cylinder's rim to half a voxel: 2·(h/2)/rc = 10% of the area.
  EXPECT_NEAR(n.area_m2, M_PI * rc * rc, 0.12 * M_PI * rc * rc);
  EXPECT_NEAR(n.cement_area_m2, n.area_m2, 1e-24);  // the plane lies in the gap: all cement
}

TEST(NeckVerification, AThirdGrainEndsTheRays) {
  const double delta = 10e-6;
  const std::vector<Sphere> s{{{0, 0, 0}, kR}, {{2 * kR - delta, 0, 0}, kR}};
  const Neck whole = measure_neck(image_of(s), s[0], s[1], {});
  // A third grain over half of the disk (its surface through the line of centres' side y > 0):
  // the rays into it end at once, about half the disk is left.
  const Sphere third{{kR - delta / 2, kR + 1e-6, 0}, kR};
  const Neck half = measure_neck(image_of(s), s[0], s[1], {third});
  EXPECT_LT(half.area_m2, 0.7 * whole.area_m2);
  EXPECT_GT(half.area_m2, 0.3 * whole.area_m2);
}

TEST(NeckUnit, BadPairsAreRefused) {
  const Sphere a{{0, 0, 0}, kR};
  const std::vector<Sphere> s{a, {{2 * kR, 0, 0}, kR}};
  const LabelVolume v = image_of(s);
  EXPECT_THROW(measure_neck(v, a, a, {}), InputError);
  EXPECT_THROW(measure_neck(v, a, Sphere{{1e-4, 0, 0}, -1}, {}), InputError);
  EXPECT_THROW(measure_neck(v, s[0], s[1], {}, 4), InputError);
}
