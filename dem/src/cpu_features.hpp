// Which vector forms of the pair loop this CPU runs (pair_scan.cpp, contact_batch.cpp); private
// to the dem library.
#pragma once

namespace sedrock::dem::detail {

/// Whether the CPU has the AVX-512 subsets the hand-written vector forms use (F, VL, BW, DQ) and
/// BMI2 and POPCNT; checked once.
inline bool cpu_has_avx512() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool yes = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                          __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
                          __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
  return yes;
#else
  return false;
#endif
}

}  // namespace sedrock::dem::detail
