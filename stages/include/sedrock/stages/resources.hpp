// Resource checks made before a run allocates: an input that would need more memory than the
// machine has is refused with the estimate in the message, instead of failing (or swapping) later.
#pragma once
#include <string>

namespace sedrock::app {

/// Memory this process may use (bytes): the physical memory, or a smaller cgroup limit.
double machine_memory_bytes();

/// This process's resident memory now (bytes, from /proc/self/statm; 0 if unknown).
double process_rss_bytes();
/// This process's peak resident memory so far (bytes, getrusage).
double process_peak_rss_bytes();

/// Estimated peak bytes of a DEM run of `n_grains` (particle arrays, Verlet list with its rebuild
/// buffers, wall histories for `walls` walls, the packs written at the end). Measured against the
/// peak resident size of sedimentation, compaction and biaxial runs; see docs/reliability.md.
double dem_run_bytes(double n_grains, int dimension, int walls);

/// Throws InputError naming `field` if `n_grains` grains would need more than 80% of
/// machine_memory_bytes(); the message gives both in GiB.
void check_grain_memory(double n_grains, int dimension, int walls, const std::string& field);

}  // namespace sedrock::app
