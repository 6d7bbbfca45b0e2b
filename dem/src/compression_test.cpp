// The servo-controlled compression test: confinement, loading, measures, crack record, state.
#include "sedrock/dem/compression_test.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "sedrock/dem/errors.hpp"

namespace sedrock::dem {

namespace {
void positive(double v, const char* field) {
  if (!std::isfinite(v) || !(v > 0))
    throw InputError(std::string("'") + field + "' must be finite and positive, got " + std::to_string(v));
}
}  // namespace

void check_compression_plan(const CompressionPlan& plan) {
  positive(plan.confining_stress_pa, "confining_stress_pa");
  positive(plan.strain_rate_per_s, "strain_rate_per_s");
  if (!std::isfinite(plan.max_strain) || plan.max_strain >= 1) throw InputError("'max_strain' must be < 1");
  positive(plan.min_end_strain, "min_end_strain");
  positive(plan.end_over_peak, "end_over_peak");
  positive(plan.no_peak_strain, "no_peak_strain");
  if (!(plan.peak_drop > 0 && plan.peak_drop < 1)) throw InputError("'peak_drop' must lie in (0, 1)");
  if (!(plan.servo_alpha > 0 && plan.servo_alpha <= 0.8)) throw InputError("'servo_alpha' must lie in (0, 0.8]");
  positive(plan.servo_max_speed_m_s, "servo_max_speed_m_s");
  positive(plan.confine_tolerance, "confine_tolerance");
  if (plan.sample_every < 1) throw InputError("'sample_every' must be >= 1");
  if (plan.confine_hold_steps < 1 || plan.confine_max_steps < 1 || plan.max_steps < 1)
    throw InputError("'confine_hold_steps', 'confine_max_steps' and 'max_steps' must be >= 1");
}

CompressionTest::CompressionTest(System& sys, const CompressionPlan& plan) : sys_(sys), plan_(plan) {
  nd_ = sys.config().dimension;
  check_compression_plan(plan);
  if (sys.wall_count() != 2 * nd_) throw InputError("compression test: the system needs its " + std::to_string(2 * nd_) + " box walls");
}

double CompressionTest::extent(int a) const {
  return std::abs((sys_.wall_point_m(2 * a + 1) - sys_.wall_point_m(2 * a))[a]);
}

double CompressionTest::end_strain() const {
  if (plan_.max_strain > 0) return plan_.max_strain;
  if (peak_index_ >= 0)
    return std::max(plan_.min_end_strain, plan_.end_over_peak * samples_[std::size_t(peak_index_)].axial_strain);
  return plan_.no_peak_strain;
}

StressStrainSample CompressionTest::measure() const {
  StressStrainSample s;
  s.step = sys_.step_count();
  s.time_s = sys_.time_s() - time0_s_;
  const int ax = axial();
  const double h = extent(ax);
  s.axial_strain = size0_[std::size_t(ax)] > 0 ? (size0_[std::size_t(ax)] - h) / size0_[std::size_t(ax)] : 0;
  double lat = 0, vol_ratio = size0_[std::size_t(ax)] > 0 ? h / size0_[std::size_t(ax)] : 1;
  double s3 = 0;
  for (int a = 0; a < ax; ++a) {
    const double l = extent(a), l0 = size0_[std::size_t(a)];
    lat += l0 > 0 ? (l0 - l) / l0 : 0;
    vol_ratio *= l0 > 0 ? l / l0 : 1;
    s3 += sys_.wall_stress_pa(2 * a) + sys_.wall_stress_pa(2 * a + 1);
  }
  s.lateral_strain = lat / ax;
  s.volumetric_strain = 1 - vol_ratio;
  s.sigma1_pa = 0.5 * (sys_.wall_stress_pa(2 * ax) + sys_.wall_stress_pa(2 * ax + 1));
  s.sigma3_pa = s3 / (2 * ax);
  s.q_pa = s.sigma1_pa - s.sigma3_pa;
  s.broken_tension = broken_t_;
  s.broken_shear = broken_s_;
  s.broken = broken_t_ + broken_s_;
  return s;
}

void CompressionTest::record_breaks(bool loading) {
  auto events = sys_.take_bond_breaks();
  if (events.empty()) return;
  if (!loading) {
    broken_confining_ += long(events.size());
    return;
  }
  const double eps = measure().axial_strain;
  const double t = sys_.config().disk_thickness_m;
  for (const auto& e : events) {
    CrackEvent c;
    c.event = e;
    c.axial_strain = eps;
    const double area = sys_.bond_area_m2(e.bond);
    const double rmin = nd_ == 2 ? area / (2 * t) : std::sqrt(area / M_PI);
    c.length_m = 2 * rmin;
    c.grain_a = sys_.bond_grain_id(e.bond, 0);
    c.grain_b = sys_.bond_grain_id(e.bond, 1);
    (e.mode == BondBreak::Tension ? broken_t_ : broken_s_)++;
    cracks_.push_back(c);
  }
}

bool CompressionTest::confine(const RunHooks& hooks) {
  if (phase_ != TestPhase::Confining) return true;
  const auto t0 = std::chrono::steady_clock::now();
  const double p3 = plan_.confining_stress_pa;
  for (int w = 0; w < sys_.wall_count(); ++w) sys_.set_wall_servo_pfc(w, p3, plan_.servo_alpha, plan_.servo_max_speed_m_s);
  sys_.set_stats_interval(1000);
  long stable = 0;
  bool held = false;
  while (confine_steps_ < plan_.confine_max_steps) {
    sys_.step();
    ++confine_steps_;
    record_breaks(false);
    double worst = 0;
    for (int w = 0; w < sys_.wall_count(); ++w) worst = std::max(worst, std::abs(sys_.wall_stress_pa(w) - p3) / p3);
    stable = worst < plan_.confine_tolerance ? stable + 1 : 0;
    if (hooks.progress && hooks.progress_every > 0 && confine_steps_ % hooks.progress_every == 0) {
      Progress p;
      p.step = sys_.step_count();
      p.figure = worst;
      p.target = plan_.confine_tolerance;
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      hooks.progress(p);
    }
    if (hooks.periodic_due(sys_.step_count())) {
      store_state();
      hooks.periodic(sys_);
    }
    if (stable >= plan_.confine_hold_steps) {
      held = true;
      break;
    }
  }
  cemented_ = sys_.cement_pending_bonds();
  // Zero the strains and start the platens.
  for (int a = 0; a < nd_; ++a) size0_[std::size_t(a)] = extent(a);
  time0_s_ = sys_.time_s();
  bonds_at_start_ = sys_.intact_bond_count();
  const int ax = axial();
  const double v = plan_.strain_rate_per_s * size0_[std::size_t(ax)] / 2;
  Vec3 up = Vec3::Zero();
  up[ax] = v;
  sys_.set_wall_velocity(2 * ax, up);
  sys_.set_wall_velocity(2 * ax + 1, -up);
  for (int a = 0; a < ax; ++a)
    for (int side = 0; side < 2; ++side) sys_.set_wall_servo_integral(2 * a + side, plan_.servo_integral_gain);
  phase_ = TestPhase::Loading;
  samples_.push_back(measure());
  return held;
}

void CompressionTest::load(const RunHooks& hooks) {
  if (phase_ == TestPhase::Confining) throw InputError("compression test: confine() first");
  const auto t0 = std::chrono::steady_clock::now();
  const long start = sys_.step_count();
  const long sample = plan_.sample_every;
  while (phase_ == TestPhase::Loading && sys_.step_count() < plan_.max_steps) {
    sys_.step();
    record_breaks(true);
    const long s = sys_.step_count();
    {
      const StressStrainSample now = measure();
      sum_s1_ += now.sigma1_pa;
      sum_s3_ += now.sigma3_pa;
      ++sum_n_;
    }
    if (s % sample == 0) {
      StressStrainSample m = measure();
      m.sigma1_pa = sum_s1_ / double(sum_n_);
      m.sigma3_pa = sum_s3_ / double(sum_n_);
      m.q_pa = m.sigma1_pa - m.sigma3_pa;
      sum_s1_ = sum_s3_ = 0;
      sum_n_ = 0;
      samples_.push_back(m);
      if (m.q_pa > q_max_) {
        q_max_ = m.q_pa;
        q_max_index_ = int(samples_.size()) - 1;
      }
      // The peak: q 5% below its running maximum, once the deviator is a real load (a tenth of P3:
      // the first samples of q are a few kPa of contact chatter).
      if (peak_index_ < 0 && q_max_ > 0.1 * plan_.confining_stress_pa && m.q_pa < (1 - plan_.peak_drop) * q_max_)
        peak_index_ = q_max_index_;
      if (m.axial_strain >= end_strain()) phase_ = TestPhase::Done;
    }
    if (hooks.progress && hooks.progress_every > 0 && s % hooks.progress_every == 0) {
      Progress p;
      p.step = s;
      p.figure = measure().axial_strain;
      p.target = end_strain();
      p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double done = p.figure / p.target;
      const double strain_per_step = plan_.strain_rate_per_s * sys_.dt_s();
      p.eta_s = s > start && done < 1 ? p.elapsed_s / double(s - start) * (p.target - p.figure) / strain_per_step : -1;
      hooks.progress(p);
    }
    if (hooks.periodic_due(s)) {
      store_state();
      hooks.periodic(sys_);
    }
  }
  store_state();
}

double CompressionTest::confining_max_deviation() const {
  double d = 0;
  for (const auto& s : samples_)
    d = std::max(d, std::abs(s.sigma3_pa - plan_.confining_stress_pa) / plan_.confining_stress_pa);
  return d;
}

// ---- state as text: doubles in hexadecimal (exact), one record a line ----
namespace {
std::string hx(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}
struct Tokens {
  std::istringstream in;
  std::string source;
  std::string next() {
    std::string t;
    if (!(in >> t)) throw InputError("checkpoint: the compression test's state is truncated");
    return t;
  }
  double d() {
    const std::string t = next();
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end) throw InputError("checkpoint: bad number '" + t + "' in the compression test's state");
    return v;
  }
  long l() {
    const std::string t = next();
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end) throw InputError("checkpoint: bad integer '" + t + "' in the compression test's state");
    return v;
  }
};
}  // namespace

void CompressionTest::store_state() {
  std::ostringstream o;
  o << "compression-test 2\n" << int(phase_) << ' ' << hx(time0_s_) << ' ' << bonds_at_start_ << ' ' << broken_confining_
    << ' ' << confine_steps_ << ' ' << hx(q_max_) << ' ' << q_max_index_ << ' ' << peak_index_ << ' ' << broken_t_ << ' '
    << broken_s_ << ' ' << hx(sum_s1_) << ' ' << hx(sum_s3_) << ' ' << sum_n_ << ' ' << cemented_ << '\n';
  for (double v : size0_) o << hx(v) << ' ';
  o << '\n' << samples_.size() << '\n';
  for (const auto& s : samples_)
    o << s.step << ' ' << hx(s.time_s) << ' ' << hx(s.axial_strain) << ' ' << hx(s.lateral_strain) << ' '
      << hx(s.volumetric_strain) << ' ' << hx(s.sigma1_pa) << ' ' << hx(s.sigma3_pa) << ' ' << hx(s.q_pa) << ' '
      << s.broken << ' ' << s.broken_tension << ' ' << s.broken_shear << '\n';
  o << cracks_.size() << '\n';
  for (const auto& c : cracks_) {
    const auto& e = c.event;
    o << e.bond << ' ' << e.step << ' ' << int(e.mode) << ' ';
    for (int a = 0; a < 3; ++a) o << hx(e.point_m[a]) << ' ' << hx(e.normal[a]) << ' ';
    o << hx(c.axial_strain) << ' ' << hx(c.length_m) << ' ' << c.grain_a << ' ' << c.grain_b << '\n';
  }
  sys_.set_protocol_state(o.str());
}

void CompressionTest::restore_state() {
  Tokens t{std::istringstream(sys_.protocol_state()), "checkpoint"};
  if (t.next() != "compression-test") throw InputError("checkpoint: it holds no compression test state (another app or stage wrote it)");
  const long version = t.l();  // 2 added the count of bonds cemented after confining
  if (version != 1 && version != 2) throw InputError("checkpoint: compression test state version " + std::to_string(version) + " is not supported");
  const long ph = t.l();
  if (ph < 0 || ph > 2) throw InputError("checkpoint: bad compression test phase");
  phase_ = TestPhase(ph);
  time0_s_ = t.d();
  bonds_at_start_ = t.l();
  broken_confining_ = t.l();
  confine_steps_ = t.l();
  q_max_ = t.d();
  q_max_index_ = int(t.l());
  peak_index_ = int(t.l());
  broken_t_ = t.l();
  broken_s_ = t.l();
  sum_s1_ = t.d();
  sum_s3_ = t.d();
  sum_n_ = t.l();
  cemented_ = version >= 2 ? t.l() : 0;
  for (double& v : size0_) v = t.d();
  const long ns = t.l();
  if (ns < 0 || ns > 100'000'000) throw InputError("checkpoint: bad sample count");
  samples_.assign(std::size_t(ns), {});
  for (auto& s : samples_) {
    s.step = t.l();
    s.time_s = t.d(); s.axial_strain = t.d(); s.lateral_strain = t.d(); s.volumetric_strain = t.d();
    s.sigma1_pa = t.d(); s.sigma3_pa = t.d(); s.q_pa = t.d();
    s.broken = t.l(); s.broken_tension = t.l(); s.broken_shear = t.l();
  }
  const long nc = t.l();
  if (nc < 0 || nc > long(sys_.bond_count())) throw InputError("checkpoint: bad crack count");
  cracks_.assign(std::size_t(nc), {});
  for (auto& c : cracks_) {
    auto& e = c.event;
    e.bond = int(t.l());
    if (e.bond < 0 || std::size_t(e.bond) >= sys_.bond_count()) throw InputError("checkpoint: crack of an unknown bond");
    e.step = t.l();
    const long m = t.l();
    if (m != 1 && m != 2) throw InputError("checkpoint: bad crack mode");
    e.mode = BondBreak(m);
    for (int a = 0; a < 3; ++a) {
      e.point_m[a] = t.d();
      e.normal[a] = t.d();
    }
    c.axial_strain = t.d();
    c.length_m = t.d();
    c.grain_a = t.l();
    c.grain_b = t.l();
  }
  if (q_max_index_ >= int(samples_.size()) || peak_index_ >= int(samples_.size()))
    throw InputError("checkpoint: bad peak index in the compression test's state");
}

}  // namespace sedrock::dem
