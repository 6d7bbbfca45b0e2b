// Resource checks made before a run allocates (see resources.hpp).
#include "sedrock/stages/resources.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sedrock/dem/errors.hpp"

namespace sedrock::app {

double machine_memory_bytes() {
  double bytes = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  std::ifstream cg("/sys/fs/cgroup/memory.max");  // cgroup v2 limit ("max" when unlimited)
  std::string v;
  if (cg >> v && v != "max") {
    char* end = nullptr;
    const double lim = std::strtod(v.c_str(), &end);
    if (end != v.c_str() && lim > 0) bytes = std::min(bytes, lim);
  }
  return bytes > 0 ? bytes : 1e300;
}

double process_rss_bytes() {
  std::ifstream f("/proc/self/statm");
  double total = 0, resident = 0;
  if (!(f >> total >> resident)) return 0;
  return resident * double(sysconf(_SC_PAGE_SIZE));
}

double process_peak_rss_bytes() {
  struct rusage u {};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return double(u.ru_maxrss) * 1024.0;  // kilobytes on Linux
}

double dem_run_bytes(double n_grains, int dimension, int walls) {
  // Per grain: 11 particle arrays (~170 B), the Verlet list at ~7 (2D) or ~12 (3D) pairs a grain,
  // 33 B a pair, twice during a rebuild, the carried histories and cell arrays (~60 B), a wall
  // history of 24 B per wall, and two or three copies of the pack (~50 B each) when writing.
  const double pairs = dimension == 2 ? 7.0 : 12.0;
  const double per_grain = 170.0 + 2.0 * 33.0 * pairs + 60.0 + 24.0 * walls + 150.0;
  return 64.0 * 1024 * 1024 + n_grains * per_grain;  // plus the program itself
}

void check_grain_memory(double n_grains, int dimension, int walls, const std::string& field) {
  const double need = dem_run_bytes(n_grains, dimension, walls), have = machine_memory_bytes();
  if (!(need <= 0.8 * have)) {
    std::ostringstream m;
    const double gib = 1024.0 * 1024.0 * 1024.0;
    m << "'" << field << "' = " << n_grains << " grains would need about " << need / gib
      << " GiB of memory, more than 80% of this machine's " << have / gib << " GiB; use fewer grains";
    throw dem::InputError(m.str());
  }
}

}  // namespace sedrock::app
