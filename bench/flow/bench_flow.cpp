// The flow solver's kernel rate (docs/benchmarks.md, FLOW1): fluid-node updates per second of the
// TRT step on a label image, and the share of the memory-bandwidth bound it reaches (the bound is
// the triad bandwidth over the bytes a node update must move: 19 populations read and written,
// 18 links read). Not a test.
//   bench_flow IMAGE.tif|synthetic STEPS THREADS [x0 x1 y0 y1 z0 z1 (voxels)] [--triad GB/s]
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "sedrock/voxel/images.hpp"
#include "sedrock/voxel/stokes_lbm.hpp"

using namespace sedrock::voxel;

namespace {
/// Overlapping spheres of radius 7 voxels at random in 200 × 200 × 120 voxels until about 20% pore.
LabelVolume synthetic() {
  LabelVolume v;
  v.lattice.voxel_m = 5e-6;
  v.lattice.dims = {200, 200, 120};
  v.labels.assign(200 * 200 * 120, 0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0, 200), uz(0, 120);
  std::size_t solid = 0;
  const double r = 7.0;
  while (solid < 0.8 * v.labels.size()) {
    const double cx = ux(rng), cy = ux(rng), cz = uz(rng);
    for (int k = std::max(0, int(cz - r)); k < std::min(120, int(cz + r) + 1); ++k)
      for (int j = std::max(0, int(cy - r)); j < std::min(200, int(cy + r) + 1); ++j)
        for (int i = std::max(0, int(cx - r)); i < std::min(200, int(cx + r) + 1); ++i) {
          const double dx = i + 0.5 - cx, dy = j + 0.5 - cy, dz = k + 0.5 - cz;
          if (dx * dx + dy * dy + dz * dz > r * r) continue;
          auto& l = v.labels[v.index(i, j, k)];
          if (l == 0) ++solid;
          l = 1;
        }
  }
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_flow IMAGE.tif|synthetic STEPS THREADS [i0 i1 j0 j1 k0 k1] [--triad GB/s]\n");
    return 2;
  }
  const std::string image = argv[1];
  const long steps = std::atol(argv[2]);
  const int threads = std::atoi(argv[3]);
  double triad = 0;
  std::vector<long> box;
  for (int i = 4; i < argc; ++i) {
    if (std::string(argv[i]) == "--triad" && i + 1 < argc) triad = std::atof(argv[++i]);
    else box.push_back(std::atol(argv[i]));
  }
  LabelVolume full = image == "synthetic" ? synthetic() : read_tiff(image);
  LabelVolume v = full;
  if (box.size() == 6) {
    v.lattice.dims = {box[1] - box[0], box[3] - box[2], box[5] - box[4]};
    v.labels.assign(static_cast<std::size_t>(v.lattice.count()), 0);
    for (long k = 0; k < v.lattice.dims[2]; ++k)
      for (long j = 0; j < v.lattice.dims[1]; ++j)
        for (long i = 0; i < v.lattice.dims[0]; ++i)
          v.labels[v.index(i, j, k)] = full.at(i + box[0], j + box[2], k + box[4]);
  }
  StokesOptions o;
  o.threads = threads;
  o.tolerance = 1e-300;  // run exactly STEPS steps
  o.max_steps = steps;
  // The rate over the steps after the first check (the graph's set-up and the first steps' page
  // faults excluded).
  o.check_every = std::max(1L, steps / 10);
  std::chrono::steady_clock::time_point t_first;
  long first_step = 0;
  o.progress = [&](long step, double, double) {
    if (first_step == 0) {
      first_step = step;
      t_first = std::chrono::steady_clock::now();
    }
    return true;
  };
  TransportBoundaries b;
  const StokesResult r = solve_stokes(v, 2, b, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_first).count();
  const double updates = double(r.nodes) * double(r.steps - first_step);
  const double bytes_per_update = 19 * 8 * 2 + 18 * 4;
  std::printf("image,dims,nodes,steps,threads,seconds,mnups,gb_per_s_moved,triad_gb_per_s,share_of_bound\n");
  std::printf("%s,%ldx%ldx%ld,%ld,%ld,%d,%.3f,%.2f,%.2f,%.2f,%.3f\n", image.c_str(), long(v.lattice.dims[0]),
              long(v.lattice.dims[1]), long(v.lattice.dims[2]), long(r.nodes), r.steps, threads, s, updates / s / 1e6,
              updates * bytes_per_update / s / 1e9, triad, triad > 0 ? updates * bytes_per_update / s / 1e9 / triad : 0.0);
  return 0;
}
