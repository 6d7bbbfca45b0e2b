// System's step (system.hpp, "running"): the Verlet list and the thread split, one force
// evaluation (its pair loop in system_force_pass.hpp), the statistics, and the integrator --
// velocity Verlet with the velocity-proportional damping of Eq. 10-11 applied implicitly.
#include "sedrock/dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "sedrock/dem/errors.hpp"
#include "system_checks.hpp"
#include "sedrock/dem/pair_scan.hpp"
#include "verlet_kernels.hpp"
#include "system_force_pass.hpp"

namespace sedrock::dem {

using detail::locally_damped;

void System::rebuild_list() {
  const bool sort = config_.sort_every_builds > 0 && (nlist_.builds % config_.sort_every_builds) == 0;
  nlist_.build(p_, config_.dimension, sort, [this](const std::vector<int>& perm) {
    walls_.permute_grains(perm);
    split_.permute_rows(perm);
  }, &bonds_, config_.threads, per_);
  walls_.build_candidates(p_, nlist_.skin, true);
  growth_since_build_ = 0;
}

int System::thread_count() const {
  return std::min(config_.threads, std::max(1, int(p_.size()) / 64));
}

void System::prepare_force_pass(int nt) {
  split_.update(nt, int(p_.size()), nlist_);
  scratch_.deferred.resize(std::size_t(nt));
  scratch_.breaks.resize(std::size_t(nt));
  scratch_.blocks.resize(std::size_t(nt));
  scratch_.packed = nullptr;
  if (pair_scan_packs(per_.any())) {
    scratch_.packed_storage.resize(4 * p_.size() + 4);
    const auto addr = reinterpret_cast<std::uintptr_t>(scratch_.packed_storage.data());
    scratch_.packed = scratch_.packed_storage.data() + ((32 - addr % 32) % 32) / sizeof(double);
  }
  scratch_.motion = nullptr;
  if (batch_geometry_packs()) {
    scratch_.motion_storage.resize(8 * p_.size() + 8);
    const auto addr = reinterpret_cast<std::uintptr_t>(scratch_.motion_storage.data());
    scratch_.motion = scratch_.motion_storage.data() + ((64 - addr % 64) % 64) / sizeof(double);
  }
  scratch_.stats.assign(std::size_t(nt), ForcePartial{});
  scratch_.walls.assign(std::size_t(nt) * walls_.size(), WallPartial{});
}

void System::compute_forces(bool second_kick) {
  const int nt = thread_count();
  prepare_force_pass(nt);
  const bool want = stats_wanted();
  ContactLaws::with(law_index_, [&](auto model) {
    if (per_.any()) {
#pragma omp parallel num_threads(nt)
      force_pass<decltype(model), true>(omp_get_thread_num(), nt, second_kick, want);
    } else {
#pragma omp parallel num_threads(nt)
      force_pass<decltype(model), false>(omp_get_thread_num(), nt, second_kick, want);
    }
  });
  finish_force_pass(nt, want);
}

bool System::stats_wanted() const {
  return stats_interval_ <= 1 || (step_ + 1) % stats_interval_ == 0 || !stats_valid_;
}

void System::close_rows(int nt, int lo, int hi, bool second_kick, bool want, ForcePartial& a) {
  // Called by every thread of the force pass's parallel region: the barrier binds to it.
  const double dt = dt_;
  const Vec3 g = g_;
  const bool two_d = config_.dimension == 2;
  const double* Mm = p_.m.data();
  const double* IMm = p_.inv_m.data();
  Vec3* Fo = p_.f.data();
  Vec3* To = p_.t.data();
  // Cross-range contributions to this thread's particles, in a fixed order (source thread,
  // then list order): deterministic at a given thread count.
#pragma omp barrier
  for (int t = 0; t < nt; ++t)
    for (const auto& d : scratch_.deferred[std::size_t(t)])
      if (d.j >= lo && d.j < hi) {
        Fo[d.j] += d.f;
        To[d.j] += d.t;
      }
  if (two_d)
    for (int i = lo; i < hi; ++i) {
      Fo[i].z() = 0;
      To[i].x() = To[i].y() = 0;
    }
  // Second half kick of step() with the implicit half of the drag:
  // v(n+1) = (v(n+1/2) + dt/2 F/m) / (1 + α dt/2), here while the forces are hot in cache.
  if (second_kick) {
    Vec3* V2 = p_.v.data();
    Vec3* W2 = p_.w.data();
    const double* II2 = p_.inv_I.data();
    const double half = 0.5 * dt, inv_post = 1.0 / (1.0 + alpha_ * half);
    const double inv_post_w = 1.0 / (1.0 + spin_alpha() * half);
    const double cl = config_.material.local_damping;
    if (cl > 0)
      for (int i = lo; i < hi; ++i) {
        V2[i] = (V2[i] + (half * IMm[i]) * locally_damped(Fo[i], V2[i], cl)) * inv_post;
        W2[i] = (W2[i] + (half * II2[i]) * locally_damped(To[i], W2[i], cl)) * inv_post_w;
      }
    else
      for (int i = lo; i < hi; ++i) {
        V2[i] = (V2[i] + (half * IMm[i]) * Fo[i]) * inv_post;
        W2[i] = (W2[i] + (half * II2[i]) * To[i]) * inv_post_w;
      }
  }
  // Unbalanced-force statistics of this thread's rows (their forces are final here).
  if (want) {
    for (int i = lo; i < hi; ++i) {
      const Vec3& f = Fo[i];
      // A grain that touches nothing carries exactly its weight (no contact term was added).
      // (In 2D the z component was zeroed; the weight has none.)
      if (f == Mm[i] * g && To[i].squaredNorm() == 0) ++a.floating;
      const double fu = f.norm();
      a.sum_u += fu;
      a.max_u = std::max(a.max_u, fu);
    }
  }
}

void System::finish_force_pass(int nt, bool want) {
  const int n = int(p_.size());
  // Bond breaks of this step, in thread order (deterministic), converted to SI.
  for (const auto& part : scratch_.breaks)
    for (BondBreakEvent e : part) {
      e.point_m *= L_;
      breaks_.push_back(e);
    }

  // Wall results: per-thread partial sums combined in thread order (deterministic).
  const std::size_t nw = walls_.size();
  double wall_sum = 0, wall_max = 0;
  long wall_nc = 0;
  for (std::size_t w = 0; w < nw; ++w) {
    Vec3 fsum = Vec3::Zero();
    int ncw = 0;
    double stiffness = 0;
    for (int t = 0; t < nt; ++t) {
      const WallPartial& wp = scratch_.walls[std::size_t(t) * nw + w];
      fsum += wp.force;
      ncw += wp.contacts;
      stiffness += wp.stiffness;
      wall_sum += wp.sum_abs;
      wall_max = std::max(wall_max, wp.max_abs);
    }
    walls_.planes[w].force = fsum;
    walls_.planes[w].contacts = ncw;
    walls_.planes[w].stiffness_sum = stiffness;
    wall_nc += ncw;
  }

  // Unbalanced-force and contact statistics: per-thread partials combined in thread order.
  if (!want) return;
  double sum_u = 0, max_u = 0;
  long floating = 0;
  StepStats st;
  double sum_c = wall_sum, max_c = wall_max, max_ov = 0;
  long nc = 0;
  for (const auto& a : scratch_.stats) {
    sum_u += a.sum_u;
    max_u = std::max(max_u, a.max_u);
    floating += a.floating;
    sum_c += a.sum_c;
    max_c = std::max(max_c, a.max_c);
    max_ov = std::max(max_ov, a.max_ov);
    nc += a.nc;
  }
  st.contacts = nc;
  st.floating = floating;
  st.wall_contacts = wall_nc;
  st.mean_unbalanced_N = n > 0 ? sum_u / n * F_ : 0;
  st.max_unbalanced_N = max_u * F_;
  st.mean_contact_N = (nc + wall_nc) > 0 ? sum_c / double(nc + wall_nc) * F_ : 0;
  st.max_contact_N = max_c * F_;
  st.max_overlap_m = max_ov * L_;
  stats_ = st;
  stats_valid_ = true;
}

void System::refresh_forces() {
  if (!initialized_) {
    initialize();  // a first evaluation, with the bonds
  } else {
    const double keep = dt_;
    dt_ = 0;  // no history advances: shear += v_t · 0
    nlist_.build(p_, config_.dimension, false, {}, &bonds_, config_.threads, per_);
    walls_.build_candidates(p_, nlist_.skin, true);
    compute_forces(false);
    dt_ = keep;
  }
  forces_stale_ = false;
}

void System::step() {
  if (!initialized_) initialize();
  if (forces_stale_) refresh_forces();
  ContactLaws::with(law_index_, [&](auto model) {
    if (per_.any()) step_with<decltype(model), true>();
    else step_with<decltype(model), false>();
  });
}

template <class Model, bool Periodic>
void System::step_with() {
  // One parallel region per step: the first half kick and drift, the Verlet decision (one
  // thread), then the forces and the closing half kick. Only a step that rebuilds the list leaves
  // the region for the build (itself parallel) and opens a second one for the forces.
  const double dt = dt_, half = 0.5 * dt_;
  const double damp_pre = 1.0 - alpha_ * half;  // explicit half of the drag (Crank-Nicolson)
  const double damp_pre_w = 1.0 - spin_alpha() * half;  // the same on the spin (material.spin_drag)
  const bool two_d = config_.dimension == 2;
  const int nt = thread_count();
  prepare_force_pass(nt);  // the split of the last build; a rebuild below redraws it
  const bool want = stats_wanted();
  // First half kick and drift: v(n+1/2) = v(n)(1 - α dt/2) + dt/2 F/m ; x += dt v(n+1/2)
  // Raw pointers hoisted out of the loops: the compiler cannot prove the vectors do not alias.
  Vec3* __restrict X = p_.x.data();
  Vec3* __restrict V = p_.v.data();
  Vec3* __restrict W = p_.w.data();
  const Vec3* __restrict F = p_.f.data();
  const Vec3* __restrict T = p_.t.data();
  const double* __restrict IM = p_.inv_m.data();
  const double* __restrict II = p_.inv_I.data();
  // The Verlet-list check (largest displacement since the last build) rides along.
  const bool have_ref = nlist_.ref_x.size() == p_.size();
  const Vec3* __restrict REF = have_ref ? nlist_.ref_x.data() : nullptr;
  const double cl = config_.material.local_damping;
  const double* __restrict RAD = p_.r.data();
  double* __restrict XR = scratch_.packed;  // the vector scan's (x, y, z, R), written with the drift
  double* __restrict MO = scratch_.motion;  // the batch geometry's (v, R, ω, 1/m), the same
  std::vector<double> worst_t(std::size_t(nt), have_ref ? 0.0 : 1e300);
  std::vector<long> nonfinite_t(std::size_t(nt), 0);  // a NaN displacement would vanish from the max
  long nonfinite = 0;
  bool rebuild = false;
  const bool fast_drift = cl == 0 && !two_d && REF;
  scratch_.forces_zeroed = fast_drift;  // the force pass below need not zero them again
#pragma omp parallel num_threads(nt)
  {
    const int tid = omp_get_thread_num();
    const int lo = split_.bounds[std::size_t(tid)], hi = split_.bounds[std::size_t(tid) + 1];
    double worst = worst_t[std::size_t(tid)];
    long bad = 0;
    if (fast_drift) {
      // The common case as one vector loop (verlet_kernels.hpp), which also zeroes the forces.
      const detail::DriftArrays arr{X[0].data(), V[0].data(), W[0].data(), p_.f[0].data(), p_.t[0].data(), IM, II,
                                    RAD, REF[0].data(), XR, MO};
      const detail::DriftFound found = detail::drift_rows(arr, lo, hi, dt, half, damp_pre, damp_pre_w, worst);
      worst = found.worst_d2;
      bad = found.nonfinite;
    } else {
      for (int i = lo; i < hi; ++i) {
        if (cl > 0) {
          V[i] = V[i] * damp_pre + (half * IM[i]) * locally_damped(F[i], V[i], cl);
          W[i] = W[i] * damp_pre_w + (half * II[i]) * locally_damped(T[i], W[i], cl);
        } else {
          V[i] = V[i] * damp_pre + (half * IM[i]) * F[i];
          W[i] = W[i] * damp_pre_w + (half * II[i]) * T[i];
        }
        if (two_d) {
          V[i].z() = 0;
          W[i].x() = W[i].y() = 0;
        }
        X[i] += dt * V[i];
        if (XR) pack_grain(XR, i, X[i], RAD[i]);
        if (MO) pack_motion(MO, i, V[i], RAD[i], W[i], IM[i]);
        if (REF) {
          const double d2 = (X[i] - REF[i]).squaredNorm();
          if (!(d2 < 1e300)) ++bad;
          worst = std::max(worst, d2);
        }
      }
    }
    worst_t[std::size_t(tid)] = worst;
    nonfinite_t[std::size_t(tid)] = bad;
#pragma omp barrier
#pragma omp single
    {
      double w = 0;
      for (int t = 0; t < nt; ++t) {
        w = std::max(w, worst_t[std::size_t(t)]);
        nonfinite += nonfinite_t[std::size_t(t)];
      }
      if (nonfinite == 0) {
        walls_.advance(dt_, law_index_);
        const bool moved = growth_since_build_ > 0 ? std::sqrt(w) + growth_since_build_ > 0.5 * nlist_.skin
                                                   : w > 0.25 * nlist_.skin * nlist_.skin;
        rebuild = moved || walls_.moved_too_far(nlist_.skin);
        if (!rebuild && walls_.candidates.size() != walls_.size()) walls_.build_candidates(p_, nlist_.skin, false);
        scratch_.packed_fresh = !rebuild;  // the drift packed every grain (a rebuild may reorder them)
      }
    }  // implicit barrier: every thread sees `rebuild` and `nonfinite`
    if (nonfinite == 0 && !rebuild) force_pass<Model, Periodic>(tid, nt, /*second_kick=*/true, want);
  }
  scratch_.packed_fresh = false;
  if (nonfinite > 0) {
    scratch_.forces_zeroed = false;
    throw SimulationError("the state is no longer finite at step " + std::to_string(step_) + ": " +
                          std::to_string(nonfinite) + " grains moved to NaN or infinity (a time step far above the "
                          "stability limit " + critical_dt_rule() + " = " + format_g(critical_dt_s()) + " s? dt = " +
                          format_g(config_.dt_s) + " s)");
  }
  if (rebuild) {
    rebuild_list();
    prepare_force_pass(nt);
#pragma omp parallel num_threads(nt)
    force_pass<Model, Periodic>(omp_get_thread_num(), nt, /*second_kick=*/true, want);
  }
  scratch_.forces_zeroed = false;
  finish_force_pass(nt, want);
  ++step_;
  time_ += dt;
  walls_.update_areas();
}

void System::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

}  // namespace sedrock::dem
