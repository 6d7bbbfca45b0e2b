// System's walls (system.hpp, "walls (SI)"): adding planes and boxes, their motion and servo
// settings, and their forces in SI. The walls' own state and motion: wall_set.cpp.
#include "sedrock/dem/system.hpp"

#include <cmath>

#include "sedrock/dem/errors.hpp"
#include "system_checks.hpp"

namespace sedrock::dem {

using detail::require_finite_nonneg;
using detail::require_finite_positive;

int System::add_wall(const Vec3& point_m, const Vec3& normal) {
  if (!point_m.allFinite() || !normal.allFinite() || normal.norm() == 0)
    throw InputError("wall: point and normal must be finite, normal non-zero");
  Wall w;
  w.point = point_m / L_;
  w.normal = normal.normalized();
  w.contact = law_;  // replaced at initialize() if not yet initialized
  w.area = 1.0 / (L_ * L_);
  return walls_.add(w, p_.size());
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
        Wall& w = walls_.planes[std::size_t(first + 2 * a + side)];
        w.area_walls = span;
        w.area_factor = nd == 2 ? config_.disk_thickness_m / L_ : 1.0;
      }
    }
}

void System::set_wall_velocity(int i, const Vec3& v) {
  walls_.planes.at(std::size_t(i)).mode = v.squaredNorm() > 0 ? WallMode::Velocity : WallMode::Fixed;
  walls_.planes[std::size_t(i)].velocity = v / V_;
}

void System::set_wall_servo(int i, double target, double gain, double vmax) {
  auto& w = walls_.planes.at(std::size_t(i));
  w.mode = WallMode::Servo;
  const double stress_unit = F_ / (L_ * L_);
  w.servo_target_stress = target / stress_unit;
  w.servo_gain = gain * stress_unit / V_;
  w.servo_max_speed = vmax / V_;
}

void System::set_wall_servo_integral(int i, double ki) {
  if (!std::isfinite(ki) || ki < 0 || ki > 0.5) throw InputError("'servo_integral_gain' must lie in [0, 0.5]");
  walls_.planes.at(std::size_t(i)).servo_integral_gain = ki;
  walls_.planes[std::size_t(i)].servo_error_sum = 0;
}

void System::set_wall_servo_pfc(int i, double target, double alpha_s, double vmax) {
  if (!std::isfinite(alpha_s) || !(alpha_s > 0) || alpha_s > 0.8)
    throw InputError("'servo_alpha' must lie in (0, 0.8], got " + std::to_string(alpha_s));
  require_finite_positive(vmax, "servo max speed");
  if (!std::isfinite(target)) throw InputError("servo target stress must be finite");
  set_wall_servo(i, target, 0.0, vmax);
  walls_.planes[std::size_t(i)].servo_alpha = alpha_s;
}

void System::set_wall_area(int i, double area_m2) {
  require_finite_positive(area_m2, "wall area");
  walls_.planes.at(std::size_t(i)).area = area_m2 / (L_ * L_);
}

void System::set_wall_friction(int i, double mu) {
  require_finite_nonneg(mu, "wall friction");
  set_law_friction(walls_.planes.at(std::size_t(i)).contact, mu);
  walls_.mark_friction_given(std::size_t(i));
}

Vec3 System::wall_point_m(int i) const { return walls_.planes.at(std::size_t(i)).point * L_; }
double System::wall_normal_force_N(int i) const { return walls_.planes.at(std::size_t(i)).normal_force() * F_; }
double System::wall_stress_pa(int i) const {
  return walls_.planes.at(std::size_t(i)).stress() * F_ / (L_ * L_);
}

}  // namespace sedrock::dem
