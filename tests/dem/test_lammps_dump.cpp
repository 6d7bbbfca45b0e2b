// Unit tier: the LAMMPS text dump reader (dem/lammps_dump.hpp, issue 22): the last of several
// snapshots, the columns found by name (positions plain, unwrapped or scaled; radius or diameter),
// the periodic axes from the box flags, and every malformed file refused naming the file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/lammps_dump.hpp"

using namespace sedrock::dem;

namespace {

std::string write_dump(const std::string& name, const std::string& text) {
  const std::string dir = std::filesystem::temp_directory_path() / ("sedrock_lammps_dump_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string p = dir + "/" + name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

std::string snapshot(long step, const std::string& flags, const std::string& header, const std::string& rows, int n) {
  return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ATOMS\n" + std::to_string(n) +
         "\nITEM: BOX BOUNDS " + flags + "\n0 0.005\n0 0.005\n0 0.006\nITEM: ATOMS " + header + "\n" + rows;
}

std::string error_of(const std::string& text) {
  try {
    read_lammps_dump(write_dump("bad.dump", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(LammpsDump, TheLastSnapshotWithItsColumnsAndPeriodicAxes) {
  const std::string first = snapshot(0, "pp pp ff", "id type x y z radius", "1 1 0.001 0.001 0.001 1e-4\n", 1);
  const std::string second =
      snapshot(5000, "pp pp fm", "id type radius z y x", "7 1 1.2e-4 0.004 0.002 0.003\n3 1 9e-5 0.001 0.001 0.001\n", 2);
  const LammpsDump d = read_lammps_dump(write_dump("two.dump", first + second));
  EXPECT_EQ(d.timestep, 5000);
  ASSERT_EQ(d.pack.grains.size(), 2u);
  EXPECT_EQ(d.pack.grains[0].id, 7);
  EXPECT_DOUBLE_EQ(d.pack.grains[0].x, 0.003);  // columns by name, in any order
  EXPECT_DOUBLE_EQ(d.pack.grains[0].z, 0.004);
  EXPECT_DOUBLE_EQ(d.pack.grains[0].r, 1.2e-4);
  EXPECT_TRUE(d.pack.periodic[0]);
  EXPECT_TRUE(d.pack.periodic[1]);
  EXPECT_FALSE(d.pack.periodic[2]);
  EXPECT_EQ(d.boundary[2], "fm");
  EXPECT_DOUBLE_EQ(d.pack.box.hi[2], 0.006);
  EXPECT_TRUE(d.pack.has_box);
  // Scaled positions and a diameter column.
  const LammpsDump s = read_lammps_dump(
      write_dump("scaled.dump", snapshot(1, "ff ff ff", "id xs ys zs diameter", "1 0.5 0.2 0.5 2e-4\n", 1)));
  EXPECT_DOUBLE_EQ(s.pack.grains[0].x, 0.0025);
  EXPECT_DOUBLE_EQ(s.pack.grains[0].y, 0.001);
  EXPECT_DOUBLE_EQ(s.pack.grains[0].z, 0.003);
  EXPECT_DOUBLE_EQ(s.pack.grains[0].r, 1e-4);
}

TEST(LammpsDump, MalformedFilesAreRefusedNamingTheLine) {
  const std::string row = "1 1 0.001 0.001 0.001 1e-4\n";
  const std::string h = "id type x y z radius";
  EXPECT_NE(error_of("").find("holds no snapshot"), std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "pp pp ff", "id type x y z", row, 1)).find("no 'radius' or 'diameter' column"),
            std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "pp pp ff", "type x y z radius", row, 1)).find("no 'id' column"), std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "pp pp ff", "id type x y radius", row, 1)).find("no position column for z"),
            std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "pp pp ff", h, row + row, 2)).find("line 11: atom id 1 appears twice"),
            std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "pp pp ff", h, row, 3)).find("ends before atom 2 of 3 (a truncated dump)"),
            std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "pp pp ff", h, "1 1 0.001 nan 0.001 1e-4\n", 1)).find("'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "pp pp ff", h, "1 1 0.001 0.001 0.001 -1e-4\n", 1)).find("not positive"),
            std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "pp pp ff", h, "1 1 0.001 0.001\n", 1)).find("has 4 fields, the ATOMS header 6"),
            std::string::npos);
  EXPECT_NE(error_of(snapshot(0, "xy xz yz pp pp ff", h, row, 1)).find("triclinic"), std::string::npos);
  EXPECT_NE(error_of("ITEM: TIMESTEP\nabc\n").find("line 2: the timestep 'abc'"), std::string::npos);
  EXPECT_THROW(read_lammps_dump("/nonexistent/dump"), InputError);
}
