// The force pass of System (system.hpp): the pair loop over the Verlet list, a bonded pair, the
// grain-wall contacts. Member templates of one contact law (`Model`, contact_models.hpp) and of
// periodicity, included by system_step.cpp alone, which instantiates them per law.
#pragma once
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "sedrock/dem/contact_batch.hpp"
#include "sedrock/dem/pair_scan.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::dem {

template <class Model>
[[gnu::noinline]] System::PairResult System::bonded_pair(int i, int j, int k, const Vec3& d, double d2, const typename Model::Params& law,
                                       const ContactParams& bond_law, std::vector<BondBreakEvent>& broke) {
  // An intact bond (pair_kind::Bonded), whatever the distance: the bond law, a cement bond's
  // contact beside it, and the break if it breaks (the pair's kind and history change with it).
  const double dt = dt_;
  const Vec3* Vv = p_.v.data();
  const Vec3* W = p_.w.data();
  const double* R = p_.r.data();
  const double* IMm = p_.inv_m.data();
  const int* TG = p_.tag.data();
  Vec3* sh = nlist_.shear.data();
  unsigned char* touch = nlist_.touching.data();
  const Vec3 xi = p_.x[std::size_t(i)];
  const double ri = R[i], rs = ri + R[j];
  const int b = nlist_.bond_of[std::size_t(k)];
      const double dist = std::sqrt(d2);
    const Vec3 nrm = d * (1.0 / dist);
    const double overlap = rs - dist;
    // Lever arms to the contact point midway through the overlap (or gap): a rigid
    // rotation of the pair then gives no relative velocity.
    const double ai = ri - 0.5 * overlap, aj = R[j] - 0.5 * overlap;
    const Vec3 vrel = Vv[j] - Vv[i] - (ai * W[i] + aj * W[j]).cross(nrm);
    const double meff = bond_law.gamma_n != 0 || Model::needs_mass(law) ? 1.0 / (IMm[i] + IMm[j]) : 0.0;
    const double sgn = TG[i] < TG[j] ? 1.0 : -1.0;  // the bond's frame runs from the lower tag
    const BondConstants& bc = bonds_.constants[std::size_t(b)];
    Vec3 sb = sgn * bonds_.shear[std::size_t(b)];
    BondForce bf;
    Vec3 contact_f = Vec3::Zero(), sc = Vec3::Zero();
    double ov_contact = 0;
    if (bc.kn > 0) {
      // A cement bond: the pair's frictional contact beyond its force-free overlap, and the
      // bond's parallel springs beside it.
      ov_contact = overlap - bc.contact_ref;
      if (ov_contact > 0) {
        sc = sgn * bonds_.contact_shear[std::size_t(b)];
        contact_f = Model::eval(PairGeometry{nrm, ov_contact, ri * R[j] / rs, vrel, meff}, sc, dt, law).force_on_b;
      }
      bonds_.contact_shear[std::size_t(b)] = sgn * sc;
      bf = cement_bond(nrm, overlap, vrel, sb, dt, bond_law, bc, bonds_unbreakable_);
      bf.force_on_b += contact_f;
    } else {
      bf = contact_bond(nrm, overlap, vrel, sb, meff, dt, bond_law, bc, bonds_unbreakable_);
    }
    bonds_.shear[std::size_t(b)] = sgn * sb;
    if (bf.broke != BondBreak::None) {
      bonds_.state[std::size_t(b)] = static_cast<unsigned char>(
          bf.broke == BondBreak::Tension ? BondState::BrokenTension : BondState::BrokenShear);
      bonds_.break_step[std::size_t(b)] = step_ + 1;
      if (bc.contact_ref > 0) {
        touch[k] = pair_kind::CementContact;  // keeps its listing and force-free overlap
      } else if (bc.kn > 0) {
        touch[k] = ov_contact > 0 ? pair_kind::Contact : pair_kind::Apart;  // goes on as an ordinary contact
        sh[k] = ov_contact > 0 ? sc : Vec3::Zero();
      } else {
        // The pair goes on as an ordinary contact, from the capped shear after a shear break.
        const bool touching_now = bf.broke == BondBreak::Shear && overlap > 0;
        touch[k] = touching_now ? pair_kind::Contact : pair_kind::Apart;
        sh[k] = touching_now ? sb : Vec3::Zero();
      }
      broke.push_back(BondBreakEvent{b, step_ + 1, xi + ai * nrm, sgn * nrm, bf.broke});
    }
  return PairResult{bf.force_on_b, nrm, ai, aj, overlap};
}

template <class Model>
[[gnu::noinline]] bool System::cement_contact_pair(int i, int j, int k, const Vec3& d, double d2,
                                                   const typename Model::Params& law, PairResult& out) {
  // A broken (or pending) cement bond's contact (pair_kind::CementContact): an ordinary contact on
  // the overlap beyond its force-free one, its history in the bond's contact slot (frame from the
  // lower tag). False while the pair does not press beyond that overlap (its history forgotten).
  const Vec3* Vv = p_.v.data();
  const Vec3* W = p_.w.data();
  const double* R = p_.r.data();
  const double* IMm = p_.inv_m.data();
  const int* TG = p_.tag.data();
  const double ri = R[i], rs = ri + R[j];
  const int b = nlist_.bond_of[std::size_t(k)];
  const double dist = std::sqrt(d2);
  const double overlap = rs - dist - bonds_.constants[std::size_t(b)].contact_ref;
  if (overlap <= 0) {
    bonds_.contact_shear[std::size_t(b)].setZero();
    return false;
  }
  const Vec3 nrm = d * (1.0 / dist);
  const double ai = ri - 0.5 * (rs - dist), aj = R[j] - 0.5 * (rs - dist);
  const Vec3 vrel = Vv[j] - Vv[i] - (ai * W[i] + aj * W[j]).cross(nrm);
  const double meff = Model::needs_mass(law) ? 1.0 / (IMm[i] + IMm[j]) : 0.0;
  const double sgn = TG[i] < TG[j] ? 1.0 : -1.0;
  Vec3 sb = sgn * bonds_.contact_shear[std::size_t(b)];
  const ContactForce cf = Model::eval(PairGeometry{nrm, overlap, ri * R[j] / rs, vrel, meff}, sb, dt_, law);
  bonds_.contact_shear[std::size_t(b)] = sgn * sb;
  out = PairResult{cf.force_on_b, nrm, ai, aj, overlap};
  return true;
}

template <class Model>
void System::wall_pass(int tid, int lo, int hi, bool want) {
  // Each grain of this thread's rows against each plane, under the contact law's wall constants:
  // a wall's touching grains in a ContactBatch (the law's vector loop over them), then their
  // forces applied in candidate order, as a grain-by-grain loop sums them.
  using P = typename Model::Params;
  const double dt = dt_;
  const std::size_t nw_par = walls_.size();
  const Vec3* X = p_.x.data();
  const Vec3* Vv = p_.v.data();
  const Vec3* W = p_.w.data();
  const double* R = p_.r.data();
  const double* Mm = p_.m.data();
  Vec3* Fo = p_.f.data();
  Vec3* To = p_.t.data();
  ContactBatch& batch = scratch_.blocks[std::size_t(tid)].batch;
  for (std::size_t w = 0; w < nw_par; ++w) {
    const Wall& wl = walls_.planes[w];
    const P& wlaw = std::get<P>(wl.contact);
    Vec3* wsh = walls_.shear[w].data();
    const std::vector<int>& cand = walls_.candidates[w];
    WallPartial wp;
    auto first = std::lower_bound(cand.begin(), cand.end(), lo);
    auto last = std::lower_bound(first, cand.end(), hi);
    batch.reserve(int(last - first));
    const Vec3 nrm = -wl.normal;  // from the grain (A) to the wall (B)
    int n = 0;
    for (auto it = first; it != last; ++it) {
      const int i = *it;
      const double sdist = (X[i] - wl.point).dot(wl.normal);
      const double ri = R[i];
      if (sdist >= ri) {
        wsh[i].setZero();
        continue;
      }
      const Vec3 vrel = wl.velocity - Vv[i] - (ri * W[i]).cross(nrm);
      batch.a()[n] = batch.b()[n] = batch.slot()[n] = i;  // the wall's history is per grain
      batch[ContactBatch::Nx][n] = nrm.x(), batch[ContactBatch::Ny][n] = nrm.y(), batch[ContactBatch::Nz][n] = nrm.z();
      batch[ContactBatch::Overlap][n] = ri - sdist;
      batch[ContactBatch::Reff][n] = ri;
      batch[ContactBatch::VRx][n] = vrel.x(), batch[ContactBatch::VRy][n] = vrel.y(), batch[ContactBatch::VRz][n] = vrel.z();
      batch[ContactBatch::Meff][n] = Mm[i];
      ++n;
    }
    batch.set_count(n);
    eval_contact_batch<Model>(batch, wsh, dt, wlaw);
    for (int c = 0; c < n; ++c) {
      const int i = batch.a()[c];
      const double ri = R[i], overlap = batch[ContactBatch::Overlap][c];
      wsh[i] = batch.shear(c);
      const Vec3 F = batch.force(c);
      Fo[i] -= F;
      To[i] += ri * (-nrm.cross(F));
      wp.force += F;
      ++wp.contacts;
      wp.stiffness += Model::tangent_stiffness(wlaw, overlap, ri);
      if (want) {
        const double fm = F.norm();
        wp.sum_abs += fm;
        wp.max_abs = std::max(wp.max_abs, fm);
      }
    }
    scratch_.walls[std::size_t(tid) * nw_par + w] = wp;
  }
}

template <class Model, bool Periodic>
void System::force_pass(int tid, int nt, bool second_kick, bool want) {
  // Called by every thread of a parallel region (the barriers below bind to it).
  using P = typename Model::Params;
  const P law = std::get<P>(law_);  // the contact law's constants
  const int lo = split_.bounds[std::size_t(tid)], hi = split_.bounds[std::size_t(tid) + 1];
  if (!scratch_.forces_zeroed)  // else the drift of this step zeroed them
    for (int i = lo; i < hi; ++i) {
      p_.f[std::size_t(i)].setZero();
      p_.t[std::size_t(i)].setZero();
    }
  scratch_.deferred[std::size_t(tid)].clear();
  scratch_.breaks[std::size_t(tid)].clear();
  // No barrier here: a thread writes the forces of its own rows only (a pair whose other grain
  // belongs to another thread is deferred), so no thread can see another's zeroing half done.
  // Periodic runs: the partner's image shift per pair (compiled out of walled runs).
  std::array<Vec3, 27> S{};
  if constexpr (Periodic)
    for (int c = 0; c < 27; ++c) S[std::size_t(c)] = per_.shift(c);
  PairScanInput scan_in{nlist_.offsets.data(), nlist_.partners.data(), nlist_.touching.data(), p_.x.data(),
                        p_.r.data(), nullptr, nullptr};
  if constexpr (Periodic) {
    scan_in.image = nlist_.image.data();
    scan_in.shifts = S.data();
  }
  // The vector scan's (x, y, z, R) and the batch geometry's (v, R, ω, 1/m) of every grain, where
  // they are used: written by the drift of a step, else here, each thread its own rows.
  double* xr = scratch_.packed;
  double* mo = scratch_.motion;
  if ((xr || mo) && !scratch_.packed_fresh) {
    for (int i = lo; i < hi; ++i) {
      const std::size_t u = std::size_t(i);
      if (xr) pack_grain(xr, i, p_.x[u], p_.r[u]);
      if (mo) pack_motion(mo, i, p_.v[u], p_.r[u], p_.w[u], p_.inv_m[u]);
    }
#pragma omp barrier
  }
  scan_in.xr = xr;
  // The rows in blocks: a scan of the block's listed pairs (the distance test, the pair kinds)
  // lists its touching pairs in a ContactBatch, whose geometry and law run as vector loops; then
  // the block's pairs are applied in list order, bonds and cement contacts evaluated in turn, so
  // that every force sums in the order of a pair-by-pair loop.
  ForcePartial a;
  const int* off = nlist_.offsets.data();
  PairBlock& block = scratch_.blocks[std::size_t(tid)];
  for (int i0 = lo; i0 < hi;) {
    // The block: rows from i0 while their listed pairs fit the batch (at least one row).
    int i1 = i0 + 1;
    while (i1 < hi && off[i1 + 1] - off[i0] <= kBatchPairs) ++i1;
    block.reserve(std::max(off[i1] - off[i0], kBatchPairs), i1 - i0);
    evaluate_block<Model>(scan_in, i0, i1, law, block);
    apply_block<Model, Periodic>(tid, i0, i1, law, block, S.data(), want, a);
    i0 = i1;
  }
  wall_pass<Model>(tid, lo, hi, want);
  close_rows(nt, lo, hi, second_kick, want, a);
  scratch_.stats[std::size_t(tid)] = a;
}

template <class Model>
void System::evaluate_block(const PairScanInput& scan_in, int i0, int i1, const typename Model::Params& law,
                            PairBlock& block) {
  // The scan of rows [i0, i1) into the block's batch, then the batch's contacts: geometry, law,
  // torques, and the histories back to the list.
  ContactBatch& batch = block.batch;
  PairScanOutput scan;
  scan.events = block.events.data();
  scan.row_end = block.row_events.data();
  scan.touching = batch.slot();
  scan.touching_row = batch.a();
  scan.touching_partner = batch.b();
  scan.dx = batch[ContactBatch::Dx];
  scan.dy = batch[ContactBatch::Dy];
  scan.dz = batch[ContactBatch::Dz];
  scan.d2 = batch[ContactBatch::D2];
  scan_pair_rows(scan_in, i0, i1, scan);
  batch.set_count(scan.n_touching);
  block.n_events = scan.n_events;
  Vec3* sh = nlist_.shear.data();
  unsigned char* touch = nlist_.touching.data();
  const int* slot = batch.slot();
  for (int c = 0; c < batch.count(); ++c) {
    const int k = slot[c];
    if (touch[k] == pair_kind::Apart) {  // a new contact: no tangential history yet
      sh[k].setZero();
      touch[k] = pair_kind::Contact;
    }
  }
  batch_pair_geometry(batch, PairSources{p_.v.data(), p_.w.data(), p_.r.data(), p_.inv_m.data(), scratch_.motion},
                      Model::needs_mass(law));
  eval_contact_batch<Model>(batch, sh, dt_, law);
  batch_torques(batch);
  for (int c = 0; c < batch.count(); ++c) sh[slot[c]] = batch.shear(c);
}

template <class Model, bool Periodic>
void System::apply_block(int tid, int i0, int i1, const typename Model::Params& law, const PairBlock& block,
                         const Vec3* S, bool want, ForcePartial& a) {
  // The forces of rows [i0, i1) in list order: the batch's contacts, and each bond and cement
  // contact evaluated in its turn; each row's sums and its body force (Eq. 13: C m̄ ĝ).
  const int lo = split_.bounds[std::size_t(tid)], hi = split_.bounds[std::size_t(tid) + 1];
  const ContactBatch& batch = block.batch;
  const int* ev = block.events.data();
  const int* row_end = block.row_events.data();
  auto& defer = scratch_.deferred[std::size_t(tid)];
  auto& broke = scratch_.breaks[std::size_t(tid)];
  const ContactParams bond_law = bond_law_;  // the contact bonds' springs and dashpots
  const Vec3 g = g_;
  const Vec3* X = p_.x.data();
  const double* Mm = p_.m.data();
  Vec3* Fo = p_.f.data();
  Vec3* To = p_.t.data();
  const int* part = nlist_.partners.data();
  const unsigned char* touch = nlist_.touching.data();
  [[maybe_unused]] const unsigned char* IMG = nlist_.image.data();
  if (!want && block.n_events == batch.count()) {
    // Only touching pairs in this block (no bond, no cement contact): the same sums, in the same
    // order, without the event list.
    const int* B = batch.b();
    const double *fx = batch[ContactBatch::Fx], *fy = batch[ContactBatch::Fy], *fz = batch[ContactBatch::Fz];
    const double *tax = batch[ContactBatch::TAx], *tay = batch[ContactBatch::TAy], *taz = batch[ContactBatch::TAz];
    const double *tbx = batch[ContactBatch::TBx], *tby = batch[ContactBatch::TBy], *tbz = batch[ContactBatch::TBz];
    int* row_contacts = split_.row_contacts.data();
    int c = 0;
    for (int i = i0; i < i1; ++i) {
      double f0 = 0, f1 = 0, f2 = 0, t0 = 0, t1 = 0, t2 = 0;
      const int c_end = row_end[i - i0];
      row_contacts[i] = c_end - c;
      for (; c < c_end; ++c) {
        const int j = B[c];
        __builtin_prefetch(Fo + B[c + 8], 1);  // B has room for 8 more (what lies there is only a hint)
        __builtin_prefetch(To + B[c + 8], 1);
        const double F0 = fx[c], F1 = fy[c], F2 = fz[c];
        f0 -= F0, f1 -= F1, f2 -= F2;
        t0 += tax[c], t1 += tay[c], t2 += taz[c];
        if (j >= lo && j < hi) {
          double* fj = Fo[j].data();
          double* tj = To[j].data();
          fj[0] += F0, fj[1] += F1, fj[2] += F2;
          tj[0] += tbx[c], tj[1] += tby[c], tj[2] += tbz[c];
        } else {
          defer.push_back(Deferred{j, Vec3(F0, F1, F2), Vec3(tbx[c], tby[c], tbz[c])});
        }
      }
      const double mi = Mm[i];
      double* fi = Fo[i].data();
      double* ti = To[i].data();
      // Fo[i] += fi + m g, To[i] += ti, component by component as Eigen does it
      fi[0] += f0 + mi * g.x(), fi[1] += f1 + mi * g.y(), fi[2] += f2 + mi * g.z();
      ti[0] += t0, ti[1] += t1, ti[2] += t2;
    }
    return;
  }
  int e = 0, c = 0;
  for (int i = i0; i < i1; ++i) {
    const Vec3 xi = X[i];
    Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
    int contacts_i = 0;
    // A pair's force F on j and its torques on i and j, accumulated on both grains (j's
    // deferred when another thread owns it), and counted in the step statistics.
    auto apply_forces = [&](int j, const Vec3& F, const Vec3& ti_add, const Vec3& tj_add, double overlap) {
      fi -= F;
      ti += ti_add;
      if (j >= lo && j < hi) {
        Fo[j] += F;
        To[j] += tj_add;
      } else {
        defer.push_back(Deferred{j, F, tj_add});
      }
      ++contacts_i;
      if (want) {
        const double fm = F.norm();
        a.sum_c += fm;
        a.max_c = std::max(a.max_c, fm);
        a.max_ov = std::max(a.max_ov, overlap);
        ++a.nc;
      }
    };
    // The same from the lever arms ai, aj to the contact point.
    auto apply_pair = [&](int j, const PairResult& pr) {
      const Vec3 tq = -pr.nrm.cross(pr.force);  // torque per lever arm: on i (ai n) x (-F); on j (-aj n) x F
      apply_forces(j, pr.force, pr.ai * tq, pr.aj * tq, pr.overlap);
    };
    for (const int e_end = row_end[i - i0]; e < e_end; ++e) {
      const int k = ev[e];
      if (touch[k] == pair_kind::Contact) {
        apply_forces(batch.b()[c], batch.force(c), batch.torque_a(c), batch.torque_b(c), batch[ContactBatch::Overlap][c]);
        ++c;
        continue;
      }
      const int j = part[k];
      Vec3 d = X[j] - xi;
      if constexpr (Periodic) d += S[IMG[k]];
      const double d2 = d.squaredNorm();
      if (touch[k] == pair_kind::Bonded) {  // evaluated whatever the distance (it may be in tension)
        apply_pair(j, bonded_pair<Model>(i, j, k, d, d2, law, bond_law, broke));
        continue;
      }
      PairResult pr;  // a cement contact
      if (cement_contact_pair<Model>(i, j, k, d, d2, law, pr)) apply_pair(j, pr);
    }
    Fo[i] += fi + Mm[i] * g;  // body force (Eq. 13: C m̄ ĝ) added here, in parallel
    split_.row_contacts[std::size_t(i)] = contacts_i;
    To[i] += ti;
  }
}

}  // namespace sedrock::dem
