// How the apps' OpenMP threads wait (set before the OpenMP runtime starts).
#pragma once
#include <string>

namespace sedrock::app {

/// Makes this process run with GOMP_SPINCOUNT = kOmpSpinCount unless the user set GOMP_SPINCOUNT
/// or OMP_WAIT_POLICY: it sets the variable and executes itself again (libgomp reads it only at
/// start-up). Call first in main; every app does, through run_app (summary.hpp). Library code
/// and the fuzz harnesses never call it.
///
/// Why: libgomp's default lets an idle thread spin about 300,000 times (a few hundred µs here)
/// at every barrier and between parallel regions before it sleeps. A DEM step is a few hundred
/// µs with three such waits, so when two 2-thread runs share 2 cores each waiter spins through
/// the slice its partner needs: measured on SED3D (docs/reliability.md), each run became 5-9x
/// slower instead of 2x. 2,000 spins (a few µs) keep a run alone as fast (within this
/// machine's noise) and make a shared one slow down in proportion.
void apply_omp_wait_policy(char** argv);

/// The wait setting in effect, for summaries and benchmarks: GOMP_SPINCOUNT's value,
/// "OMP_WAIT_POLICY=..." or "libgomp default".
std::string omp_spin_policy();

/// The spin count the apps set (see apply_omp_wait_policy).
constexpr const char* kOmpSpinCount = "2000";

}  // namespace sedrock::app
