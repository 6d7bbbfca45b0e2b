// The diagenesis of an image tile by tile (stages/diagenesis_parts.hpp) against the whole image: the
// same labels, to the byte, and the same κ, porosities, connected porosities, specific surface and
// profiles, to the bit, for two tile sizes (slabs and cubes), on a compacted-like pack of 300 grains
// (CI's size); the same with clay; and the app's refusals of a bound too small.
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "../voxel/synthetic_pack.hpp"
#include "process_util.hpp"
#include "sedrock/stages/diagenesis_parts.hpp"
#include "sedrock/stages/output_folder.hpp"
#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/stages/stage_diagenesis.hpp"
#include "sedrock/voxel/nrrd.hpp"
#include "sedrock/voxel/tiles.hpp"

using namespace process_util;
using nlohmann::json;
namespace app = sedrock::app;
namespace voxel = sedrock::voxel;

namespace {

std::string run_dir(const std::string& name) {
  const std::string d = std::string(SEDROCK_APPS_RUN_DIR) + "/tiles_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A compacted-like pack (over-compressed random spheres, R ~ U[0.07, 0.13] mm) as pack.csv.
std::string write_pack(const std::string& dir, double& side_m) {
  const auto p = voxel::testing::make_compressed_pack(300, 0.07e-3, 0.13e-3, 0.714, 11, 0.3e-3);
  side_m = p.side_m;
  const std::string path = dir + "/pack.csv";
  std::ofstream out(path);
  out.precision(17);
  out << "# box " << p.domain.lo_m[0] << " " << p.domain.hi_m[0] << " " << p.domain.lo_m[1] << " " << p.domain.hi_m[1]
      << " " << p.domain.lo_m[2] << " " << p.domain.hi_m[2] << "\nid,x,y,z,r\n";
  for (std::size_t i = 0; i < p.spheres.size(); ++i) {
    const auto& s = p.spheres[i];
    out << i << "," << s.centre_m[0] << "," << s.centre_m[1] << "," << s.centre_m[2] << "," << s.radius_m << "\n";
  }
  return path;
}

app::DiagenesisOptions options(const std::string& pack, double side_m, const std::string& out) {
  app::DiagenesisOptions o;
  o.pack = pack;
  o.region_m = std::array<double, 6>{0, side_m, 0, side_m, 0, 0.8 * side_m};
  o.voxel_m = 8e-6;
  o.target_porosity = 0.18;
  o.write_tiff = o.write_vdb = o.write_s2 = false;
  o.write_nrrd = true;
  o.threads = 2;
  o.out = out;
  return o;
}

json run_tiled(const app::DiagenesisOptions& o, std::int64_t tile_voxels) {
  const app::DiagenesisInputs in = app::prepare_diagenesis(o);
  std::optional<voxel::CementGeometry> geometry;
  geometry.emplace(in.spheres, app::power_cell_domain(in.pack), in.lattice.covered_box(), in.mean_radius_m);
  app::make_output_dir(o.out);
  return app::run_diagenesis_tiled(o, in, geometry, tile_voxels, std::chrono::steady_clock::now());
}

}  // namespace

TEST(DiagenesisTiles, TiledEqualsTheWholeImageForTwoTileSizes) {
  const std::string d = run_dir("equal");
  double side = 0;
  const std::string pack = write_pack(d, side);
  const json whole = app::run_diagenesis(options(pack, side, d + "/whole"));
  const voxel::LabelVolume ref = voxel::read_nrrd(d + "/whole/labels.nhdr");
  ASSERT_GT(ref.lattice.count(), 100000);
  const std::string ref_profiles = slurp(d + "/whole/profiles.csv");
  // Slabs of 16 layers, then cubes of 24 voxels: both cut through grains and pore bodies.
  const std::int64_t slab = ref.lattice.dims[0] * ref.lattice.dims[1] * 16, cube = 24 * 24 * 24;
  for (const std::int64_t cap : {slab, cube}) {
    const std::string out = d + "/tiled" + std::to_string(cap);
    const json t = run_tiled(options(pack, side, out), cap);
    SCOPED_TRACE("tiles of " + std::to_string(cap) + " voxels: " + t["tiles"].dump());
    EXPECT_GT(t["tiles"]["count"].get<int>(), 3);
    const voxel::LabelVolume got = voxel::read_nrrd(out + "/labels.nhdr");
    ASSERT_EQ(got.lattice.dims, ref.lattice.dims);
    EXPECT_EQ(got.lattice.origin_m, ref.lattice.origin_m);
    std::int64_t differ = 0;
    for (std::size_t i = 0; i < ref.labels.size(); ++i) differ += got.labels[i] != ref.labels[i];
    EXPECT_EQ(differ, 0) << "voxels whose label differs";
    for (const char* k : {"kappa", "porosity_before", "porosity_after", "grain_fraction", "cement_fraction",
                          "specific_surface_per_m", "hidden_grains"})
      EXPECT_EQ(t[k], whole[k]) << k;
    EXPECT_EQ(t["connected_porosity"], whole["connected_porosity"]);
    EXPECT_EQ(slurp(out + "/profiles.csv"), ref_profiles);
    EXPECT_TRUE(fs::exists(out + "/section_xz.png"));
  }
  EXPECT_NEAR(whole["porosity_after"].get<double>(), 0.18, 1.0 / static_cast<double>(ref.lattice.count()) + 1e-12);
}

// Clay by tiles (voxel::apply_clay_by_tiles): cement solved for 18% after lining and filling clay,
// tiled in columns whose windows (the tile and the clay's halo) are cut inside the image, gives the
// whole image's labels and measures.
TEST(DiagenesisTiles, ClayByTilesEqualsTheWholeImage) {
  const std::string d = run_dir("clay");
  double side = 0;
  const std::string pack = write_pack(d, side);
  auto with_clay = [&](const std::string& out) {
    app::DiagenesisOptions o = options(pack, side, out);
    o.clay.lining_fraction = 0.02;
    o.clay.filling_fraction = 0.01;
    o.clay.flakes_per_aggregate = 4;
    o.seed = 3;
    return o;
  };
  const json whole = app::run_diagenesis(with_clay(d + "/whole"));
  const voxel::LabelVolume ref = voxel::read_nrrd(d + "/whole/labels.nhdr");
  const std::int64_t cap = 120 * 120 * 120;
  ASSERT_GT(ref.lattice.count(), cap);
  const json t = run_tiled(with_clay(d + "/tiled"), cap);
  SCOPED_TRACE(t["tiles"].dump());
  EXPECT_GE(t["tiles"]["count"].get<int>(), 4);
  const voxel::LabelVolume got = voxel::read_nrrd(d + "/tiled/labels.nhdr");
  ASSERT_EQ(got.lattice.dims, ref.lattice.dims);
  std::int64_t differ = 0, clay = 0;
  for (std::size_t i = 0; i < ref.labels.size(); ++i) {
    differ += got.labels[i] != ref.labels[i];
    clay += ref.labels[i] == 3;
  }
  EXPECT_EQ(differ, 0) << "voxels whose label differs";
  EXPECT_EQ(clay, std::llround(0.02 * static_cast<double>(ref.labels.size())) +
                      std::llround(0.01 * static_cast<double>(ref.labels.size())));
  for (const char* k : {"kappa", "porosity_before", "porosity_after", "grain_fraction", "cement_fraction", "clay_fraction",
                        "clay_lining_voxels", "clay_filling_voxels", "specific_surface_per_m"})
    EXPECT_EQ(t[k], whole[k]) << k;
  EXPECT_EQ(t["connected_porosity"], whole["connected_porosity"]);
  EXPECT_EQ(slurp(d + "/tiled/profiles.csv"), slurp(d + "/whole/profiles.csv"));
  EXPECT_NEAR(whole["porosity_after"].get<double>(), 0.18, 1e-3);
}

TEST(DiagenesisTilesErrors, ABoundTooSmallIsRefused) {
  const std::string d = run_dir("errors");
  double side = 0;
  const std::string pack = write_pack(d, side);
  const std::string region = "0," + std::to_string(side) + ",0," + std::to_string(side) + ",0," + std::to_string(side);
  struct Case {
    std::vector<std::string> extra;
    std::string expect;
  };
  const std::vector<Case> cases{
      {{"--max-memory", "1M"}, "'--max-memory' 1 MiB is too small"},
      {{"--max-memory", "8Q"}, "unknown unit 'Q'"},
      {{"--max-memory", "0"}, "must be a positive size"},
  };
  int k = 0;
  for (const auto& c : cases) {
    std::vector<std::string> args{SEDROCK_DIAGENESIS_EXE, "--pack", pack, "--region", region, "--voxel", "8e-6",
                                  "--out", d + "/out" + std::to_string(k)};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const std::string log = d + "/case" + std::to_string(k++) + ".log";
    EXPECT_EQ(wait_exit(spawn(args, log)), 2) << slurp(log);
    EXPECT_NE(slurp(log).find(c.expect), std::string::npos) << slurp(log);
  }
}
