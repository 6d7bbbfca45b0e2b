// 2D as a first-class path: the neighbour list with disks (against brute force, with bonds listed
// whatever their stretch), restitution of two disks against the closed form of the linear dashpot,
// rotation (an off-centre impact spins equal disks equally, about z only), and the PFC servo on a
// column of disks.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/neighbor_list.hpp"
#include "sedrock/dem/random.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

TEST(TwoD, NeighbourListOfDisksMatchesBruteForceAndKeepsBonds) {
  Random rng(3);
  Particles p;
  const int n = 900;
  p.resize(n);
  for (int i = 0; i < n; ++i) {
    p.tag[std::size_t(i)] = i;
    p.id[std::size_t(i)] = i;
    p.x[std::size_t(i)] = Vec3(rng.uniform(0, 40), rng.uniform(0, 60), 0);
    p.r[std::size_t(i)] = rng.uniform(0.5, 0.65);
  }
  // Two bonds: one between touching-range neighbours, one between grains far apart (a bond
  // stretched beyond the list's range must still be listed, exactly once).
  BondList bonds;
  auto add = [&](int a, int b) {
    bonds.tag_a.push_back(std::min(a, b));
    bonds.tag_b.push_back(std::max(a, b));
    bonds.constants.push_back({});
    bonds.shear.push_back(Vec3::Zero());
    bonds.state.push_back(0);
    bonds.break_step.push_back(-1);
  };
  int near_a = -1, near_b = -1;
  for (int i = 0; i < n && near_a < 0; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((p.x[std::size_t(i)] - p.x[std::size_t(j)]).norm() < p.r[std::size_t(i)] + p.r[std::size_t(j)] + 0.1) {
        near_a = i;
        near_b = j;
        break;
      }
  ASSERT_GE(near_a, 0);
  add(near_a, near_b);
  add(0, n - 1);
  NeighborList nl;
  nl.skin = 0.3;
  nl.build(p, 2, true, {}, &bonds);
  long brute = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double c = p.r[std::size_t(i)] + p.r[std::size_t(j)] + 0.3;
      if ((p.x[std::size_t(i)] - p.x[std::size_t(j)]).squaredNorm() < c * c) ++brute;
    }
  const bool far_in_range = (p.x[0] - p.x[std::size_t(n - 1)]).norm() < p.r[0] + p.r[std::size_t(n - 1)] + 0.3;
  EXPECT_EQ(long(nl.pair_count()), brute + (far_in_range ? 0 : 1));
  int bonded = 0;
  for (std::size_t k = 0; k < nl.pair_count(); ++k)
    if (nl.touching[k] == 2) {
      ++bonded;
      EXPECT_GE(nl.bond_of[k], 0);
    }
  EXPECT_EQ(bonded, 2);
}

TEST(TwoD, DiskRestitutionMatchesTheLinearDashpot) {
  SystemConfig c;
  c.dimension = 2;
  c.gravity_m_s2 = Vec3::Zero();
  c.dimensionless = false;
  c.material.kn_N_m = 1e5;
  c.material.kt_N_m = 0;
  c.material.friction = 0;
  c.material.gamma_n_per_s = 2000;
  c.dt_s = 1e-7;
  System s(c);
  const double r = 1e-3;
  s.add_grain(Vec3(0, 0, 0), r, 0);
  s.add_grain(Vec3(2 * r + 1e-5, 0, 0), r, 1);
  s.set_velocity(0, Vec3(0.1, 0, 0));
  s.set_velocity(1, Vec3(-0.1, 0, 0));
  for (int k = 0; k < 200000 && s.velocity_m_s(0).x() > 0; ++k) s.step();
  for (int k = 0; k < 20000; ++k) s.step();  // until apart
  const double m = s.particles().m[0];
  const double e_closed = restitution_linear_dashpot(c.material.kn_N_m, m / 2, c.material.gamma_n_per_s * m / 2);
  const double e = (s.velocity_m_s(1).x() - s.velocity_m_s(0).x()) / 0.2;
  // 1%: the closed form is for the continuous spring-dashpot; dt resolves the contact by ~1,000 steps.
  EXPECT_NEAR(e, e_closed, 0.01 * e_closed);
  // In 2D the motion stays in the plane and spins only about z.
  EXPECT_EQ(s.velocity_m_s(0).z(), 0.0);
  EXPECT_EQ(s.angular_velocity_rad_s(0).x(), 0.0);
}

TEST(TwoD, OffCentreImpactSpinsDisksAboutZOnly) {
  SystemConfig c;
  c.dimension = 2;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.kn_N_m = 1e5;
  c.material.kt_N_m = 6.6e4;
  c.material.friction = 0.6;
  c.dt_s = 1e-7;
  System s(c);
  const double r = 1e-3;
  s.add_grain(Vec3(0, 0, 0), r, 0);
  s.add_grain(Vec3(2 * r - 1e-6, 0.5 * r, 0), r, 1);
  s.set_velocity(0, Vec3(0.1, 0.05, 0));
  s.run(20000);
  const Vec3 w0 = s.angular_velocity_rad_s(0), w1 = s.angular_velocity_rad_s(1);
  EXPECT_NE(w0.z(), 0.0);
  EXPECT_EQ(w0.x(), 0.0);
  EXPECT_EQ(w0.y(), 0.0);
  EXPECT_NEAR(w0.z() / w1.z(), 1.0, 1e-6);  // equal disks at one contact receive equal torques
}

TEST(TwoD, ServoHoldsADiskColumnAtItsTarget) {
  SystemConfig c;
  c.dimension = 2;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.kn_N_m = 4e10;
  c.material.kt_N_m = 2.65e10;
  c.material.local_damping = 0.5;
  c.material.density_kg_m3 = 2646;
  c.dt_s = 1.5e-8;
  System s(c);
  const double r = 0.23e-3;
  for (int k = 0; k < 10; ++k) s.add_grain(Vec3(r, r + 2 * r * k, 0), r, k);
  s.add_wall(Vec3::Zero(), Vec3::UnitY());
  const int lid = s.add_wall(Vec3(0, 20 * r, 0), -Vec3::UnitY());
  s.set_wall_area(lid, 2 * r * 1.0);
  s.set_wall_area(0, 2 * r * 1.0);
  s.set_wall_servo_pfc(lid, 28e6, 0.5, 0.5);
  s.run(40000);
  // 1%: the servo's job in the compression test; a stiff column (10 contacts in series) settles.
  EXPECT_NEAR(s.wall_stress_pa(lid), 28e6, 0.01 * 28e6);
  EXPECT_NEAR(s.wall_stress_pa(0), 28e6, 0.01 * 28e6);
}
