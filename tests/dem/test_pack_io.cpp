// Unit tests: pack CSV parsing — valid variants accepted, bad input rejected with named fields.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"

using namespace sedrock::dem;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_pack_csv(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PackIO, AcceptsVariants) {
  const std::string text =
      "# a comment\r\nr,extra,z,y,x\r\n# box 0 1 0 1 0 1\r\n0.1,7,0.5,0.4,0.3\r\n# mid comment\r\n0.2,8,0.6,0.6,0.6\r\n";
  const Pack p = parse_pack_csv(text, "t.csv");
  ASSERT_EQ(p.grains.size(), 2u);
  EXPECT_EQ(p.dimension, 3);
  EXPECT_TRUE(p.has_box);
  EXPECT_DOUBLE_EQ(p.grains[0].x, 0.3);
  EXPECT_DOUBLE_EQ(p.grains[0].z, 0.5);
  EXPECT_DOUBLE_EQ(p.grains[1].r, 0.2);
  EXPECT_EQ(p.grains[1].id, 1);
}

TEST(PackIO, TwoDimensionalWithoutZ) {
  const Pack p = parse_pack_csv("id,x,y,radius\n5,1,2,0.5\n6,3,3,0.5\n", "t.csv");
  EXPECT_EQ(p.dimension, 2);
  EXPECT_EQ(p.grains[1].id, 6);
  EXPECT_FALSE(p.has_box);
  EXPECT_DOUBLE_EQ(p.box.lo[0], 0.5);
}

TEST(PackIO, RejectsBadInput) {
  EXPECT_NE(error_of("x,y,z,r\n0,0,0,-1\n").find("'r'"), std::string::npos);
  EXPECT_NE(error_of("x,y,z,r\n0,0,0,0\n").find("not positive"), std::string::npos);
  EXPECT_NE(error_of("x,y,z,r\n0,0,0,nan\n").find("line 2"), std::string::npos);
  EXPECT_NE(error_of("x,y,z,r\n0,0,0,1.5abc\n").find("'r'"), std::string::npos);
  EXPECT_NE(error_of("x,y,z,r\n0,0,0,0.1\n1,1\n").find("truncated"), std::string::npos);
  EXPECT_NE(error_of("x,y,z\n0,0,0\n").find("header"), std::string::npos);
  EXPECT_NE(error_of(std::string("x,y,z,r\n\0\x01\x02", 11)).find("binary"), std::string::npos);
  EXPECT_NE(error_of("# box 0 1 0 1 0 1\nx,y,z,r\n0.5,0.5,0.5,0.5\n").find("as large as the box"),
            std::string::npos);
  EXPECT_NE(error_of("").find("no header"), std::string::npos);
  EXPECT_NE(error_of("x,y,z,r\n").find("no grains"), std::string::npos);
}

TEST(PackIO, RoundTripAndAtomicWrite) {
  Pack p;
  p.dimension = 3;
  p.has_box = true;
  p.box.hi = {1, 1, 1};
  p.grains = {{0, 0.25, 0.25, 0.25, 0.125}, {1, 0.75, 0.75, 0.7, 0.1234567890123}};
  const std::string path = ::testing::TempDir() + "/rt.csv";
  write_pack_csv(path, p, "test");
  const Pack q = read_pack_csv(path);
  ASSERT_EQ(q.grains.size(), 2u);
  EXPECT_DOUBLE_EQ(q.grains[1].r, p.grains[1].r);
  EXPECT_DOUBLE_EQ(q.box.hi[2], 1.0);
  std::ifstream tmp(path + ".tmp");
  EXPECT_FALSE(tmp.good());
}

TEST(PackIO, PeriodicAxesRoundTripAndNeedABox) {
  Pack p;
  p.dimension = 3;
  p.has_box = true;
  p.box.hi = {1, 1, 1};
  p.periodic = {true, true, false};
  p.grains = {{0, 0.02, 0.5, 0.5, 0.1}, {1, 0.5, 0.99, 0.5, 0.1}};  // both straddle a periodic face
  const std::string path = ::testing::TempDir() + "/periodic.csv";
  write_pack_csv(path, p, "test");
  const Pack q = read_pack_csv(path);
  EXPECT_TRUE(q.periodic[0]);
  EXPECT_TRUE(q.periodic[1]);
  EXPECT_FALSE(q.periodic[2]);
  // A pack without the line is not periodic.
  EXPECT_FALSE(parse_pack_csv("# box 0 1 0 1 0 1\nx,y,z,r\n0.5,0.5,0.5,0.1\n", "t.csv").periodic[0]);
  EXPECT_NE(error_of("# periodic x\nx,y,z,r\n0.5,0.5,0.5,0.1\n").find("needs a '# box'"), std::string::npos);
  EXPECT_NE(error_of("# box 0 1 0 1 0 1\n# periodic x q\nx,y,z,r\n0.5,0.5,0.5,0.1\n").find("'q'"), std::string::npos);
  EXPECT_NE(error_of("# box 0 1 0 1 0 1\n# periodic x x\nx,y,z,r\n0.5,0.5,0.5,0.1\n").find("distinct"),
            std::string::npos);
  EXPECT_NE(error_of("# box 0 1 0 1 0 1\n# periodic\nx,y,z,r\n0.5,0.5,0.5,0.1\n").find("names no axis"),
            std::string::npos);
  EXPECT_NE(error_of("# box 0 4 0 4 0 0\n# periodic z\nx,y,r\n1,1,0.5\n").find("no periodic z"), std::string::npos);
}

// Issue 21, class 7: a pack that contradicts itself is refused by the one reader every stage
// uses. A grain reaching past a wall is normal; its centre past the wall is not.
TEST(PackIO, RefusesPacksThatContradictThemselves) {
  const std::string box = "# box 0 1 0 1 0 1\n";
  EXPECT_EQ(error_of(box + "x,y,z,r\n0.5,0.5,0.95,0.1\n"), "");  // reaches past z = 1: fine
  EXPECT_EQ(error_of(box + "x,y,z,r\n0.5,0.5,1,0.1\n"), "");     // centre on the wall: fine
  EXPECT_NE(error_of(box + "x,y,z,r\n0.5,0.5,1.01,0.1\n").find("t.csv line 3: grain 0: centre z = 1.01 m lies outside"),
            std::string::npos);
  EXPECT_NE(error_of(box + "x,y,z,r\n-0.2,0.5,0.5,0.1\n").find("centre x = -0.2"), std::string::npos);
  // A periodic axis: centres in [x0, x1) (x1 itself, the image of x0, within the rounding slack).
  const std::string per = box + "# periodic x\n";
  EXPECT_EQ(error_of(per + "x,y,z,r\n0.999,0.5,0.5,0.1\n"), "");
  EXPECT_NE(error_of(per + "x,y,z,r\n1.01,0.5,0.5,0.1\n").find("a periodic axis"), std::string::npos);
  EXPECT_NE(error_of(per + "x,y,z,r\n-0.01,0.5,0.5,0.1\n").find("a periodic axis"), std::string::npos);
  EXPECT_NE(error_of(per + "x,y,z,r\n0.5,0.5,1.2,0.1\n").find("a walled axis"), std::string::npos);
  // Ids repeat.
  EXPECT_NE(error_of("id,x,y,z,r\n3,0,0,0,0.1\n4,1,1,1,0.1\n3,2,2,2,0.1\n").find("t.csv line 4: column 'id': grain id 3 repeats the id of line 2"),
            std::string::npos);
  // Without '# box' the box is the grains' bounds: nothing can lie outside it.
  EXPECT_EQ(error_of("x,y,z,r\n5,5,5,0.1\n-5,0,0,0.1\n"), "");
}

// dem::check_pack: a pack built in memory (the Python module's write_pack, the compaction's result
// before it is written) gets the checks of a pack read from a file, its errors naming the grain's
// index in place of a line.
TEST(PackIO, CheckPackGivesAPackInMemoryTheReadersChecks) {
  Pack p;
  p.has_box = true;
  p.box.hi = {1, 1, 1};
  p.grains = {{7, 0.5, 0.5, 0.5, 0.1}, {8, 0.2, 0.2, 0.2, 0.1}};
  EXPECT_NO_THROW(check_pack(p, "mem"));
  auto error_of = [](const Pack& q) {
    try {
      check_pack(q, "mem");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Pack dup = p;
  dup.grains[1].id = 7;
  EXPECT_EQ(error_of(dup), "mem: [1] column 'id': grain id 7 repeats the id of grain [0] (ids must be unique)");
  Pack out = p;
  out.grains[1].z = 1.2;
  EXPECT_NE(error_of(out).find("mem: [1] grain 8: centre z = 1.2 m lies outside the '# box'"), std::string::npos) << error_of(out);
  Pack flat = p;
  flat.dimension = 2;
  EXPECT_NE(error_of(flat).find("a 2D pack has z = 0"), std::string::npos);
  Pack inverted = p;
  inverted.box.hi[0] = -1;
  EXPECT_NE(error_of(inverted).find("'box' must be finite with x1 > x0"), std::string::npos);
  Pack periodic = p;
  periodic.has_box = false;
  periodic.periodic[0] = true;
  EXPECT_NE(error_of(periodic).find("a periodic axis needs a box"), std::string::npos);
}
