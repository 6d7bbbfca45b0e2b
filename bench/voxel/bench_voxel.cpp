// Voxel benchmark: rasterize (and cement) a region of a compacted-like pack; prints wall time per
// stage, voxels per second and peak memory (ru_maxrss) as one JSON line.
// usage: bench_voxel CASE THREADS [cement=1]
//   CASE paper: the paper's 0.6 mm cube at 5 µm (120³) inside a 250-grain synthetic pack
//   CASE whole: a 14,000-grain-size image, 1000×1000×750 voxels at 5 µm (5 × 5 × 3.75 mm), from the
//               periodic 250-grain pack tiled 5×5×4 (the tiling is exact: the pack is periodic)
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../../tests/voxel/synthetic_pack.hpp"
#include "sedrock/voxel/cement.hpp"
#include "sedrock/voxel/rasterize.hpp"

using namespace sedrock::voxel;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "paper";
  const int threads = argc > 2 ? std::atoi(argv[2]) : 1;
  const bool cement = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
  const auto base = testing::make_compressed_pack(250, 0.07e-3, 0.13e-3, 0.714, 7, 0.0);
  const double L = base.side_m;
  std::vector<Sphere> periodic;
  for (const auto& s : base.spheres) {
    bool inside = true;
    for (double c : s.centre_m) inside = inside && c >= 0 && c < L;
    if (inside) periodic.push_back(s);
  }
  Box3 region, domain;
  std::vector<Sphere> spheres;
  if (which == "paper") {
    const auto margin = testing::make_compressed_pack(250, 0.07e-3, 0.13e-3, 0.714, 7, 0.8e-3);
    spheres = margin.spheres;
    domain = margin.domain;
    const double c = 0.5 * L;
    region = Box3{{c - 0.3e-3, c - 0.3e-3, c - 0.3e-3}, {c + 0.3e-3, c + 0.3e-3, c + 0.3e-3}};
  } else {
    const int nx = 5, ny = 5, nz = 4;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k)
          for (const auto& s : periodic) spheres.push_back({{s.centre_m[0] + i * L, s.centre_m[1] + j * L, s.centre_m[2] + k * L}, s.radius_m});
    domain = Box3{{0, 0, 0}, {nx * L, ny * L, nz * L}};
    region = Box3{{0, 0, 0}, {5e-3, 5e-3, 3.75e-3}};
  }
  const VoxelLattice lat = make_lattice(region, 5e-6);
  auto t = Clock::now();
  LabelGrid grid = rasterize_spheres(spheres, lat);
  const double t_raster = since(t);
  double t_cells = 0, t_cement = 0, phi_after = -1;
  const auto c0 = grid.label_counts();
  if (cement) {
    t = Clock::now();
    CementGeometry geo(spheres, domain, lat.covered_box(), base.mean_radius_m);
    t_cells = since(t);
    t = Clock::now();
    phi_after = apply_cement(grid, geo, {1, 1, 0.435}).porosity_after;
    t_cement = since(t);
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double n = static_cast<double>(lat.count());
  std::printf("{\"case\":\"%s\",\"threads\":%d,\"cement\":%s,\"grains\":%zu,\"dims\":[%lld,%lld,%lld],"
              "\"rasterize_s\":%.3f,\"power_cells_s\":%.3f,\"cement_s\":%.3f,\"total_s\":%.3f,"
              "\"voxels_per_s\":%.4g,\"porosity_before\":%.4f,\"porosity_after\":%.4f,\"grid_bytes\":%zu,"
              "\"peak_rss_bytes\":%ld,\"dense_float_bytes\":%.0f}\n",
              which.c_str(), threads, cement ? "true" : "false", spheres.size(), (long long)lat.dims[0],
              (long long)lat.dims[1], (long long)lat.dims[2], t_raster, t_cells, t_cement, t_raster + t_cells + t_cement,
              n / (t_raster + t_cells + t_cement), c0[0] / n, phi_after, grid.memory_bytes(), ru.ru_maxrss * 1024L, 4 * n);
  return 0;
}
