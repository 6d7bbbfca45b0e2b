// Verification: free fall (exact for velocity Verlet), terminal velocity under fluid drag,
// a sphere at rest on a floor and a disk at rest on a wall with overlap m g / Kn.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

namespace {
SystemConfig base(int dim) {
  SystemConfig c;
  c.dimension = dim;
  c.material.density_kg_m3 = 2650;
  c.material.kn_N_m = 100;
  c.dt_s = 1e-6;
  c.gravity_m_s2 = dim == 3 ? Vec3(0, 0, -9.81) : Vec3(0, -9.81, 0);
  return c;
}
}  // namespace

TEST(Verification, FreeFallIsExact) {
  System s(base(3));
  s.add_grain(Vec3(0, 0, 1.0), 1e-4, 0);
  s.run(10000);
  const double t = 1e-2;
  // Velocity Verlet is exact under a constant force: 1e-12 is the round-off of 1e4 steps.
  EXPECT_NEAR(s.position_m(0).z(), 1.0 - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(s.velocity_m_s(0).z(), -9.81 * t, 1e-12);
}

TEST(Verification, TerminalVelocityUnderDrag) {
  // m dv/dt = -m g - α m v  =>  v(t) = -(g/α)(1 - e^{-αt}); tolerance O(dt²) ~ 1e-6 relative.
  SystemConfig c = base(3);
  c.material.alpha_per_s = 100;
  System s(c);
  s.add_grain(Vec3(0, 0, 1.0), 1e-4, 0);
  s.run(30000);
  const double t = 0.03;
  EXPECT_NEAR(s.velocity_m_s(0).z(), -(9.81 / 100) * (1 - std::exp(-100 * t)), 1e-6);
}

TEST(Verification, DragOnTheSpinDecaysItOrNotAsTheSwitchSays) {
  // I dω/dt = -α I ω  =>  ω(t) = ω0 e^{-αt} with material.spin_drag (the default); without it a free
  // sphere keeps its spin exactly while its velocity still decays (the LAMMPS job's drag).
  for (const bool spin_drag : {true, false}) {
    SystemConfig c = base(3);
    c.gravity_m_s2 = Vec3::Zero();
    c.material.alpha_per_s = 100;
    c.material.spin_drag = spin_drag;
    System s(c);
    s.add_grain(Vec3::Zero(), 1e-4, 0);
    s.set_velocity(0, Vec3(1, 0, 0));
    s.set_angular_velocity(0, Vec3(0, 0, 50));
    s.run(10000);
    const double decay = std::exp(-100 * 0.01);
    EXPECT_NEAR(s.velocity_m_s(0).x(), decay, 1e-6);
    if (spin_drag) EXPECT_NEAR(s.angular_velocity_rad_s(0).z(), 50 * decay, 50e-6);
    else EXPECT_DOUBLE_EQ(s.angular_velocity_rad_s(0).z(), 50.0);
  }
}

TEST(Verification, SphereAtRestOnFloor) {
  SystemConfig c = base(3);
  c.material.gamma_n_per_s = 5e4;
  System s(c);
  const double r = 1e-4;
  s.add_grain(Vec3(0, 0, r), r, 0);
  s.add_wall(Vec3::Zero(), Vec3::UnitZ());
  s.run(50000);
  const double m = 4.0 / 3.0 * M_PI * 2650 * r * r * r;
  const double overlap = r - s.position_m(0).z();
  // 1e-6 relative: the damped bounce falls below 1e-6 within a few thousand of the 50,000 steps;
  // then Kn·δ = m g holds up to round-off.
  EXPECT_NEAR(overlap, m * 9.81 / 100, 1e-6 * m * 9.81 / 100);
  EXPECT_NEAR(s.wall_normal_force_N(0), m * 9.81, 1e-6 * m * 9.81);
}

TEST(Verification, DiskAtRestOnWall2D) {
  SystemConfig c = base(2);
  c.material.gamma_n_per_s = 5e4;
  c.disk_thickness_m = 1e-3;
  System s(c);
  const double r = 2e-4;
  s.add_grain(Vec3(0, r, 0), r, 0);
  s.add_wall(Vec3::Zero(), Vec3::UnitY());
  s.run(50000);
  const double m = M_PI * 2650 * r * r * 1e-3;
  const double overlap = r - s.position_m(0).y();
  EXPECT_NEAR(overlap, m * 9.81 / 100, 1e-6 * m * 9.81 / 100);  // as in 3D: at rest, round-off only
  EXPECT_DOUBLE_EQ(s.position_m(0).z(), 0.0);
}
