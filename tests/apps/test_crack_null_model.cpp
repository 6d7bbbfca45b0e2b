// Unit tier: the null model of the crack analysis (issue 19) — the same cracks at uniformly random
// places and orientations, counted with the same boxes. It keeps what it must keep, is
// reproducible from its seed, and tells geometry from count: a line of cracks (D = 1) differs from
// its null model, a random set of cracks does not.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/stages/crack_analysis.hpp"

using namespace sedrock;
using namespace sedrock::cracks;

namespace {

/// 200 cracks of length 5 mm edge to edge along the line y = 0.5 m of a 1 m square (2D).
dem::CrackRecord line_of_cracks() {
  dem::CrackRecord r;
  r.dimension = 2;
  r.has_box = true;
  r.box.lo = {0, 0, 0};
  r.box.hi = {1, 1, 0};
  for (int k = 0; k < 200; ++k) {
    dem::Crack c;
    c.id = k;
    c.axial_strain = 1e-3 * (k + 1) / 200.0;
    c.x_m = dem::Vec3(0.0025 + 0.005 * k, 0.5, 0);
    c.normal = dem::Vec3(0, 1, 0);  // the crack lies across its normal: along x
    c.length_m = 0.005;
    r.cracks.push_back(c);
  }
  return r;
}

Specimen unit_square() {
  Specimen sp;
  sp.box.lo = {0, 0, 0};
  sp.box.hi = {1, 1, 0};
  sp.dimension = 2;
  return sp;
}

double dimension_of(const dem::CrackRecord& rec, const Specimen& sp) {
  BoxOptions bo;  // from the mean crack length (5 mm) to a quarter of the square, by factors of 2
  bo.box_max_m = 0.25;
  const auto series = box_series(sp, rec, bo);
  const StateResult r = analyse_state(rec, sp, series, bo, {1.0, "all", -1}, 0, std::nullopt);
  EXPECT_TRUE(r.fit.has_value()) << r.note;
  return r.fit ? r.fit->dimension : NAN;
}

}  // namespace

TEST(CrackNullModel, KeepsTheCracksButNotTheirPlaces) {
  const auto rec = line_of_cracks();
  const auto sp = unit_square();
  const auto a = null_record(rec, sp, 1), b = null_record(rec, sp, 1), c = null_record(rec, sp, 2);
  ASSERT_EQ(a.cracks.size(), rec.cracks.size());
  double moved = 0;
  for (std::size_t k = 0; k < rec.cracks.size(); ++k) {
    EXPECT_EQ(a.cracks[k].axial_strain, rec.cracks[k].axial_strain);
    EXPECT_EQ(a.cracks[k].length_m, rec.cracks[k].length_m);
    EXPECT_EQ(a.cracks[k].mode, rec.cracks[k].mode);
    EXPECT_EQ(a.cracks[k].x_m, b.cracks[k].x_m);  // the same seed, the same cracks
    EXPECT_NE(a.cracks[k].x_m, c.cracks[k].x_m);  // another seed, others
    for (int ax = 0; ax < 2; ++ax) {
      EXPECT_GE(a.cracks[k].x_m[ax], 0.0);
      EXPECT_LT(a.cracks[k].x_m[ax], 1.0);
    }
    EXPECT_EQ(a.cracks[k].x_m.z(), 0.0);
    EXPECT_NEAR(a.cracks[k].normal.norm(), 1.0, 1e-12);
    EXPECT_EQ(a.cracks[k].normal.z(), 0.0);
    moved += std::abs(a.cracks[k].x_m.y() - 0.5);
  }
  // Uniform in y: the mean distance from the line is 1/4 (not 0, as for the line itself).
  EXPECT_NEAR(moved / rec.cracks.size(), 0.25, 0.04);
}

TEST(CrackNullModel, ALineDiffersFromItsNullModelARandomSetDoesNot) {
  const auto sp = unit_square();
  const auto line = line_of_cracks();
  const double d_line = dimension_of(line, sp);
  EXPECT_NEAR(d_line, 1.0, 0.05);  // edge-to-edge segments along a line: a line
  const double d_null = dimension_of(null_record(line, sp, 1), sp);
  // The same 200 cracks scattered: their D is set by their count and length, not by a line.
  EXPECT_GT(std::abs(d_line - d_null), 0.2) << "line " << d_line << ", null " << d_null;
  // A set that is itself random (another seed) has the null model's D.
  const auto random = null_record(line, sp, 7);
  EXPECT_NEAR(dimension_of(random, sp), dimension_of(null_record(random, sp, 1), sp), 0.1);
}
