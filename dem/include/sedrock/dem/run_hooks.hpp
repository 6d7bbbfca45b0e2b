// Hooks a protocol calls while it runs: progress (step, figure of merit, time left) and a
// periodic callback (checkpoints, snapshots). Libraries never print; apps decide.
#pragma once
#include <chrono>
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
  /// Also call `periodic` once this many wall-clock seconds have passed since its last call (or
  /// since the protocol's first step): a checkpoint interval that does not depend on the speed of
  /// the machine. 0: never. The step at which it fires varies from run to run, but a checkpoint
  /// never changes the state, so the results do not.
  double periodic_every_wall_s = 0;

  /// True when `periodic` is to be called after step `step` (and then restarts the wall clock).
  bool periodic_due(long step) const {
    if (!periodic) return false;
    bool due = periodic_every > 0 && step % periodic_every == 0;
    if (periodic_every_wall_s > 0) {
      const auto now = std::chrono::steady_clock::now();
      if (!clock_started_) {
        last_periodic_ = now;
        clock_started_ = true;
      } else if (std::chrono::duration<double>(now - last_periodic_).count() >= periodic_every_wall_s) {
        due = true;
      }
      if (due) last_periodic_ = now;
    }
    return due;
  }

 private:
  mutable std::chrono::steady_clock::time_point last_periodic_{};
  mutable bool clock_started_ = false;
};

}  // namespace sedrock::dem
