// Verification of walls: a moving wall carries its velocity into contacts; a servo wall drives
// the stress on it to the target (a single grain between a floor and a servo lid).
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

TEST(Walls, MovingWallPosition) {
  SystemConfig c;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.kn_N_m = 100;
  System s(c);
  s.add_grain(Vec3(0, 0, 1e-3), 1e-4, 0);
  const int w = s.add_wall(Vec3(0, 0, 2e-3), -Vec3::UnitZ());
  s.set_wall_velocity(w, Vec3(0, 0, -0.01));
  s.run(1000);
  EXPECT_NEAR(s.wall_point_m(w).z(), 2e-3 - 0.01 * 1000 * c.dt_s, 1e-12);  // round-off of 1,000 updates
}

TEST(Walls, ServoReachesTargetStress) {
  SystemConfig c;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.kn_N_m = 100;
  c.material.gamma_n_per_s = 5e4;
  System s(c);
  const double r = 1e-4;
  s.add_grain(Vec3(0, 0, r), r, 0);
  s.add_wall(Vec3::Zero(), Vec3::UnitZ());
  const int lid = s.add_wall(Vec3(0, 0, 2 * r + 2e-7), -Vec3::UnitZ());
  const double area = 4 * r * r, target = 50.0;  // Pa: force 2e-6 N, overlap 2e-8 m per contact
  s.set_wall_area(lid, area);
  // Gain: the wall closes a stress error in ~200 steps: dσ/dx = kn/(2A) (two springs in series).
  const double gain = 2 * area / c.material.kn_N_m / (200 * c.dt_s);
  s.set_wall_servo(lid, target, gain, 0.05);
  s.run(60000);
  // Loose: a proportional servo with no drifting load has no steady-state offset. The lid closes its
  // 2e-7 m gap at 2e-4 m/s (~1,000 steps), then the error decays as e^(−t/200 steps): e^(−295) by
  // 60,000. A 1-D replay of this grain and servo is 2e-9 off at 5,000 steps and sits at a round-off
  // floor of ~7e-11 from 10,000 (the lid's step gain·error·dt falls below an ulp of its position).
  // No gravity: the floor carries the lid's force. 1e-3 only rejects a wrong law (area, sign, gain).
  EXPECT_NEAR(s.wall_stress_pa(lid), target, 1e-3 * target);
  EXPECT_NEAR(s.wall_normal_force_N(0), target * area, 1e-3 * target * area);
}

TEST(Walls, TimeStepLimitIsEnforced) {
  SystemConfig c;
  c.material.kn_N_m = 8e10;
  c.dt_s = 1e-6;
  System s(c);
  s.add_grain(Vec3(0, 0, 1e-3), 1e-4, 0);
  EXPECT_THROW(s.initialize(), SimulationError);
  SystemConfig f = c;
  f.allow_large_dt = true;
  System t(f);
  t.add_grain(Vec3(0, 0, 1e-3), 1e-4, 0);
  EXPECT_NO_THROW(t.initialize());
}
