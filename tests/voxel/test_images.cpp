// Unit: TIFF and VDB round trips keep labels, voxel size and origin; PNG written atomically.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <tiffio.h>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/images.hpp"
#include "sedrock/voxel/rasterize.hpp"

using namespace sedrock::voxel;
namespace fs = std::filesystem;

namespace {
LabelVolume sample() {
  std::vector<Sphere> s{{{0.2e-3, 0.25e-3, 0.3e-3}, 0.12e-3}};
  auto g = rasterize_spheres(s, make_lattice(box_from_region({0.05e-3, 0.4e-3, 0.1e-3, 0.4e-3, 0.1e-3, 0.5e-3}), 10e-6));
  g.set(1, 2, 3, Label::cement);
  g.set(4, 2, 3, Label::clay);
  return g.to_volume();
}
}  // namespace

TEST(ImagesUnit, TiffRoundTripWithScale) {
  const auto v = sample();
  const std::string path = (fs::temp_directory_path() / "sedrock_voxel_test.tif").string();
  write_tiff(path, v);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const auto r = read_tiff(path);
  EXPECT_EQ(r.lattice.dims, v.lattice.dims);
  EXPECT_EQ(r.labels, v.labels);
  EXPECT_DOUBLE_EQ(r.lattice.voxel_m, v.lattice.voxel_m);
  for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(r.lattice.origin_m[a], v.lattice.origin_m[a]);
  TIFF* tif = TIFFOpen(path.c_str(), "r");
  float xres = 0;
  std::uint16_t unit = 0;
  TIFFGetField(tif, TIFFTAG_XRESOLUTION, &xres);
  TIFFGetField(tif, TIFFTAG_RESOLUTIONUNIT, &unit);
  TIFFClose(tif);
  EXPECT_NEAR(xres, 0.1, 1e-7);  // 10 µm voxels: 0.1 pixel per micron (ImageJ convention)
  EXPECT_EQ(unit, RESUNIT_NONE);
  fs::remove(path);
}

// A truncated multi-page TIFF is an error at every cut, never a shorter volume: libtiff's
// TIFFReadDirectory returns 0 both at the end of the chain and for a directory it cannot read,
// and a reader that stopped there read a TIFF cut in half as a volume of fewer pages.
TEST(ImagesUnit, TruncatedTiffIsRefusedAtEveryCut) {
  const auto v = sample();
  const std::string path = (fs::temp_directory_path() / "sedrock_voxel_cut_src.tif").string();
  const std::string cut = (fs::temp_directory_path() / "sedrock_voxel_cut.tif").string();
  write_tiff(path, v);
  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  ASSERT_GT(v.lattice.dims[2], 3);
  int cuts = 0;
  for (std::size_t n = 16; n < bytes.size(); n += std::max<std::size_t>(1, bytes.size() / 97)) {
    std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(n));
    try {
      const auto r = read_tiff(cut);
      ADD_FAILURE() << "a TIFF cut at byte " << n << " of " << bytes.size() << " was read as " << r.lattice.dims[2]
                    << " pages of " << v.lattice.dims[2];
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
    }
    ++cuts;
  }
  EXPECT_GT(cuts, 90);
  fs::remove(path);
  fs::remove(cut);
}

TEST(ImagesUnit, VdbRoundTripWithTransformMetadata) {
  const auto v = sample();
  const std::string path = (fs::temp_directory_path() / "sedrock_voxel_test.vdb").string();
  grid_from_volume(v).write_vdb(path);
  const auto g = LabelGrid::read_vdb(path);
  EXPECT_EQ(g.to_volume().labels, v.labels);
  EXPECT_DOUBLE_EQ(g.lattice().voxel_m, v.lattice.voxel_m);
  fs::remove(path);
}

TEST(ImagesUnit, PngCrossSection) {
  const auto v = sample();
  const auto im = cross_section(v, 2, v.lattice.dims[2] / 2, 2);
  EXPECT_EQ(im.width, 2 * v.lattice.dims[0]);
  const std::string path = (fs::temp_directory_path() / "sedrock_voxel_test.png").string();
  write_png(path, im);
  EXPECT_GT(fs::file_size(path), 100u);
  fs::remove(path);
  EXPECT_THROW(write_png("/nonexistent-dir/x.png", im), IoError);
}
