// Unit: the .vdb written by LabelGrid holds an Int32Grid "labels" whose transform maps index (i,j,k)
// to the voxel centre in millimetres, read back with OpenVDB itself.
#include <gtest/gtest.h>
#include <openvdb/openvdb.h>
#include <openvdb/io/File.h>

#include <filesystem>

#include "sedrock/voxel/rasterize.hpp"

using namespace sedrock::voxel;

TEST(ImagesUnit, VdbTransformIsVoxelSizeAndOriginInMillimetres) {
  std::vector<Sphere> s{{{0.3e-3, 0.3e-3, 0.3e-3}, 0.1e-3}};
  const auto lat = make_lattice(box_from_region({0.1e-3, 0.5e-3, 0.15e-3, 0.45e-3, 0.2e-3, 0.4e-3}), 5e-6);
  const auto grid = rasterize_spheres(s, lat);
  const std::string path = (std::filesystem::temp_directory_path() / "sedrock_voxel_xform.vdb").string();
  grid.write_vdb(path);
  openvdb::initialize();
  openvdb::io::File file(path);
  file.open();
  auto base = file.readGrid("labels");
  file.close();
  auto g = openvdb::gridPtrCast<openvdb::Int32Grid>(base);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->voxelSize()[0], 5e-3, 1e-12);  // mm; m → mm conversion: round-off only
  const auto w = g->indexToWorld(openvdb::Vec3d(0, 0, 0));
  // Origin + h/2 in mm, through OpenVDB's transform: round-off only.
  EXPECT_NEAR(w[0], 0.1025, 1e-9);
  EXPECT_NEAR(w[1], 0.1525, 1e-9);
  EXPECT_NEAR(w[2], 0.2025, 1e-9);
  EXPECT_EQ(g->metaValue<std::string>("sedrock_transform_unit"), "mm");
  // Voxel (40,30,20) is at (0.3, 0.3, 0.3) mm + h/2: inside the sphere, label 1.
  EXPECT_EQ(g->tree().getValue(openvdb::Coord(39, 29, 19)), 1);
  EXPECT_EQ(g->tree().getValue(openvdb::Coord(0, 0, 0)), 0);
  std::filesystem::remove(path);
}
