// Hooks a protocol calls while it runs: progress (step, figure of merit, time left) and a
// periodic callback (checkpoints, snapshots). Libraries never print; apps decide.
#pragma once
#include <functional>

namespace sedrock::dem {

class System;

struct Progress {
  long step = 0;             ///< steps taken so far (whole run)
  double figure = 0;         ///< the protocol's figure of merit (ratio, reduction, ...)
  double target = 0;         ///< the value at which it stops
  double elapsed_s = 0;      ///< wall-clock seconds in this call
  double eta_s = -1;         ///< estimated wall seconds left (-1 unknown)
};

struct RunHooks {
  std::function<void(const Progress&)> progress;  ///< called every `progress_every` steps
  long progress_every = 2000;
  std::function<void(System&)> periodic;          ///< called every `periodic_every` steps
  long periodic_every = 0;                        ///< 0: never
};

}  // namespace sedrock::dem
