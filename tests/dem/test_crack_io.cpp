// Unit: cracks.csv and stress_strain.csv reading and writing (round trips, the parsing rules,
// errors that name the file, the line and the column).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "sedrock/dem/crack_io.hpp"
#include "sedrock/dem/errors.hpp"

using namespace sedrock::dem;
namespace fs = std::filesystem;

namespace {

const char* kHeader = "id,step,axial_strain,x_m,y_m,z_m,nx,ny,nz,length_m,mode,grain_a,grain_b\n";

CrackRecord sample(int dimension) {
  CrackRecord r;
  r.dimension = dimension;
  r.has_box = true;
  r.box.lo = {0, 0, dimension == 3 ? -0.01 : 0};
  r.box.hi = {0.04, 0.06, dimension == 3 ? 0.01 : 0};
  r.n_bonds = 24084;
  for (int k = 0; k < 5; ++k) {
    Crack c;
    c.id = 100 + k;
    c.step = 1000 * k + 7;
    c.axial_strain = 0.001 * k + 1.0 / 3.0 * 1e-3;
    c.x_m = Vec3(0.001 * k + 1e-7 / 3, 0.03 + 0.1 / 7 * 1e-3, dimension == 3 ? 1e-3 * k - 2e-3 : 0.0);
    const double a = 0.4 * k + 0.1;
    c.normal = dimension == 3 ? Vec3(std::cos(a) * 0.6, std::sin(a) * 0.6, 0.8) : Vec3(std::cos(a), std::sin(a), 0);
    c.normal.normalize();
    c.length_m = 4e-4 + 1e-5 * k;
    c.mode = k % 2 ? CrackMode::Shear : CrackMode::Tension;
    c.grain_a = 2 * k;
    c.grain_b = 2 * k + 1;
    r.cracks.push_back(c);
  }
  return r;
}

std::string message(const std::string& text) {
  try {
    parse_cracks_csv(text, "t.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string ss_message(const std::string& text) {
  try {
    parse_stress_strain_csv(text, "ss.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(CrackIo, RoundTripIsExactIn2DAnd3D) {
  for (int dim : {2, 3}) {
    const CrackRecord r = sample(dim);
    const std::string path = (fs::temp_directory_path() / ("sedrock_cracks_" + std::to_string(dim) + ".csv")).string();
    write_cracks_csv(path, r);
    EXPECT_FALSE(fs::exists(path + ".tmp"));
    const CrackRecord q = read_cracks_csv(path);
    EXPECT_EQ(q.dimension, dim);
    EXPECT_TRUE(q.has_box);
    EXPECT_EQ(q.n_bonds, 24084);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(q.box.lo[a], r.box.lo[a]);
      EXPECT_EQ(q.box.hi[a], r.box.hi[a]);
    }
    ASSERT_EQ(q.cracks.size(), r.cracks.size());
    for (size_t i = 0; i < r.cracks.size(); ++i) {
      const Crack &a = r.cracks[i], &b = q.cracks[i];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.step, b.step);
      EXPECT_EQ(a.axial_strain, b.axial_strain);
      EXPECT_EQ(a.x_m, b.x_m);
      EXPECT_NEAR((a.normal - b.normal).norm(), 0, 1e-15);  // renormalised on reading: last-bit changes only
      EXPECT_EQ(a.length_m, b.length_m);
      EXPECT_EQ(a.mode, b.mode);
      EXPECT_EQ(a.grain_a, b.grain_a);
      EXPECT_EQ(a.grain_b, b.grain_b);
    }
    fs::remove(path);
  }
}

TEST(CrackIo, ParsingRules) {
  // Columns in another order and case, an extra column, comments anywhere, CRLF, no z columns.
  const std::string text =
      "# written by hand\r\n"
      "MODE,Length_m,x_m,y_m,nx,ny,axial_strain,step,id,grain_a,grain_b,extra\r\n"
      "# a comment between rows\r\n"
      "shear,4e-4,0.01,0.02,0.6,0.8,0.004,12,7,1,2,hello\r\n"
      "\r\n"
      "Tension,5e-4,0.02,0.03,1,0,0.005,13,8,3,4,x\r\n";
  const CrackRecord r = parse_cracks_csv(text, "t.csv");
  EXPECT_EQ(r.dimension, 2);
  EXPECT_FALSE(r.has_box);
  EXPECT_EQ(r.n_bonds, -1);
  ASSERT_EQ(r.cracks.size(), 2u);
  EXPECT_EQ(r.cracks[0].mode, CrackMode::Shear);
  EXPECT_EQ(r.cracks[1].mode, CrackMode::Tension);
  EXPECT_EQ(r.cracks[0].id, 7);
  EXPECT_EQ(r.cracks[0].step, 12);
  EXPECT_DOUBLE_EQ(r.cracks[0].normal.y(), 0.8);
  EXPECT_DOUBLE_EQ(r.cracks[1].length_m, 5e-4);
  // A header with no rows is an empty record; all-zero z and nz columns mean 2D.
  EXPECT_TRUE(parse_cracks_csv(std::string("# n_bonds 10\n") + kHeader, "t").cracks.empty());
  const auto r2 = parse_cracks_csv(std::string(kHeader) + "1,1,0.001,0.1,0.2,0,0,1,0,1e-3,tension,1,2\n", "t");
  EXPECT_EQ(r2.dimension, 2);
  const auto r3 = parse_cracks_csv(std::string(kHeader) + "1,1,0.001,0.1,0.2,0,0,0,1,1e-3,tension,1,2\n", "t");
  EXPECT_EQ(r3.dimension, 3);  // in-plane position, but a normal out of the plane: a disc
}

TEST(CrackIo, ErrorsNameTheLineAndTheColumn) {
  const std::string h = kHeader;
  const std::string ok = "1,1,0.001,0.1,0.2,0,0,1,0,1e-3,tension,1,2\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "no header line"},
      {"# only a comment\n", "no header line"},
      {"id,step,axial_strain,x_m,y_m,nx,ny,mode,grain_a,grain_b\n", "lacks the column 'length_m'"},
      {"id,step,axial_strain,x_m,y_m,z_m,nx,ny,length_m,mode,grain_a,grain_b\n", "'z_m' and 'nz'"},
      {h + ok + "2,1,0.001,0.1,0.2,0,0,1,0,1e-3,tension,1\n", "line 3: expected 13 columns, found 12"},
      {h + "1,1,0.001,0.1abc,0.2,0,0,1,0,1e-3,tension,1,2\n", "line 2: column 'x_m': '0.1abc'"},
      {h + "1,1,nan,0.1,0.2,0,0,1,0,1e-3,tension,1,2\n", "line 2: column 'axial_strain'"},
      {h + "1.5,1,0.001,0.1,0.2,0,0,1,0,1e-3,tension,1,2\n", "line 2: column 'id': '1.5' is not a whole number"},
      {h + "1,1,0.001,0.1,0.2,0,0,0.9,0,1e-3,tension,1,2\n", "line 2: columns 'nx', 'ny', 'nz': the normal is not a unit"},
      {h + "1,1,0.001,0.1,0.2,0,0,1,0,-1e-3,tension,1,2\n", "line 2: column 'length_m'"},
      {h + "1,1,0.001,0.1,0.2,0,0,1,0,1e-3,torsion,1,2\n", "line 2: column 'mode': 'torsion'"},
      {h + ok + ok, "line 3: column 'id': 1 repeats line 2"},
      {"# box 0 1 0 1\n" + h, "line 1: '# box' needs six numbers"},
      {"# box 0 1 1 0 0 0\n" + h, "upper bound below lower bound"},
      {"# n_bonds -3\n" + h, "line 1: '# n_bonds'"},
      {std::string("id,step\0\x01", 9), "binary data"},
      {"id,id,step,axial_strain,x_m,y_m,nx,ny,length_m,mode,grain_a,grain_b\n", "column 'id' appears twice"},
  };
  for (const auto& [text, want] : cases) {
    const std::string m = message(text);
    EXPECT_NE(m.find(want), std::string::npos) << "expected '" << want << "' in: " << m;
    EXPECT_NE(m.find("t.csv"), std::string::npos) << m;
  }
  EXPECT_THROW(read_cracks_csv("/nonexistent/cracks.csv"), InputError);
}

TEST(CrackIo, WriterRejectsA2DRecordWithZ) {
  CrackRecord r = sample(2);
  r.cracks[2].x_m.z() = 1e-3;
  const std::string path = (fs::temp_directory_path() / "sedrock_cracks_bad.csv").string();
  EXPECT_THROW(write_cracks_csv(path, r), InputError);
  r = sample(2);
  r.cracks[0].length_m = 0;
  EXPECT_THROW(write_cracks_csv(path, r), InputError);
  EXPECT_FALSE(fs::exists(path));
}

TEST(StressStrainIo, ColumnsByNameAndErrors) {
  const std::string text =
      "# sedrock-biaxial\r\n"
      "step,time_s,axial_strain,lateral_strain,volumetric_strain,sigma1_pa,sigma3_pa,q_pa,broken_bonds,"
      "broken_tension,broken_shear\r\n"
      "0,0,0,0,0,2.8e7,2.8e7,0,0,0,0\r\n"
      "100,1e-3,1e-4,-2e-5,6e-5,3.5e7,2.8e7,7e6,3,2,1\r\n";
  const auto t = parse_stress_strain_csv(text, "ss.csv");
  ASSERT_EQ(t.columns.size(), 11u);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.column("sigma1_pa"), 5);
  EXPECT_EQ(t.column("BROKEN_BONDS"), 8);
  EXPECT_EQ(t.column("nope"), -1);
  EXPECT_DOUBLE_EQ(t.rows[1][size_t(t.column("q_pa"))], 7e6);
  EXPECT_NE(ss_message("step,axial_strain\n0,0\n").find("lacks the column 'sigma1_pa'"), std::string::npos);
  EXPECT_NE(ss_message("step,axial_strain,sigma1_pa\n").find("no rows"), std::string::npos);
  EXPECT_NE(ss_message("step,axial_strain,sigma1_pa\n0,0,1\n1,x,2\n").find("line 3: column 'axial_strain': 'x'"),
            std::string::npos);
  EXPECT_NE(ss_message("step,axial_strain,sigma1_pa\n0,0\n").find("line 2: expected 3 columns"), std::string::npos);
  EXPECT_NE(ss_message("").find("ss.csv: no header line"), std::string::npos);
}
