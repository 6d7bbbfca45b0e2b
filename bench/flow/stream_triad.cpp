// A STREAM-like triad, a[i] = b[i] + s·c[i] over three arrays of doubles far larger than the caches,
// on T OpenMP threads: the machine's sustainable memory bandwidth, the bound a memory-bound kernel
// (the flow solver's step) is measured against in docs/benchmarks.md. Counts 24 bytes per element
// (two reads and one write, as STREAM does; with write-allocate the hardware moves 32).
//   stream_triad [MiB per array = 512] [repetitions = 10]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  const std::size_t mib = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 512;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 10;
  const std::size_t n = mib * 1024 * 1024 / sizeof(double);
  std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = 0;
    b[i] = 1;
    c[i] = 2;
  }
  double best = 1e30;
  const double s = 3.0;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, dt);
  }
  const double bytes = 3.0 * sizeof(double) * static_cast<double>(n);
  std::printf("threads,array_mib,best_s,triad_gb_per_s\n%d,%zu,%.4f,%.2f\n", omp_get_max_threads(), mib, best,
              bytes / best / 1e9);
  return a[n / 2] == 7.0 ? 0 : 1;
}
