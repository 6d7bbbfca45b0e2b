// Verification against closed forms: normal restitution of the linear spring-dashpot, an oblique
// impact that slides (Coulomb: Δv_t = μ Δv_n), and energy conservation of undamped collisions.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/random.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

namespace {
constexpr double kR = 1e-4, kRho = 2650, kKn = 100;
double sphere_mass(double r) { return 4.0 / 3.0 * M_PI * kRho * r * r * r; }

SystemConfig no_gravity(double dt) {
  SystemConfig c;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.density_kg_m3 = kRho;
  c.material.kn_N_m = kKn;
  c.material.kt_N_m = 66;
  c.dt_s = dt;
  return c;
}
}  // namespace

// Tolerance 1%: velocity Verlet at dt = T/200 resolves the half-period well; the closed form
// assumes contact ends when the overlap returns to zero (the force is not clamped), as ours.
TEST(Verification, NormalRestitutionMatchesLinearDashpot) {
  for (double e_target : {0.9, 0.5, 0.2}) {
    const double m = sphere_mass(kR), meff = m / 2;
    const double lnE = std::log(e_target);
    const double zeta = -lnE / std::sqrt(M_PI * M_PI + lnE * lnE);
    const double gamma = 2 * zeta * std::sqrt(kKn * meff) / meff;  // c = meff gamma
    SystemConfig c = no_gravity(std::sqrt(m / kKn) / 200);
    c.material.gamma_n_per_s = gamma;
    System s(c);
    s.add_grain(Vec3(0, 0, 0), kR, 0);
    s.add_grain(Vec3(2.01 * kR, 0, 0), kR, 1);
    s.set_velocity(0, Vec3(0.01, 0, 0));
    s.set_velocity(1, Vec3(-0.01, 0, 0));
    for (int k = 0; k < 20000; ++k) s.step();
    const double v_after = s.velocity_m_s(1).x() - s.velocity_m_s(0).x();
    const double e = v_after / 0.02;
    EXPECT_NEAR(e, restitution_linear_dashpot(kKn, meff, meff * gamma), 0.01) << "target " << e_target;
    EXPECT_NEAR(e, e_target, 0.01);
  }
}

TEST(Verification, ObliqueImpactSlidesAtCoulombLimit) {
  // Elastic normal, friction 0.3: a sphere hits the floor with v_t >> μ v_n: it slides throughout,
  // so the tangential impulse is μ times the normal impulse: Δv_t = μ · 2 v_n.
  const double m = sphere_mass(kR);
  SystemConfig c = no_gravity(std::sqrt(m / kKn) / 200);
  c.material.friction = 0.3;
  System s(c);
  s.add_grain(Vec3(0, 0, 1.001 * kR), kR, 0);
  const int floor = s.add_wall(Vec3::Zero(), Vec3::UnitZ());
  s.set_velocity(0, Vec3(0.05, 0, -0.01));
  double max_excess = 0;
  bool touched = false;
  for (int k = 0; k < 20000; ++k) {
    s.step();
    const Vec3 f = s.wall(floor).force * s.scales().force_N();
    const double fn = -f.z(), ft = std::hypot(f.x(), f.y());
    if (fn > 0) {
      touched = true;
      max_excess = std::max(max_excess, ft - 0.3 * fn);
    }
  }
  ASSERT_TRUE(touched);
  EXPECT_LE(max_excess, 1e-12);  // |Ft| <= μ Fn at every step (Eq. 8)
  // Loose. The tangential spring saturates from the first contact step (kt·v_t·dt ≈ 1.7e-7 N per
  // step against μ·kn·v_n·dt ≈ 1.6e-8 N) and the slip never reverses (0.05 → 0.029 m/s), so every
  // step's Ft is exactly μ·Fn and Δv_x = μ·Δv_z to round-off. A 1-D replay of this velocity-Verlet
  // contact (≈628 steps at dt = √(m/kn)/200) lands 2e-9 m/s (v_z) and 6e-10 m/s (v_x) off the
  // closed forms. 2e-4 (2% of v_n, 3% of Δv_x = 0.006) only rejects a wrong law (e.g. Δv_t = μ v_n).
  EXPECT_NEAR(s.velocity_m_s(0).z(), 0.01, 2e-4);  // elastic rebound
  EXPECT_NEAR(s.velocity_m_s(0).x(), 0.05 - 0.3 * 0.02, 2e-4);
  // The friction impulse spins the sphere: I Δω = r J_t, I = 2/5 m r^2.
  // Loose: the torque's lever arm is r exactly (not r − overlap) and Ft = μ·Fn at every step, so
  // I Δω = r Σ Ft dt holds to round-off; the replay is 1e-7 (relative) off 2.5·μ·2v_n/r = 150 rad/s.
  // 2% (3 rad/s) only guards against a wrong law (a disc's I = m r²/2 would read 20% low).
  EXPECT_NEAR(s.angular_velocity_rad_s(0).y(), 0.3 * 0.02 * 2.5 / kR, 0.02 * 0.3 * 0.02 * 2.5 / kR);
}

// Bound: relative energy drift < 2e-3 over 200 collision times at dt = T/100 (velocity Verlet
// has bounded energy error O(dt²); frictionless so no physical dissipation).
TEST(Verification, UndampedCollisionsConserveEnergy) {
  const double m = sphere_mass(kR);
  SystemConfig c = no_gravity(std::sqrt(m / kKn) / 100);
  c.material.friction = 0;
  c.material.kt_N_m = 0;
  System s(c);
  Random rng(2);
  int id = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) {
        s.add_grain(Vec3(3e-4 * (i + 1), 3e-4 * (j + 1), 3e-4 * (k + 1)), kR, id);
        s.set_velocity(id, Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)));
        ++id;
      }
  Box b;
  b.hi = {1.5e-3, 1.5e-3, 1.5e-3};
  s.add_box_walls(b);
  s.initialize();
  const double e0 = s.kinetic_energy_J() + s.elastic_energy_J();
  double worst = 0;
  for (int k = 0; k < 40000; ++k) {
    s.step();
    if (k % 100 == 0) worst = std::max(worst, std::abs(s.kinetic_energy_J() + s.elastic_energy_J() - e0) / e0);
  }
  EXPECT_LT(worst, 2e-3);
  EXPECT_GT(s.neighbor_builds(), 1);  // the grains did move about
}
