// The pair loop, wall contacts, integrator (velocity Verlet with the velocity-proportional damping
// of Eq. 10-11 applied implicitly on the left side) and statistics.
#include "sedrock/dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "sedrock/dem/errors.hpp"

namespace sedrock::dem {

namespace {
void require_finite_positive(double v, const char* field) {
  if (!std::isfinite(v) || !(v > 0))
    throw InputError(std::string("'") + field + "' must be finite and positive, got " + std::to_string(v));
}
void require_finite_nonneg(double v, const char* field) {
  if (!std::isfinite(v) || v < 0)
    throw InputError(std::string("'") + field + "' must be finite and >= 0, got " + std::to_string(v));
}
// Local damping (PFC): each component of F reduced by c |F_a| sign(v_a).
inline Vec3 locally_damped(const Vec3& f, const Vec3& v, double c) {
  Vec3 out;
  for (int a = 0; a < 3; ++a) out[a] = f[a] - c * std::abs(f[a]) * (v[a] > 0 ? 1.0 : v[a] < 0 ? -1.0 : 0.0);
  return out;
}
}  // namespace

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
  for (auto& ws : wall_shear_) ws.push_back(Vec3::Zero());
  nlist_.ref_x.clear();  // force a rebuild
  return int(i);
}

void System::add_pack(const Pack& pack) {
  for (const auto& g : pack.grains) add_grain(Vec3(g.x, g.y, g.z), g.r, g.id);
}

int System::add_wall(const Vec3& point_m, const Vec3& normal) {
  if (!point_m.allFinite() || !normal.allFinite() || normal.norm() == 0)
    throw InputError("wall: point and normal must be finite, normal non-zero");
  Wall w;
  w.point = point_m / L_;
  w.normal = normal.normalized();
  w.contact = law_;  // replaced at initialize() if not yet initialized
  w.area = 1.0 / (L_ * L_);
  walls_.push_back(w);
  wall_shear_.emplace_back(p_.size(), Vec3::Zero());
  wall_cand_.clear();
  wall_ref_point_.clear();  // forces a rebuild with the new wall
  return int(walls_.size()) - 1;
}

void System::add_box_walls(const Box& b, bool with_top, bool follow_specimen) {
  const int nd = config_.dimension;
  if (follow_specimen && !with_top) throw InputError("add_box_walls: a specimen-following box needs all its walls");
  const int first = wall_count();
  if (follow_specimen && config_.any_periodic())
    throw InputError("add_box_walls: a specimen-following box cannot have periodic axes");
  for (int a = 0; a < nd; ++a) {
    if (config_.periodic[std::size_t(a)]) continue;  // no walls across a periodic axis
    const bool top = (a == nd - 1);
    Vec3 n = Vec3::Zero();
    n[a] = 1;
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    lo[a] = b.lo[std::size_t(a)];
    hi[a] = b.hi[std::size_t(a)];
    const int wl = add_wall(lo, n);
    double area = 1;
    for (int o = 0; o < nd; ++o)
      if (o != a) area *= b.extent(o);
    if (nd == 2) area *= config_.disk_thickness_m;
    set_wall_area(wl, area);
    if (!top || with_top) {
      const int wh = add_wall(hi, -n);
      set_wall_area(wh, area);
    }
  }
  if (follow_specimen)
    for (int a = 0; a < nd; ++a) {
      std::array<int, 4> span{-1, -1, -1, -1};
      int q = 0;
      for (int o = 0; o < nd; ++o)
        if (o != a) {
          span[std::size_t(q++)] = first + 2 * o;
          span[std::size_t(q++)] = first + 2 * o + 1;
        }
      for (int side = 0; side < 2; ++side) {
        Wall& w = walls_[std::size_t(first + 2 * a + side)];
        w.area_walls = span;
        w.area_factor = nd == 2 ? config_.disk_thickness_m / L_ : 1.0;
      }
    }
}

void System::set_wall_velocity(int i, const Vec3& v) {
  walls_.at(std::size_t(i)).mode = v.squaredNorm() > 0 ? WallMode::Velocity : WallMode::Fixed;
  walls_[std::size_t(i)].velocity = v / V_;
}

void System::set_wall_servo(int i, double target, double gain, double vmax) {
  auto& w = walls_.at(std::size_t(i));
  w.mode = WallMode::Servo;
  const double stress_unit = F_ / (L_ * L_);
  w.servo_target_stress = target / stress_unit;
  w.servo_gain = gain * stress_unit / V_;
  w.servo_max_speed = vmax / V_;
}

void System::set_wall_servo_integral(int i, double ki) {
  if (!std::isfinite(ki) || ki < 0 || ki > 0.5) throw InputError("'servo_integral_gain' must lie in [0, 0.5]");
  walls_.at(std::size_t(i)).servo_integral_gain = ki;
  walls_[std::size_t(i)].servo_error_sum = 0;
}

void System::set_wall_servo_pfc(int i, double target, double alpha_s, double vmax) {
  if (!std::isfinite(alpha_s) || !(alpha_s > 0) || alpha_s > 0.8)
    throw InputError("'servo_alpha' must lie in (0, 0.8], got " + std::to_string(alpha_s));
  require_finite_positive(vmax, "servo max speed");
  if (!std::isfinite(target)) throw InputError("servo target stress must be finite");
  set_wall_servo(i, target, 0.0, vmax);
  walls_[std::size_t(i)].servo_alpha = alpha_s;
}

void System::set_wall_area(int i, double area_m2) {
  require_finite_positive(area_m2, "wall area");
  walls_.at(std::size_t(i)).area = area_m2 / (L_ * L_);
}

void System::set_wall_friction(int i, double mu) {
  require_finite_nonneg(mu, "wall friction");
  set_law_friction(walls_.at(std::size_t(i)).contact, mu);
  wall_friction_set_.resize(walls_.size(), false);
  wall_friction_set_[std::size_t(i)] = true;
}

Vec3 System::wall_point_m(int i) const { return walls_.at(std::size_t(i)).point * L_; }
double System::wall_normal_force_N(int i) const { return walls_.at(std::size_t(i)).normal_force() * F_; }
double System::wall_stress_pa(int i) const {
  return walls_.at(std::size_t(i)).stress() * F_ / (L_ * L_);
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
    wall_friction_set_.resize(walls_.size(), false);
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      auto& w = walls_[k];
      w.point /= L_;
      w.velocity /= V_;
      const double mu = law_friction(w.contact);
      w.contact = wall_law;
      if (wall_friction_set_[k]) set_law_friction(w.contact, mu);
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
    build_wall_candidates(true);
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
  wall_friction_set_.resize(walls_.size(), false);
  for (std::size_t w = 0; w < walls_.size(); ++w)
    if (!wall_friction_set_[w]) set_law_friction(walls_[w].contact, mu);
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
    for (const auto& w : walls_)
      for (std::size_t i = 0; i < p_.size(); ++i)
        if ((p_.x[i] - w.point).dot(w.normal) < p_.r[i]) ++c[i];
  return c;
}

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
    build_wall_candidates(true);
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

bool System::walls_moved_too_far() const {
  if (wall_ref_point_.size() != walls_.size()) return true;
  const double lim2 = 0.25 * nlist_.skin * nlist_.skin;
  for (std::size_t w = 0; w < walls_.size(); ++w)
    if ((walls_[w].point - wall_ref_point_[w]).squaredNorm() > lim2) return true;
  return false;
}

void System::build_wall_candidates(bool reset_reference) {
  // Grains within r + skin of a wall: while no grain moves more than skin/2 and no wall more
  // than skin/2, every grain-wall contact is among them.
  const std::size_t n = p_.size();
  wall_cand_.assign(walls_.size(), {});
  // Without a reset (after a restart) grains and walls may already have moved up to skin/2 since
  // the reference: widen the margin to 2 skin.
  const double margin = reset_reference ? nlist_.skin : 2 * nlist_.skin;
  if (reset_reference) wall_ref_point_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wl = walls_[w];
    if (reset_reference) wall_ref_point_[w] = wl.point;
    for (std::size_t i = 0; i < n; ++i) {
      const double s = (p_.x[i] - wl.point).dot(wl.normal);
      if (s < p_.r[i] + margin) wall_cand_[w].push_back(int(i));
      else wall_shear_[w][i].setZero();
    }
  }
}

void System::rebuild_list() {
  const bool sort = config_.sort_every_builds > 0 && (nlist_.builds % config_.sort_every_builds) == 0;
  nlist_.build(p_, config_.dimension, sort, [this](const std::vector<int>& perm) {
    for (auto& ws : wall_shear_) {
      std::vector<Vec3> b(ws.size());
      for (std::size_t k = 0; k < perm.size(); ++k) b[k] = ws[std::size_t(perm[k])];
      ws.swap(b);
    }
    if (row_contacts_.size() == perm.size()) {
      std::vector<int> b(perm.size());
      for (std::size_t k = 0; k < perm.size(); ++k) b[k] = row_contacts_[std::size_t(perm[k])];
      row_contacts_.swap(b);
    }
  }, &bonds_, config_.threads, per_);
  build_wall_candidates(true);
  growth_since_build_ = 0;
}

int System::thread_count() const {
  return std::min(config_.threads, std::max(1, int(p_.size()) / 64));
}

void System::update_thread_bounds(int nt) {
  // Balance the threads by work, not by particle count: split where the running count of listed
  // pairs (plus a little per particle) crosses equal shares. A dense base and a loose top of a
  // settling pack would otherwise leave one thread waiting for the other.
  // Cost model per row: 1 per listed pair, 3 more per pair in contact at the last evaluation
  // (a contact costs several times an apart pair), 2 per particle. The split is redrawn at each
  // list build (the rows change only then) and kept in checkpoints: it decides the order in
  // which cross-range forces are summed, hence the last bits of a run.
  const int n = int(p_.size());
  if (row_contacts_.size() != std::size_t(n)) row_contacts_.assign(std::size_t(n), 0);
  if (thread_bounds_.size() == std::size_t(nt) + 1 && thread_bounds_.back() == n &&
      thread_bounds_build_ == nlist_.builds)
    return;
  thread_bounds_.assign(std::size_t(nt) + 1, n);
  thread_bounds_[0] = 0;
  thread_bounds_build_ = nlist_.builds;
  if (nt == 1) return;
  const int* off = nlist_.offsets.data();
  double total = 0;
  for (int i = 0; i < n; ++i) total += double(off[i + 1] - off[i]) + 3.0 * row_contacts_[std::size_t(i)] + 2.0;
  double run = 0;
  int i = 0;
  for (int t = 1; t < nt; ++t) {
    const double share = total * t / nt;
    while (i < n && run < share) {
      run += double(off[i + 1] - off[i]) + 3.0 * row_contacts_[std::size_t(i)] + 2.0;
      ++i;
    }
    thread_bounds_[std::size_t(t)] = i;
  }
}

void System::prepare_force_pass(int nt) {
  update_thread_bounds(nt);
  deferred_.resize(std::size_t(nt));
  break_partial_.resize(std::size_t(nt));
  acc_.assign(std::size_t(nt), ForcePartial{});
  wall_partial_.assign(std::size_t(nt) * walls_.size(), WallPartial{});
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
void System::wall_pass(int tid, int lo, int hi, bool want) {
  // Each grain of this thread's rows against each plane, under the contact law's wall constants.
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
  for (std::size_t w = 0; w < nw_par; ++w) {
    const Wall& wl = walls_[w];
    const P& wlaw = std::get<P>(wl.contact);
    Vec3* wsh = wall_shear_[w].data();
    const std::vector<int>& cand = wall_cand_[w];
    WallPartial wp;
    auto first = std::lower_bound(cand.begin(), cand.end(), lo);
    auto last = std::lower_bound(first, cand.end(), hi);
    for (auto it = first; it != last; ++it) {
      const int i = *it;
      const double sdist = (X[i] - wl.point).dot(wl.normal);
      const double ri = R[i];
      if (sdist >= ri) {
        wsh[i].setZero();
        continue;
      }
      const Vec3 nrm = -wl.normal;  // from the grain (A) to the wall (B)
      const double overlap = ri - sdist;
      const Vec3 vrel = wl.velocity - Vv[i] - (ri * W[i]).cross(nrm);
      const ContactForce cf = Model::eval(PairGeometry{nrm, overlap, ri, vrel, Mm[i]}, wsh[i], dt, wlaw);
      const Vec3& F = cf.force_on_b;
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
    wall_partial_[std::size_t(tid) * nw_par + w] = wp;
  }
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
    for (const auto& d : deferred_[std::size_t(t)])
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

template <class Model, bool Periodic>
void System::force_pass(int tid, int nt, bool second_kick, bool want) {
  // Called by every thread of a parallel region (the barriers below bind to it).
  const double dt = dt_;
  using P = typename Model::Params;
  const P law = std::get<P>(law_);           // the contact law's constants
  const ContactParams bond_law = bond_law_;  // the contact bonds' springs and dashpots
  int* row_contacts = row_contacts_.data();
  {
    const int lo = thread_bounds_[std::size_t(tid)], hi = thread_bounds_[std::size_t(tid) + 1];
    {
      Vec3* __restrict f0 = p_.f.data();
      Vec3* __restrict t0 = p_.t.data();
      for (int i = lo; i < hi; ++i) {
        f0[i].setZero();
        t0[i].setZero();
      }
    }
    auto& defer = deferred_[std::size_t(tid)];
    defer.clear();
    auto& broke = break_partial_[std::size_t(tid)];
    broke.clear();
    ForcePartial a;
    // No barrier here: a thread writes the forces of its own rows only (a pair whose other grain
    // belongs to another thread is deferred), so no thread can see another's zeroing half done.
    const Vec3 g = g_;
    const Vec3* X = p_.x.data();
    const Vec3* Vv = p_.v.data();
    const Vec3* W = p_.w.data();
    const double* R = p_.r.data();
    const double* Mm = p_.m.data();
    Vec3* Fo = p_.f.data();
    Vec3* To = p_.t.data();
    const int* off = nlist_.offsets.data();
    const int* part = nlist_.partners.data();
    Vec3* sh = nlist_.shear.data();
    unsigned char* touch = nlist_.touching.data();
    const double* IMm = p_.inv_m.data();
    const int* bond_of = nlist_.bond_of.data();
    const int* TG = p_.tag.data();
    // Periodic runs: the partner's image shift per pair (compiled out of walled runs).
    [[maybe_unused]] const unsigned char* IMG = nlist_.image.data();
    [[maybe_unused]] std::array<Vec3, 27> S{};
    if constexpr (Periodic)
      for (int c = 0; c < 27; ++c) S[std::size_t(c)] = per_.shift(c);
    for (int i = lo; i < hi; ++i) {
      const Vec3 xi = X[i];
      const double ri = R[i];
      Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
      int contacts_i = 0;
      // A pair's force F on j, with lever arms ai, aj to its contact point, accumulated on both
      // grains (j's deferred when another thread owns it), and counted in the step statistics.
      auto apply_pair = [&](int j, const Vec3& F, const Vec3& nrm, double ai, double aj, double overlap) {
        const Vec3 tq = -nrm.cross(F);  // torque per lever arm: on i (ai n) x (-F); on j (-aj n) x F
        fi -= F;
        ti += ai * tq;
        if (j >= lo && j < hi) {
          Fo[j] += F;
          To[j] += aj * tq;
        } else {
          defer.push_back(Deferred{j, F, aj * tq});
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
      for (int k = off[i]; k < off[i + 1]; ++k) {
        const int j = part[k];
        Vec3 d = X[j] - xi;
        if constexpr (Periodic) d += S[IMG[k]];
        const double rs = ri + R[j];
        const double d2 = d.squaredNorm();
        if (touch[k] == pair_kind::Bonded) {  // evaluated whatever the distance (it may be in tension)
          const PairResult pr = bonded_pair<Model>(i, j, k, d, d2, law, bond_law, broke);
          apply_pair(j, pr.force, pr.nrm, pr.ai, pr.aj, pr.overlap);
          continue;
        }
        if (touch[k] == pair_kind::CementContact) {
          // A broken (or pending) cement bond's contact: an ordinary contact on the overlap beyond
          // its force-free one, its history in the bond's contact slot (frame from the lower tag).
          const int b = bond_of[k];
          const double dist = std::sqrt(d2);
          const double overlap = rs - dist - bonds_.constants[std::size_t(b)].contact_ref;
          if (overlap <= 0) {
            bonds_.contact_shear[std::size_t(b)].setZero();
            continue;
          }
          const Vec3 nrm = d * (1.0 / dist);
          const double ai = ri - 0.5 * (rs - dist), aj = R[j] - 0.5 * (rs - dist);
          const Vec3 vrel = Vv[j] - Vv[i] - (ai * W[i] + aj * W[j]).cross(nrm);
          const double meff = Model::needs_mass(law) ? 1.0 / (IMm[i] + IMm[j]) : 0.0;
          const double sgn = TG[i] < TG[j] ? 1.0 : -1.0;
          Vec3 sb = sgn * bonds_.contact_shear[std::size_t(b)];
          const ContactForce cf = Model::eval(PairGeometry{nrm, overlap, ri * R[j] / rs, vrel, meff}, sb, dt, law);
          bonds_.contact_shear[std::size_t(b)] = sgn * sb;
          apply_pair(j, cf.force_on_b, nrm, ai, aj, overlap);
          continue;
        }
        if (d2 >= rs * rs) {
          // Apart: forget the history. Test before writing: most listed pairs never touch,
          // and a store per pair per step would dirty the whole history array.
          if (touch[k] != pair_kind::Apart) touch[k] = pair_kind::Apart;  // no store for the many that stay apart
          continue;
        }
        if (touch[k] == pair_kind::Apart) {  // a new contact: no tangential history yet
          sh[k].setZero();
          touch[k] = pair_kind::Contact;
        }
        const double dist = std::sqrt(d2);
        const Vec3 nrm = d * (1.0 / dist);
        const double overlap = rs - dist;
        const Vec3 vrel = Vv[j] - Vv[i] - (ri * W[i] + R[j] * W[j]).cross(nrm);
        const double meff = Model::needs_mass(law) ? 1.0 / (IMm[i] + IMm[j]) : 0.0;
        const ContactForce cf = Model::eval(PairGeometry{nrm, overlap, ri * R[j] / rs, vrel, meff}, sh[k], dt, law);
        apply_pair(j, cf.force_on_b, nrm, ri, R[j], overlap);
      }
      Fo[i] += fi + Mm[i] * g;  // body force (Eq. 13: C m̄ ĝ) added here, in parallel
      row_contacts[i] = contacts_i;
      To[i] += ti;
    }

    wall_pass<Model>(tid, lo, hi, want);
    close_rows(nt, lo, hi, second_kick, want, a);
    acc_[std::size_t(tid)] = a;
  }
}

void System::finish_force_pass(int nt, bool want) {
  const int n = int(p_.size());
  // Bond breaks of this step, in thread order (deterministic), converted to SI.
  for (const auto& part : break_partial_)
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
      const WallPartial& wp = wall_partial_[std::size_t(t) * nw + w];
      fsum += wp.force;
      ncw += wp.contacts;
      stiffness += wp.stiffness;
      wall_sum += wp.sum_abs;
      wall_max = std::max(wall_max, wp.max_abs);
    }
    walls_[w].force = fsum;
    walls_[w].contacts = ncw;
    walls_[w].stiffness_sum = stiffness;
    wall_nc += ncw;
  }

  // Unbalanced-force and contact statistics: per-thread partials combined in thread order.
  if (!want) return;
  double sum_u = 0, max_u = 0;
  long floating = 0;
  StepStats st;
  double sum_c = wall_sum, max_c = wall_max, max_ov = 0;
  long nc = 0;
  for (const auto& a : acc_) {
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

void System::update_wall_areas() {
  for (auto& w : walls_) {
    if (w.area_walls[0] < 0) continue;
    double area = w.area_factor;
    for (int q = 0; q < 4; q += 2) {
      const int a = w.area_walls[std::size_t(q)], b = w.area_walls[std::size_t(q) + 1];
      if (a < 0) continue;
      const Wall& wa = walls_[std::size_t(a)];
      area *= std::abs((walls_[std::size_t(b)].point - wa.point).dot(wa.normal));
    }
    w.area = area;
  }
}

void System::update_walls_before_drift() {
  update_wall_areas();
  for (auto& w : walls_) {
    if (w.mode == WallMode::Servo) {
      double gain = w.servo_gain;
      double error = w.servo_target_stress - w.stress();
      if (w.servo_alpha > 0) {  // PFC: G = α A / (K Δt), K = Kn N_c for the linear law
        double k = 0;
        ContactLaws::with(law_index_, [&](auto law) {
          using Law = decltype(law);
          k = Law::servo_stiffness(std::get<typename Law::Params>(w.contact), w.contacts, w.stiffness_sum);
        });
        gain = w.servo_alpha * w.area / (k * dt_);
        if (w.servo_integral_gain > 0) {
          w.servo_error_sum += error;
          error += w.servo_integral_gain * w.servo_error_sum;
        }
      }
      w.velocity = servo_speed(w.servo_target_stress - error, w.servo_target_stress, gain, w.servo_max_speed) * w.normal;
    }
    if (w.mode != WallMode::Fixed) w.point += w.velocity * dt_;
  }
}

void System::refresh_forces() {
  if (!initialized_) {
    initialize();  // a first evaluation, with the bonds
  } else {
    const double keep = dt_;
    dt_ = 0;  // no history advances: shear += v_t · 0
    nlist_.build(p_, config_.dimension, false, {}, &bonds_, config_.threads, per_);
    build_wall_candidates(true);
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
  std::vector<double> worst_t(std::size_t(nt), have_ref ? 0.0 : 1e300);
  std::vector<long> nonfinite_t(std::size_t(nt), 0);  // a NaN displacement would vanish from the max
  long nonfinite = 0;
  bool rebuild = false;
#pragma omp parallel num_threads(nt)
  {
    const int tid = omp_get_thread_num();
    const int lo = thread_bounds_[std::size_t(tid)], hi = thread_bounds_[std::size_t(tid) + 1];
    double worst = worst_t[std::size_t(tid)];
    long bad = 0;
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
      if (REF) {
        const double d2 = (X[i] - REF[i]).squaredNorm();
        if (!(d2 < 1e300)) ++bad;
        worst = std::max(worst, d2);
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
        update_walls_before_drift();
        const bool moved = growth_since_build_ > 0 ? std::sqrt(w) + growth_since_build_ > 0.5 * nlist_.skin
                                                   : w > 0.25 * nlist_.skin * nlist_.skin;
        rebuild = moved || walls_moved_too_far();
        if (!rebuild && wall_cand_.size() != walls_.size()) build_wall_candidates(false);
      }
    }  // implicit barrier: every thread sees `rebuild` and `nonfinite`
    if (nonfinite == 0 && !rebuild) force_pass<Model, Periodic>(tid, nt, /*second_kick=*/true, want);
  }
  if (nonfinite > 0)
    throw SimulationError("the state is no longer finite at step " + std::to_string(step_) + ": " +
                          std::to_string(nonfinite) + " grains moved to NaN or infinity (a time step far above the "
                          "stability limit " + critical_dt_rule() + " = " + format_g(critical_dt_s()) + " s? dt = " +
                          format_g(config_.dt_s) + " s)");
  if (rebuild) {
    rebuild_list();
    prepare_force_pass(nt);
#pragma omp parallel num_threads(nt)
    force_pass<Model, Periodic>(omp_get_thread_num(), nt, /*second_kick=*/true, want);
  }
  finish_force_pass(nt, want);
  ++step_;
  time_ += dt;
  update_wall_areas();
}

void System::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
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
        const double ov = p_.r[i] - (p_.x[i] - walls_[w].point).dot(walls_[w].normal);
        if (ov > 0) e += Law::energy(std::get<P>(walls_[w].contact), ov, p_.r[i], wall_shear_[w][i]);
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
    for (const auto& w : walls_)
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
