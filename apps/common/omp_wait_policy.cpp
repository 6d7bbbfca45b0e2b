// The apps' OpenMP wait policy (omp_wait_policy.hpp).
//
// libgomp reads GOMP_SPINCOUNT once, in its own constructor, before main(). Setting it from the
// program is therefore too late, and an ELF .preinit_array entry (which runs before that
// constructor) does not help either: glibc then resets the environment to the one the process
// was started with. So an app that finds neither variable set sets GOMP_SPINCOUNT and executes
// itself again (same pid, arguments, descriptors), before any thread or file exists. A user who
// sets GOMP_SPINCOUNT or OMP_WAIT_POLICY keeps exactly what they set.
#include "omp_wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace sedrock::app {

void apply_omp_wait_policy(char** argv) {
  if (std::getenv("GOMP_SPINCOUNT") || std::getenv("OMP_WAIT_POLICY")) return;
  if (setenv("GOMP_SPINCOUNT", kOmpSpinCount, 0) != 0) return;
  execv("/proc/self/exe", argv);
  // Not reached unless exec failed (no /proc): run on with libgomp's default wait.
}

std::string omp_spin_policy() {
  if (const char* s = std::getenv("GOMP_SPINCOUNT")) return s;
  if (const char* p = std::getenv("OMP_WAIT_POLICY")) return std::string("OMP_WAIT_POLICY=") + p;
  return "libgomp default";
}

}  // namespace sedrock::app
