// System's set-up, run settings and measures: the grains, the scales of Eq. 12, the time-step
// check, and the results in SI. The other parts: system_walls.cpp (walls and servo),
// system_bonds.cpp (bonds), system_step.cpp (the list, the force pass and the integrator),
// checkpoint.cpp (checkpoints).
#include "sedrock/dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "sedrock/dem/errors.hpp"
#include "system_checks.hpp"

namespace sedrock::dem {

using detail::require_finite_nonneg;
using detail::require_finite_positive;

System::System(const SystemConfig& c) : config_(c), dimensionless_(c.dimensionless) {
  validate_config(c);
  law_index_ = ContactLaws::index_of(c.contact.model);
}

void System::validate_config(const SystemConfig& c) {
  if (c.dimension != 2 && c.dimension != 3) throw InputError("'dimension' must be 2 or 3");
  const auto& m = c.material;
  require_finite_positive(m.density_kg_m3, "density_kg_m3");
  require_finite_positive(m.kn_N_m, "kn_N_m");
  require_finite_nonneg(m.kt_N_m, "kt_N_m");
  require_finite_nonneg(m.friction, "friction");
  require_finite_nonneg(m.cohesion_N, "cohesion_N");
  require_finite_nonneg(m.beta_s, "beta_s");
  require_finite_nonneg(m.gamma_n_per_s, "gamma_n_per_s");
  require_finite_nonneg(m.alpha_per_s, "alpha_per_s");
  if (!std::isfinite(m.local_damping) || m.local_damping < 0 || m.local_damping >= 1)
    throw InputError("'local_damping' must lie in [0, 1), got " + std::to_string(m.local_damping));
  require_finite_positive(c.dt_s, "dt_s");
  require_finite_nonneg(c.skin_m, "skin_m");
  require_finite_nonneg(c.scale_radius_m, "scale_radius_m");
  require_finite_positive(c.disk_thickness_m, "disk_thickness_m");
  if (!c.gravity_m_s2.allFinite()) throw InputError("'gravity_m_s2' must be finite");
  if (c.dimension == 2 && c.gravity_m_s2.z() != 0)
    throw InputError("'gravity_m_s2': a 2D run lies in the x-y plane, gravity must have z = 0 (got " +
                     std::to_string(c.gravity_m_s2.z()) + ")");
  if (c.threads < 1 || c.threads > 256) throw InputError("'threads' must lie in 1..256, got " + std::to_string(c.threads));
  if (c.sort_every_builds < 0) throw InputError("'sort_every_builds' must be >= 0");
  with_contact_law(c.contact.model, [&](auto law) {
    using Law = decltype(law);
    for (const auto& [key, value] : c.contact.values) {
      bool known = false;
      for (const LawKey& k : Law::keys()) known = known || key == k.key;
      if (!known)
        throw InputError("'contact." + key + "' is not a constant of the " + Law::name + " law");
      if (std::isnan(value)) throw InputError("'contact." + key + "' is NaN");
    }
    Law::validate(m, c.contact, c.dimension);
  });
  for (int a = 0; a < 3; ++a) {
    if (!c.periodic[std::size_t(a)]) continue;
    const char* axis = a == 0 ? "x" : a == 1 ? "y" : "z";
    if (a == 2 && c.dimension == 2) throw InputError("'periodic': a 2D run has no periodic z axis");
    if (!std::isfinite(c.period_lo_m[std::size_t(a)]) || !std::isfinite(c.period_hi_m[std::size_t(a)]) ||
        !(c.period_hi_m[std::size_t(a)] > c.period_lo_m[std::size_t(a)]))
      throw InputError(std::string("'period_m' along ") + axis + " must be a finite interval lo < hi");
  }
}

Vec3 System::pair_vector(std::size_t i, int k) const {
  const std::size_t j = std::size_t(nlist_.partners[std::size_t(k)]);
  Vec3 d = p_.x[j] - p_.x[i];
  if (!nlist_.image.empty()) d += per_.shift(nlist_.image[std::size_t(k)]);
  return d;
}

Vec3 System::min_image(Vec3 d) const {
  for (int a = 0; a < 3; ++a)
    if (per_.on[std::size_t(a)]) d[a] -= per_.len[std::size_t(a)] * std::round(d[a] / per_.len[std::size_t(a)]);
  return d;
}

int System::add_grain(const Vec3& x_m, double r_m, std::int64_t id) {
  if (!x_m.allFinite()) throw InputError("grain " + std::to_string(id) + ": centre is not finite");
  if (!std::isfinite(r_m) || !(r_m > 0))
    throw InputError("grain " + std::to_string(id) + ": radius 'r' must be finite and positive");
  const std::size_t i = p_.size();
  p_.resize(i + 1);
  const double rho = config_.material.density_kg_m3;
  const double r = r_m / L_;  // L_ = 1 before initialize (SI), R* after
  const double mass_si = config_.dimension == 3 ? 4.0 / 3.0 * M_PI * rho * r_m * r_m * r_m
                                                : M_PI * rho * r_m * r_m * config_.disk_thickness_m;
  const double mass = mass_si / M_;
  const double inertia = (config_.dimension == 3 ? 0.4 : 0.5) * mass * r * r;
  p_.id[i] = id;
  p_.tag[i] = int(i);
  p_.x[i] = x_m / L_;
  if (config_.dimension == 2) p_.x[i].z() = 0;
  p_.v[i] = p_.w[i] = p_.f[i] = p_.t[i] = Vec3::Zero();
  p_.r[i] = r;
  p_.m[i] = mass;
  p_.inv_m[i] = 1.0 / mass;
  p_.inv_I[i] = 1.0 / inertia;
  walls_.add_grain();
  nlist_.ref_x.clear();  // force a rebuild
  return int(i);
}

void System::add_pack(const Pack& pack) {
  for (const auto& g : pack.grains) add_grain(Vec3(g.x, g.y, g.z), g.r, g.id);
}

void System::set_position(int i, const Vec3& x_m) {
  p_.x[std::size_t(i)] = x_m / L_;
  nlist_.ref_x.clear();
}

double System::critical_dt_s() const {
  double mmin = std::numeric_limits<double>::infinity(), rmin = mmin;
  for (double m : p_.m) mmin = std::min(mmin, m);
  for (double r : p_.r) rmin = std::min(rmin, r);
  double crit = 0;
  ContactLaws::with(law_index_, [&](auto law) {
    crit = decltype(law)::critical_dt_s(config_.material, config_.contact, rmin * L_, mmin * M_);
  });
  return crit;
}

const char* System::critical_dt_rule() const {
  const char* rule = "";
  ContactLaws::with(law_index_, [&](auto law) { rule = decltype(law)::critical_dt_rule; });
  return rule;
}

void System::set_periodicity() {
  per_ = Periodicity{};
  for (int a = 0; a < 3; ++a)
    if (config_.periodic[std::size_t(a)]) {
      per_.on[std::size_t(a)] = true;
      per_.lo[std::size_t(a)] = config_.period_lo_m[std::size_t(a)] / L_;
      per_.len[std::size_t(a)] = (config_.period_hi_m[std::size_t(a)] - config_.period_lo_m[std::size_t(a)]) / L_;
    }
}

void System::initialize() {
  if (p_.size() == 0) throw InputError("no grains: the system is empty");
  const bool first_time = !initialized_;
  if (!initialized_) {
    // Scales of the largest grain (Eq. 12), and conversion of everything stored so far (SI).
    double rmax = config_.scale_radius_m;
    if (!(rmax > 0))
      for (double r : p_.r) rmax = std::max(rmax, r);
    law_index_ = ContactLaws::index_of(config_.contact.model);
    double stiffness_scale = 0;
    ContactLaws::with(law_index_, [&](auto law) {
      stiffness_scale = decltype(law)::scale_stiffness_N_m(config_.material, config_.contact, rmax);
    });
    scales_ = dimensionless_ ? Scales::of_largest_grain(rmax, config_.material.density_kg_m3, stiffness_scale,
                                                        config_.dimension, config_.disk_thickness_m)
                             : Scales::identity();
    L_ = scales_.length_m;
    T_ = scales_.time_s();
    V_ = L_ / T_;
    M_ = scales_.mass_kg;
    F_ = scales_.force_N();
    const double I_ = M_ * L_ * L_;
    for (std::size_t i = 0; i < p_.size(); ++i) {
      p_.x[i] /= L_;
      p_.v[i] /= V_;
      p_.w[i] *= T_;
      p_.r[i] /= L_;
      p_.m[i] /= M_;
      p_.inv_m[i] *= M_;
      p_.inv_I[i] *= I_;
    }
    const auto& m = config_.material;
    LawParams wall_law;
    ContactLaws::with(law_index_, [&](auto law) {
      using Law = decltype(law);
      law_ = Law::make(m, config_.contact, scales_, rmax / L_);
      wall_law = Law::make_wall(m, config_.contact, scales_, rmax / L_);
    });
    bond_law_ = LinearLaw::make(m, config_.contact, scales_, rmax / L_);
    alpha_ = m.alpha_per_s * T_;
    dt_ = config_.dt_s / T_;
    g_ = config_.gravity_m_s2 * (T_ * T_ / L_);
    const double stress_unit = F_ / (L_ * L_);
    walls_.friction_set.resize(walls_.size(), false);
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      auto& w = walls_.planes[k];
      w.point /= L_;
      w.velocity /= V_;
      const double mu = law_friction(w.contact);
      w.contact = wall_law;
      if (walls_.friction_set[k]) set_law_friction(w.contact, mu);
      w.servo_target_stress /= stress_unit;
      w.servo_gain *= stress_unit / V_;
      w.servo_max_speed /= V_;
      w.area /= L_ * L_;
      if (w.area_walls[0] >= 0 && config_.dimension == 2) w.area_factor /= L_;
    }
    if (config_.skin_m == 0) nlist_.skin = 0.3 * rmax / L_;
    else nlist_.skin = config_.skin_m / L_;
    set_periodicity();
    initialized_ = true;
  }
  const double crit = critical_dt_s();
  if (config_.dt_s > crit && !config_.allow_large_dt) {
    std::ostringstream s;
    s << "'dt_s' = " << config_.dt_s << " s exceeds the stability limit " << critical_dt_rule() << " = " << crit
      << " s (use --force to run anyway)";
    throw SimulationError(s.str());
  }
  if (config_.dt_s > 0.2 * crit)
    std::cerr << "warning: dt = " << config_.dt_s << " s is above 0.2 " << critical_dt_rule() << " = " << 0.2 * crit
              << " s; contacts may be poorly resolved\n";
  if (first_time) {
    // First force evaluation. Later calls only re-check the time step: evaluating the forces
    // again would advance the tangential histories twice in one step.
    nlist_.build(p_, config_.dimension, false, {}, &bonds_, config_.threads, per_);
    walls_.build_candidates(p_, nlist_.skin, true);
    compute_forces(false);
  }
}

int System::index_of_id(std::int64_t id) const {
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.id[i] == id) return int(i);
  return -1;
}

void System::scale_radii(double factor, int only) {
  require_finite_positive(factor, "radius factor");
  const std::size_t n = p_.size();
  if (only >= int(n)) throw InputError("scale_radii: no grain " + std::to_string(only));
  const double f3 = config_.dimension == 3 ? factor * factor * factor : factor * factor;
  double grown = 0;
  for (std::size_t i = (only < 0 ? 0 : std::size_t(only)); i < (only < 0 ? n : std::size_t(only) + 1); ++i) {
    grown = std::max(grown, (factor - 1) * p_.r[i]);
    p_.r[i] *= factor;
    p_.m[i] *= f3;
    p_.inv_m[i] /= f3;
    p_.inv_I[i] /= f3 * factor * factor;
  }
  growth_since_build_ += std::max(grown, 0.0);
  if (!(growth_since_build_ > 0)) growth_since_build_ = 1e-300;  // shrinking: keep the growth-aware check on
}

void System::set_grain_friction(double mu) {
  require_finite_nonneg(mu, "friction");
  config_.material.friction = mu;
  set_law_friction(law_, mu);
  bond_law_.friction = mu;
  walls_.friction_set.resize(walls_.size(), false);
  for (std::size_t w = 0; w < walls_.size(); ++w)
    if (!walls_.friction_set[w]) set_law_friction(walls_.planes[w].contact, mu);
}

void System::set_damping(double local_damping, double alpha_per_s) {
  if (!std::isfinite(local_damping) || local_damping < 0 || local_damping >= 1)
    throw InputError("'local_damping' must lie in [0, 1), got " + std::to_string(local_damping));
  require_finite_nonneg(alpha_per_s, "alpha_per_s");
  config_.material.local_damping = local_damping;
  config_.material.alpha_per_s = alpha_per_s;
  alpha_ = alpha_per_s * (dimensionless_ ? scales_.time_s() : 1.0);
}

void System::set_threads(int threads) {
  if (threads < 1 || threads > 256) throw InputError("'threads' must lie in 1..256, got " + std::to_string(threads));
  config_.threads = threads;
}

void System::set_time_step(double dt_s) {
  require_finite_positive(dt_s, "dt_s");
  const double crit = critical_dt_s();
  if (dt_s > crit && !config_.allow_large_dt)
    throw SimulationError("'dt_s' = " + std::to_string(dt_s) + " s exceeds the stability limit " + critical_dt_rule() + " = " +
                          std::to_string(crit) + " s");
  config_.dt_s = dt_s;
  dt_ = initialized_ ? dt_s / T_ : dt_;
}

std::vector<int> System::contact_counts(bool include_walls) const {
  std::vector<int> c(p_.size(), 0);
  for (std::size_t i = 0; i < p_.size(); ++i)
    for (int k = nlist_.offsets[i]; k < nlist_.offsets[i + 1]; ++k) {
      const std::size_t j = std::size_t(nlist_.partners[std::size_t(k)]);
      const double rs = p_.r[i] + p_.r[j];
      const unsigned char tk = nlist_.touching[std::size_t(k)];
      const double ref = tk == pair_kind::CementContact ? bonds_.constants[std::size_t(nlist_.bond_of[std::size_t(k)])].contact_ref : 0.0;
      if (tk == pair_kind::Bonded || pair_vector(i, k).norm() < rs - ref) {
        ++c[i];
        ++c[j];
      }
    }
  if (include_walls)
    for (const auto& w : walls_.planes)
      for (std::size_t i = 0; i < p_.size(); ++i)
        if ((p_.x[i] - w.point).dot(w.normal) < p_.r[i]) ++c[i];
  return c;
}

Pack System::to_pack(const Box& box) const {
  Pack pk;
  pk.dimension = config_.dimension;
  pk.box = box;
  pk.has_box = true;
  pk.periodic = config_.periodic;
  pk.grains.resize(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const std::size_t k = std::size_t(p_.tag[i]);  // output in tag (input) order
    Vec3 x = p_.x[i];
    for (int a = 0; a < 3; ++a)  // a centre may have drifted past a periodic boundary since the last build
      if (per_.on[std::size_t(a)]) {
        const double lo = per_.lo[std::size_t(a)], len = per_.len[std::size_t(a)];
        x[a] = lo + std::fmod(x[a] - lo, len);
        if (x[a] < lo) x[a] += len;
      }
    x *= L_;
    pk.grains[k] = Grain{p_.id[i], x.x(), x.y(), x.z(), p_.r[i] * L_};
  }
  return pk;
}

double System::kinetic_energy_J() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    e += 0.5 * p_.m[i] * p_.v[i].squaredNorm() + 0.5 / p_.inv_I[i] * p_.w[i].squaredNorm();
  return e * F_ * L_;
}

double System::elastic_energy_J() const {
  double e = 0;
  ContactLaws::with(law_index_, [&](auto law) {
    using Law = decltype(law);
    using P = typename Law::Params;
    const P& pl = std::get<P>(law_);
    for (std::size_t i = 0; i < p_.size(); ++i)
      for (int k = nlist_.offsets[i]; k < nlist_.offsets[i + 1]; ++k) {
        const std::size_t j = std::size_t(nlist_.partners[std::size_t(k)]);
        const double ov = p_.r[i] + p_.r[j] - pair_vector(i, k).norm();
        if (ov > 0 && nlist_.touching[std::size_t(k)] != pair_kind::Apart)
          e += Law::energy(pl, ov, p_.r[i] * p_.r[j] / (p_.r[i] + p_.r[j]), nlist_.shear[std::size_t(k)]);
      }
    for (std::size_t w = 0; w < walls_.size(); ++w)
      for (std::size_t i = 0; i < p_.size(); ++i) {
        const double ov = p_.r[i] - (p_.x[i] - walls_.planes[w].point).dot(walls_.planes[w].normal);
        if (ov > 0) e += Law::energy(std::get<P>(walls_.planes[w].contact), ov, p_.r[i], walls_.shear[w][i]);
      }
  });
  return e * F_ * L_;
}

std::vector<double> System::overlaps_m() const {
  std::vector<double> out;
  for (std::size_t i = 0; i < p_.size(); ++i)
    for (int k = nlist_.offsets[i]; k < nlist_.offsets[i + 1]; ++k) {
      const std::size_t j = std::size_t(nlist_.partners[std::size_t(k)]);
      const double ov = p_.r[i] + p_.r[j] - pair_vector(i, k).norm();
      if (ov > 0) out.push_back(ov * L_);
    }
  return out;
}

long System::grains_behind_walls() const {
  long n = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    for (const auto& w : walls_.planes)
      if ((p_.x[i] - w.point).dot(w.normal) < -2 * p_.r[i]) {
        ++n;
        break;
      }
  return n;
}

double System::coordination_number() const {
  return p_.size() ? 2.0 * double(overlaps_m().size()) / double(p_.size()) : 0.0;
}

}  // namespace sedrock::dem
