// Periodic lateral boundaries: the Verlet list across the boundary against brute force with the
// minimum image, a collision across the boundary equal to the same collision inside the box, a
// periodic run's restart, and no walls on a periodic axis.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/neighbor_list.hpp"
#include "sedrock/dem/random.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

namespace {
constexpr double kR = 1e-4, kRho = 2650, kKn = 100;

SystemConfig periodic_xy(double period_m) {
  SystemConfig c;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.density_kg_m3 = kRho;
  c.material.kn_N_m = kKn;
  c.material.kt_N_m = 66;
  c.material.friction = 0.6;
  c.material.gamma_n_per_s = 1e4;
  c.dt_s = 1e-6;
  c.skin_m = 0.3 * kR;
  c.periodic = {true, true, false};
  c.period_lo_m = {0, 0, 0};
  c.period_hi_m = {period_m, period_m, 0};
  return c;
}
}  // namespace

// Every pair within r_i + r_j + skin through the nearest image is listed exactly once, with the
// image that brings it within range (pairs across x, across y and across the corner).
TEST(Periodic, NeighbourListMatchesMinimumImageBruteForce) {
  Random rng(21);
  const int n = 900;
  const double L = 20;
  Particles p;
  p.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    p.tag[std::size_t(i)] = i;
    p.id[std::size_t(i)] = i;
    // Some centres a little outside the period: the build wraps them.
    p.x[std::size_t(i)] = Vec3(rng.uniform(-0.5, L + 0.5), rng.uniform(0, L), rng.uniform(0, 10));
    p.r[std::size_t(i)] = rng.uniform(0.5, 1.0);
  }
  Periodicity per;
  per.on = {true, true, false};
  per.lo = {0, 0, 0};
  per.len = {L, L, 0};
  NeighborList nl;
  nl.skin = 0.3;
  nl.build(p, 3, false, {}, nullptr, 2, per);
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(p.x[std::size_t(i)].x(), 0.0);
    EXPECT_LT(p.x[std::size_t(i)].x(), L);
  }
  auto min_image = [&](Vec3 d) {
    for (int a = 0; a < 2; ++a) d[a] -= L * std::round(d[a] / L);
    return d;
  };
  long brute = 0, across = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double c = p.r[std::size_t(i)] + p.r[std::size_t(j)] + 0.3;
      const Vec3 raw = p.x[std::size_t(j)] - p.x[std::size_t(i)];
      if (min_image(raw).squaredNorm() < c * c) {
        ++brute;
        across += raw.squaredNorm() >= c * c;
      }
    }
  EXPECT_EQ(long(nl.pair_count()), brute);
  EXPECT_GT(across, 20);  // the test does exercise the boundary
  ASSERT_EQ(nl.image.size(), nl.pair_count());
  for (int i = 0; i < n; ++i)
    for (int k = nl.offsets[std::size_t(i)]; k < nl.offsets[std::size_t(i) + 1]; ++k) {
      const int j = nl.partners[std::size_t(k)];
      const Vec3 d = p.x[std::size_t(j)] + per.shift(nl.image[std::size_t(k)]) - p.x[std::size_t(i)];
      const double c = p.r[std::size_t(i)] + p.r[std::size_t(j)] + 0.3;
      EXPECT_LT(d.squaredNorm(), c * c);
    }
  // A period shorter than three cells is refused.
  Periodicity tiny = per;
  tiny.len = {5, 5, 0};
  EXPECT_THROW(nl.build(p, 3, false, {}, nullptr, 1, tiny), InputError);
}

// Two grains colliding head-on across x = 0 feel, step by step, exactly the forces of the same
// pair colliding in the middle of the box (the trajectories agree to round-off of the shift).
TEST(Periodic, CollisionAcrossTheBoundaryEqualsOneInside) {
  const double L = 2e-3;
  auto run = [&](double x0) {
    System s(periodic_xy(L));
    s.add_grain(Vec3(x0 - 1.05 * kR, 1e-3, 1e-3), kR, 0);
    s.add_grain(Vec3(x0 + 1.05 * kR, 1e-3, 1e-3), kR, 1);
    s.set_velocity(0, Vec3(0.01, 0.002, 0));
    s.set_velocity(1, Vec3(-0.01, 0, 0));
    s.initialize();
    std::vector<Vec3> v;
    for (int k = 0; k < 3000; ++k) {
      s.step();
      v.push_back(s.velocity_m_s(0));
    }
    return v;
  };
  const auto inside = run(1e-3), across = run(0.0);
  ASSERT_EQ(inside.size(), across.size());
  double worst = 0;
  for (std::size_t k = 0; k < inside.size(); ++k) worst = std::max(worst, (inside[k] - across[k]).norm());
  EXPECT_LT(worst, 1e-9);  // m/s; positions differ by L only through round-off of the wrap
  // The grains did collide: the x velocity reversed.
  EXPECT_LT(inside.back().x(), 0.0);
}

// A periodic run's checkpoint restarts bitwise (the images are part of the list), and the box's
// walls skip the periodic axes: only the floor and the lid are made.
TEST(Periodic, RestartIsBitwiseAndNoWallsAcrossThePeriod) {
  const double L = 1.5e-3;
  SystemConfig c = periodic_xy(L);
  c.gravity_m_s2 = Vec3(0, 0, -9.81);
  c.threads = 2;
  System s(c);
  Random rng(3);
  for (int i = 0; i < 300; ++i)
    s.add_grain(Vec3(rng.uniform(0, L), rng.uniform(0, L), rng.uniform(0.2e-3, 3e-3)), rng.uniform(0.7, 1.0) * kR, i);
  Box box;
  box.hi = {L, L, 4e-3};
  s.add_box_walls(box, true, false);
  EXPECT_EQ(s.wall_count(), 2);
  s.run(4000);
  const std::string path = testing::TempDir() + "/periodic_restart.bin";
  s.save_checkpoint(path);
  System r = System::load_checkpoint(path);
  s.run(3000);
  r.run(3000);
  for (std::size_t i = 0; i < s.size(); ++i) ASSERT_EQ(s.position_m(int(i)), r.position_m(int(i))) << i;
  const Pack pk = s.to_pack(box);
  for (const auto& g : pk.grains) {
    EXPECT_GE(g.x, 0.0);
    EXPECT_LT(g.x, L);
    EXPECT_GE(g.y, 0.0);
    EXPECT_LT(g.y, L);
  }
  std::filesystem::remove(path);
  SystemConfig bad = periodic_xy(L);
  bad.period_hi_m[0] = -1;
  EXPECT_THROW(System::validate_config(bad), InputError);
}
