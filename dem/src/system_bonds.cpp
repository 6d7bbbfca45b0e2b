// System's bonds (system.hpp, "bonds (paper Sec. IV)"): adding them, their strengths and areas,
// cementing pending ones, and the breaks they record. The bond laws themselves: bond_law.hpp.
#include "sedrock/dem/system.hpp"

#include <algorithm>
#include <cmath>

#include "sedrock/dem/errors.hpp"
#include "system_checks.hpp"

namespace sedrock::dem {

using detail::require_finite_nonneg;
using detail::require_finite_positive;

double System::bond_area_m2(int b) const {
  const double a = bonds_.constants.at(std::size_t(b)).area;  // solver units: L² (3D) or L·(t/L) (2D)
  return a * L_ * L_;
}

void System::set_contact_bond_areas() {
  std::vector<double> r_by_tag(p_.size(), 0);
  for (std::size_t i = 0; i < p_.size(); ++i) r_by_tag[std::size_t(p_.tag[i])] = p_.r[i];
  const double t = config_.disk_thickness_m / L_;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    const double rmin = std::min(r_by_tag[std::size_t(bonds_.tag_a[b])], r_by_tag[std::size_t(bonds_.tag_b[b])]);
    bonds_.constants[b].area = config_.dimension == 2 ? 2 * rmin * t : M_PI * rmin * rmin;
  }
}

std::int64_t System::bond_grain_id(int b, int which) const {
  const int t = which == 0 ? bonds_.tag_a.at(std::size_t(b)) : bonds_.tag_b.at(std::size_t(b));
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.tag[i] == t) return p_.id[i];
  return -1;
}

int System::add_bond(int i, int j, double sc_pa, double ss_pa) {
  BondSpec b;
  b.normal_strength_pa = sc_pa;
  b.shear_strength_pa = ss_pa;
  return add_bond(i, j, b);
}

int System::add_bond(int i, int j, const BondSpec& spec) {
  if (!initialized_) initialize();
  const int n = int(p_.size());
  if (i < 0 || j < 0 || i >= n || j >= n || i == j)
    throw InputError("add_bond: grain indices " + std::to_string(i) + ", " + std::to_string(j) + " are not a pair");
  require_finite_positive(spec.normal_strength_pa, "normal_strength_pa");
  require_finite_positive(spec.shear_strength_pa, "shear_strength_pa");
  require_finite_nonneg(spec.area_m2, "bond area_m2");
  require_finite_nonneg(spec.kn_N_m, "bond kn_N_m");
  require_finite_nonneg(spec.kt_N_m, "bond kt_N_m");
  int ta = p_.tag[std::size_t(i)], tb = p_.tag[std::size_t(j)];
  if (ta > tb) std::swap(ta, tb);
  const auto key_of = [](int a, int b) { return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b); };
  if (bond_keys_.size() != bonds_.size()) {
    bond_keys_.clear();
    for (std::size_t b = 0; b < bonds_.size(); ++b) bond_keys_.insert(key_of(bonds_.tag_a[b], bonds_.tag_b[b]));
  }
  if (bond_keys_.count(key_of(ta, tb)))
    throw InputError("add_bond: grains " + std::to_string(p_.id[std::size_t(i)]) + " and " +
                     std::to_string(p_.id[std::size_t(j)]) + " are bonded already");
  const double ri = p_.r[std::size_t(i)], rj = p_.r[std::size_t(j)];
  const double overlap = ri + rj - min_image(p_.x[std::size_t(j)] - p_.x[std::size_t(i)]).norm();
  const double rmin = std::min(ri, rj);  // solver units
  const double area = spec.area_m2 > 0 ? spec.area_m2 / (L_ * L_)
                      : config_.dimension == 2 ? 2 * rmin * (config_.disk_thickness_m / L_) : M_PI * rmin * rmin;
  const double stress_unit = F_ / (L_ * L_);
  BondConstants k;
  k.normal_strength_force = spec.normal_strength_pa / stress_unit * area;
  k.shear_strength_force = spec.shear_strength_pa / stress_unit * area;
  if (spec.pending && !(spec.kn_N_m > 0))
    throw InputError("add_bond: only a cement bond (its own kn_N_m > 0) can be pending");
  if ((spec.force_free || spec.pending) && !(spec.kn_N_m > 0))
    throw InputError("add_bond: a force-free bond must be a cement bond (its own kn_N_m > 0)");
  k.overlap_ref = spec.force_free ? overlap : std::min(overlap, 0.0);
  k.contact_ref = spec.force_free ? std::max(overlap, 0.0) : 0.0;
  if (spec.force_free && overlap > 0) forces_stale_ = true;  // its contact force of the last pass is gone
  k.area = area;
  k.kn = spec.kn_N_m / scales_.stiffness_N_m;
  k.kt = spec.kt_N_m / scales_.stiffness_N_m;
  bonds_.tag_a.push_back(ta);
  bonds_.tag_b.push_back(tb);
  bonds_.constants.push_back(k);
  bonds_.shear.push_back(Vec3::Zero());
  bonds_.contact_shear.push_back(Vec3::Zero());
  bonds_.state.push_back(static_cast<unsigned char>(spec.pending ? BondState::Pending : BondState::Intact));
  bonds_.break_step.push_back(-1);
  bond_keys_.insert(key_of(ta, tb));
  nlist_.ref_x.clear();  // rebuild: the new bond must be mapped to its pair
  return int(bonds_.size()) - 1;
}

void System::set_bond_strengths(int b, double normal_strength_pa, double shear_strength_pa) {
  if (b < 0 || std::size_t(b) >= bonds_.size())
    throw InputError("set_bond_strengths: bond " + std::to_string(b) + " out of range (" +
                     std::to_string(bonds_.size()) + " bonds)");
  require_finite_positive(normal_strength_pa, "normal_strength_pa");
  require_finite_positive(shear_strength_pa, "shear_strength_pa");
  const double stress_unit = F_ / (L_ * L_);
  BondConstants& k = bonds_.constants[std::size_t(b)];
  k.normal_strength_force = normal_strength_pa / stress_unit * k.area;
  k.shear_strength_force = shear_strength_pa / stress_unit * k.area;
}

long System::cement_pending_bonds() {
  std::vector<int> index_of_tag(p_.size(), -1);
  for (std::size_t i = 0; i < p_.size(); ++i) index_of_tag[std::size_t(p_.tag[i])] = int(i);
  long n = 0;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    if (bonds_.state[b] != static_cast<unsigned char>(BondState::Pending)) continue;
    const std::size_t i = std::size_t(index_of_tag[std::size_t(bonds_.tag_a[b])]);
    const std::size_t j = std::size_t(index_of_tag[std::size_t(bonds_.tag_b[b])]);
    bonds_.constants[b].overlap_ref = p_.r[i] + p_.r[j] - min_image(p_.x[j] - p_.x[i]).norm();
    bonds_.shear[b].setZero();  // the bond's springs start unloaded; the contact keeps its history
    bonds_.state[b] = static_cast<unsigned char>(BondState::Intact);
    ++n;
  }
  if (n) nlist_.ref_x.clear();  // rebuild: the bonds are evaluated as intact from the next step
  return n;
}

std::vector<std::pair<int, int>> System::pairs_within_gap(double gap_m) {
  if (!initialized_) initialize();
  require_finite_nonneg(gap_m, "bonding gap");
  const double gap = gap_m / L_;
  std::vector<std::pair<int, int>> out;
  const int n = int(p_.size());
  if (gap < nlist_.skin) {
    // A fresh list (no reordering: the indices returned stay valid) holds every pair within
    // r_i + r_j + skin.
    nlist_.build(p_, config_.dimension, false, {}, &bonds_, config_.threads, per_);
    walls_.build_candidates(p_, nlist_.skin, true);
    for (int i = 0; i < n; ++i)
      for (int k = nlist_.offsets[std::size_t(i)]; k < nlist_.offsets[std::size_t(i) + 1]; ++k) {
        const int j = nlist_.partners[std::size_t(k)];
        const double cut = p_.r[std::size_t(i)] + p_.r[std::size_t(j)] + gap;
        if (pair_vector(std::size_t(i), k).squaredNorm() < cut * cut) out.emplace_back(std::min(i, j), std::max(i, j));
      }
  } else {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double cut = p_.r[std::size_t(i)] + p_.r[std::size_t(j)] + gap;
        if (min_image(p_.x[std::size_t(j)] - p_.x[std::size_t(i)]).squaredNorm() < cut * cut) out.emplace_back(i, j);
      }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<BondBreakEvent> System::take_bond_breaks() {
  std::vector<BondBreakEvent> out;
  out.swap(breaks_);
  return out;
}

}  // namespace sedrock::dem
