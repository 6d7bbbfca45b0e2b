// Unit: the NRRD pair a tiled run writes (nrrd.hpp) reads back as the image written, tile by tile
// in any order; a header that is not sedrock's, a data file of the wrong length or sizes beyond
// what memory can hold are clear errors that name the file, before anything large is allocated.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/nrrd.hpp"
#include "sedrock/voxel/tiles.hpp"

using namespace sedrock::voxel;
namespace fs = std::filesystem;

namespace {
std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sedrock_nrrd_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}
void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }
std::string header(const std::string& sizes, const std::string& extra = "") {
  return "NRRD0004\ntype: uint8\ndimension: 3\nsizes: " + sizes +
         "\nspace directions: (5e-06,0,0) (0,5e-06,0) (0,0,5e-06)\nspace origin: (2.5e-06,2.5e-06,2.5e-06)\n"
         "encoding: raw\ndata file: labels.raw\n" + extra;
}
}  // namespace

TEST(NrrdUnit, TilesWrittenInAnyOrderReadBackAsTheImage) {
  const std::string d = fresh_dir("round");
  const VoxelLattice whole = make_lattice(box_from_region({0, 0.2e-3, 0, 0.15e-3, 0, 0.1e-3}), 5e-6);  // 40 x 30 x 20
  LabelVolume ref;
  ref.lattice = whole;
  ref.labels.resize(static_cast<std::size_t>(whole.count()));
  std::mt19937 rng(2);
  for (auto& l : ref.labels) l = static_cast<std::uint8_t>(rng() % 4);
  const TilePlan plan = plan_tiles(whole, 16 * 16 * 16);
  ASSERT_GT(plan.tiles(), 4);
  NrrdWriter w(d + "/labels.nhdr", whole);
  for (std::int64_t t = plan.tiles() - 1; t >= 0; --t) {  // backwards: the writer places each tile
    LabelVolume tile;
    tile.lattice = tile_lattice(whole, plan, t);
    const IndexBox b = index_box(tile.lattice);
    tile.labels.resize(static_cast<std::size_t>(b.count()));
    for (std::int64_t k = b.lo[2]; k < b.hi[2]; ++k)
      for (std::int64_t j = b.lo[1]; j < b.hi[1]; ++j)
        for (std::int64_t i = b.lo[0]; i < b.hi[0]; ++i) tile.labels[b.local(i, j, k)] = ref.at(i, j, k);
    w.write(tile);
  }
  EXPECT_FALSE(fs::exists(d + "/labels.nhdr")) << "the header appears only at commit";
  w.commit();
  const LabelVolume got = read_nrrd(d + "/labels.nhdr");
  EXPECT_EQ(got.lattice.dims, whole.dims);
  EXPECT_DOUBLE_EQ(got.lattice.voxel_m, 5e-6);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(got.lattice.origin_m[a], 0.0, 1e-18);
  EXPECT_EQ(got.labels, ref.labels);
}

TEST(NrrdUnit, MalformedHeadersAndDataFilesAreErrorsNamingTheFile) {
  const std::string d = fresh_dir("bad");
  write_text(d + "/labels.raw", std::string(24, '\1'));
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases{
      {"P5\n", "is not a NRRD header"},
      {header("2 3 4").substr(0, 34), "needs sizes, space directions, space origin and data file"},
      {header("2 3"), "sizes needs three numbers"},
      {header("2 0 4"), "sizes must be positive"},
      {header("2000000 2000000 2000000"), "more than 2^31 voxels"},
      {header("2 3 5"), "does not hold exactly 30 bytes"},  // the raw file holds 24
      {header("2 3 4", "type: float\n"), "type must be uint8"},
      {header("2 3 4", "encoding: gzip\n"), "encoding must be raw"},
      {header("2 3 4", "spacings 1 1 1\n"), "a line without 'field: value'"},
  };
  for (const auto& c : cases) {
    write_text(d + "/labels.nhdr", c.text);
    try {
      read_nrrd(d + "/labels.nhdr");
      ADD_FAILURE() << "no error for: " << c.text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.expect), std::string::npos) << what;
      EXPECT_NE(what.find("labels.nhdr"), std::string::npos) << what;
    }
  }
  write_text(d + "/labels.nhdr", header("2 3 4"));
  write_text(d + "/labels.raw", std::string(24, '\7'));  // label 7 is not a label
  EXPECT_THROW(read_nrrd(d + "/labels.nhdr"), IoError);
  write_text(d + "/labels.raw", std::string(24, '\2'));
  EXPECT_EQ(read_nrrd(d + "/labels.nhdr").labels, std::vector<std::uint8_t>(24, 2));
}
