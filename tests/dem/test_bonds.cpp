// Verification of contact bonds (paper Sec. IV): the evaluator against its closed forms (break at
// Sc·A in tension, at Ss·A in shear, then Coulomb sliding at μ Fn), bonds in the System (a pair
// pulled apart breaks at the stretch Sc·A/kn and is recorded), the seeded strength draws, and a
// restart in the middle of a compression test equal to the uninterrupted run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sedrock/dem/bond_law.hpp"
#include "sedrock/dem/bonds.hpp"
#include "sedrock/dem/compression_test.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/specimen.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

namespace {
ContactParams paper_contact() {
  ContactParams p;
  p.kn = 4.0e10;  // N/m: the paper's grain kn = 8e10 twice in series
  p.kt = 2.65e10;
  p.friction = 0.6;
  return p;
}
// Disks of the paper's density and contact stiffnesses, no gravity, time step `dt_s`.
SystemConfig paper_disks(double dt_s) {
  SystemConfig c;
  c.dimension = 2;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.density_kg_m3 = 2646;
  c.material.kn_N_m = 4.0e10;
  c.material.kt_N_m = 2.65e10;
  c.dt_s = dt_s;
  return c;
}
}  // namespace

TEST(BondLaw, TensionBreaksAtNormalStrengthTimesArea) {
  const ContactParams p = paper_contact();
  const double area = 2 * 0.2e-3 * 1.0;  // 2 min(R) t
  BondConstants b;
  b.normal_strength_force = 110e6 * area;
  b.shear_strength_force = 130e6 * area;
  const Vec3 n = Vec3::UnitX();
  Vec3 shear = Vec3::Zero();
  // Pull apart in steps of 1e-10 m: the bond holds until kn·δ reaches Sc·A, then breaks in tension.
  const double dt = 1e-8, v = -1e-10 / dt;
  double overlap = 0, last_tension = 0;
  BondForce f;
  for (int k = 0; k < 100000; ++k) {
    overlap += v * dt;
    f = contact_bond(n, overlap, Vec3(v, 0, 0), shear, 0, dt, p, b, false);
    if (f.broke != BondBreak::None) break;
    last_tension = -f.normal;
  }
  ASSERT_EQ(f.broke, BondBreak::Tension);
  EXPECT_TRUE(f.force_on_b.isZero());  // forces zeroed after a tensile break
  // Within one increment (kn · 1e-10 m = 4 N of 44,000 N).
  EXPECT_NEAR(last_tension, b.normal_strength_force, p.kn * 1e-10);
  EXPECT_NEAR(-p.kn * overlap, b.normal_strength_force, p.kn * 1e-10);
}

TEST(BondLaw, ShearBreaksAtShearStrengthThenSlidesAtMuFn) {
  const ContactParams p = paper_contact();
  const double area = 2 * 0.2e-3;
  BondConstants b;
  b.normal_strength_force = 110e6 * area;
  b.shear_strength_force = 130e6 * area;
  const Vec3 n = Vec3::UnitX();
  const double overlap = 2e-7;  // compressive Fn = 8000 N, μ Fn = 4800 N < Ss·A = 52,000 N
  const double dt = 1e-8, vt = 1e-10 / dt;  // 1e-10 m of shear per step
  Vec3 shear = Vec3::Zero();
  double max_ft = 0;
  BondForce f;
  int k = 0;
  for (; k < 100000; ++k) {
    f = contact_bond(n, overlap, Vec3(0, vt, 0), shear, 0, dt, p, b, false);
    if (f.broke != BondBreak::None) break;
    EXPECT_NEAR(f.normal, p.kn * overlap, 1e-9 * p.kn * overlap);  // no slip, normal unchanged while bonded
    max_ft = std::max(max_ft, std::abs(f.force_on_b.y()));
  }
  ASSERT_EQ(f.broke, BondBreak::Shear);
  EXPECT_NEAR(max_ft, b.shear_strength_force, p.kt * 1e-10);  // within one shear increment (kt · 1e-10 m)
  // After the break: an ordinary contact sliding at μ Fn, from the capped history.
  const double mu_fn = p.friction * p.kn * overlap;
  EXPECT_NEAR(std::abs(f.force_on_b.y()), mu_fn, 1e-9 * mu_fn);  // the cap is exact: round-off only
  for (int j = 0; j < 100; ++j) {
    const ContactForce c = linear_contact(n, overlap, Vec3(0, vt, 0), shear, 0, dt, p);
    EXPECT_TRUE(c.slipping);
    EXPECT_NEAR(std::abs(c.force_on_b.y()), mu_fn, 1e-9 * mu_fn);  // the Coulomb cap: round-off only
  }
}

TEST(BondLaw, UnbreakableBondCarriesAnyTension) {
  const ContactParams p = paper_contact();
  BondConstants b;
  b.normal_strength_force = 1;
  b.shear_strength_force = 1;
  Vec3 shear = Vec3::Zero();
  const BondForce f = contact_bond(Vec3::UnitX(), -1e-6, Vec3::Zero(), shear, 0, 1e-8, p, b, true);
  EXPECT_EQ(f.broke, BondBreak::None);
  EXPECT_NEAR(f.normal, -p.kn * 1e-6, 1e-6);  // kn·δ of 4e4 N: round-off only (1e-6 N)
}

TEST(BondedPair, PulledApartBreaksAtTheStretchOfItsStrengthAndIsRecorded) {
  const SystemConfig c = paper_disks(1e-9);
  System s(c);
  const double r = 0.2e-3;
  s.add_grain(Vec3(0, 0, 0), r, 10);
  s.add_grain(Vec3(2 * r, 0, 0), r, 11);  // touching exactly: bonded at zero force
  const double sc = 1e6, ss = 2e6;  // weak: the break stretch Sc·A/kn = 1e-8 m is resolved by 4e-10 m steps
  s.add_bond(0, 1, sc, ss);
  // Moving apart fast enough that the bond cannot stop them: 0.5 m_eff v² = 1.3e-5 J > (Sc A)²/(2 kn) = 2e-6 J.
  s.set_velocity(0, Vec3(-0.2, 0, 0));
  s.set_velocity(1, Vec3(0.2, 0, 0));
  const double stretch_at_break = sc * 2 * r / c.material.kn_N_m;
  double stretch = 0;
  for (int k = 0; k < 100000 && s.intact_bond_count() == 1; ++k) {
    stretch = (s.position_m(1) - s.position_m(0)).norm() - 2 * r;
    s.step();
  }
  ASSERT_EQ(s.broken_bond_count(BondState::BrokenTension), 1);
  // The break is detected at the first step past the stretch: the stretch before that step lies
  // within one step's relative displacement (<= 0.4 m/s × 1e-9 s) below it.
  EXPECT_LE(stretch, stretch_at_break);
  EXPECT_GE(stretch, stretch_at_break - 0.4 * c.dt_s * 1.0001);  // × 1.0001: round-off margin on that bound
  const auto ev = s.take_bond_breaks();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].mode, BondBreak::Tension);
  EXPECT_NEAR(std::abs(ev[0].normal.x()), 1.0, 1e-12);  // a unit vector along x: round-off only
  // Loose: the event point is x_i + (r_i − overlap/2) n = x_i + (dist/2) n, for equal radii the
  // midpoint itself, from the same positions (the break is found in the force pass after the last
  // drift; the closing kick moves no grain), so the difference is round-off, ~1e-19 m (ulps of
  // 4e-4 m). 1e-6 m (0.5% of R) only rejects a point off by ~R (a grain centre); it could not tell
  // the midpoint from a grain surface (stretch/2 = 5e-9 m).
  EXPECT_NEAR(ev[0].point_m.x(), 0.5 * (s.position_m(0).x() + s.position_m(1).x()), 1e-6);
  EXPECT_NEAR(s.bond_area_m2(0), 2 * r * 1.0, 1e-15);  // 2 min(R) t of 4e-4 m²: round-off only
  EXPECT_EQ(s.bond_grain_id(0, 0), 10);
  EXPECT_EQ(s.bond_grain_id(0, 1), 11);
  EXPECT_THROW(s.add_bond(0, 1, sc, ss), InputError);  // the pair is bonded already
}

TEST(BondStrengths, DrawsHaveTheStatedMeanAndDeviationAndRepeat) {
  BondStrengths st;  // the paper's 110 ± 35 MPa and 130 ± 20 MPa
  long redraws = 0;
  const auto a = draw_bond_strengths(st, 42, 100000, &redraws);
  const auto b = draw_bond_strengths(st, 42, 100000);
  double m1 = 0, m2 = 0, q1 = 0, q2 = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k], b[k]);
    m1 += a[k].first;
    m2 += a[k].second;
  }
  m1 /= double(a.size());
  m2 /= double(a.size());
  for (const auto& p : a) {
    q1 += (p.first - m1) * (p.first - m1);
    q2 += (p.second - m2) * (p.second - m2);
  }
  const double sd1 = std::sqrt(q1 / double(a.size() - 1)), sd2 = std::sqrt(q2 / double(a.size() - 1));
  // 1%: the sampling error of the mean is SD/sqrt(1e5) = 0.3% of SD; a draw <= 0 (1 in 1,200 for Sc)
  // is redrawn, which moves the normal mean by about 0.01%.
  EXPECT_NEAR(m1, 110e6, 0.01 * 110e6);
  EXPECT_NEAR(m2, 130e6, 0.01 * 130e6);
  EXPECT_NEAR(sd1, 35e6, 0.01 * 35e6);
  EXPECT_NEAR(sd2, 20e6, 0.01 * 20e6);
  EXPECT_GT(redraws, 0);
  EXPECT_LT(redraws, 200);  // expected ≈ 84 (1 in 1,200 of 1e5, σ ≈ 9)
  BondStrengths bad = st;
  bad.normal_sd_pa = -1;
  EXPECT_THROW(draw_bond_strengths(bad, 1, 10), InputError);
}

// A saved specimen tested with other strengths (issue 19's sensitivity study): the same pair pulled
// apart breaks at the stretch of its new strength; the genesis's own draw again (same seed, same
// distribution) gives every bond the same limits to the bit; another spread moves them.
TEST(BondedPair, NewStrengthsMoveTheBreakAndTheGenesisDrawRepeats) {
  const SystemConfig c = paper_disks(1e-9);
  const double r = 0.2e-3;
  auto break_stretch = [&](double sc_new) {
    System s(c);
    s.add_grain(Vec3(0, 0, 0), r, 10);
    s.add_grain(Vec3(2 * r, 0, 0), r, 11);
    s.add_bond(0, 1, 1e6, 2e6);
    if (sc_new > 0) s.set_bond_strengths(0, sc_new, 2e6);
    s.set_velocity(0, Vec3(-0.2, 0, 0));
    s.set_velocity(1, Vec3(0.2, 0, 0));
    double stretch = 0;
    for (int k = 0; k < 200000 && s.intact_bond_count() == 1; ++k) {
      stretch = (s.position_m(1) - s.position_m(0)).norm() - 2 * r;
      s.step();
    }
    EXPECT_EQ(s.broken_bond_count(BondState::BrokenTension), 1);
    return stretch;
  };
  // Sc·A/kn: 1e-8 m at 1 MPa, 2e-8 m at 2 MPa; the break is found within one step's relative
  // displacement (0.4 m/s × 1 ns = 4e-10 m) below it.
  EXPECT_NEAR(break_stretch(-1), 1e-8, 4.1e-10);
  EXPECT_NEAR(break_stretch(2e6), 2e-8, 4.1e-10);
  {
    System s(c);
    s.add_grain(Vec3(0, 0, 0), r, 10);
    s.add_grain(Vec3(2 * r, 0, 0), r, 11);
    s.add_bond(0, 1, 1e6, 2e6);
    EXPECT_THROW(s.set_bond_strengths(1, 1e6, 2e6), InputError);   // no bond 1
    EXPECT_THROW(s.set_bond_strengths(0, -1e6, 2e6), InputError);  // negative
    EXPECT_THROW(s.set_bond_strengths(0, 1e6, std::nan("")), InputError);
  }
  // A small bonded box of disks: 60 grains on a lattice, every neighbour pair bonded.
  System s(c);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 6; ++j) s.add_grain(Vec3(2 * r * i, 2 * r * j, 0), r, 6 * i + j);
  const BondStrengths paper;
  const std::uint64_t seed = 1 + 7919;
  install_bonds(s, 1e-9, paper, seed);
  ASSERT_GT(s.bond_count(), 90u);
  std::vector<BondConstants> before(s.bonds().constants);
  redraw_bond_strengths(s, paper, seed);
  for (std::size_t b = 0; b < before.size(); ++b) {
    EXPECT_EQ(s.bonds().constants[b].normal_strength_force, before[b].normal_strength_force);
    EXPECT_EQ(s.bonds().constants[b].shear_strength_force, before[b].shear_strength_force);
  }
  BondStrengths uniform = paper;  // no spread: every bond at the means, Sc·A and Ss·A alike
  uniform.normal_sd_pa = 0;
  uniform.shear_sd_pa = 0;
  EXPECT_EQ(redraw_bond_strengths(s, uniform, seed), 0);
  for (std::size_t b = 0; b < before.size(); ++b) {
    const double ratio = s.bonds().constants[b].shear_strength_force / s.bonds().constants[b].normal_strength_force;
    EXPECT_NEAR(ratio, 130.0 / 110.0, 1e-12);  // the same area for both: round-off only
    EXPECT_NEAR(s.bonds().constants[b].normal_strength_force, s.bonds().constants[0].normal_strength_force,
                1e-12 * s.bonds().constants[0].normal_strength_force);  // equal radii: equal areas
  }
}

namespace {
System small_bonded_specimen(int threads) {
  SpecimenPlan sp;
  sp.size_m = {0.006, 0.009, 0};
  sp.n_grains = 273;
  sp.seed = 5;
  sp.seating_stress_pa = 0.28e6;
  SystemConfig c = paper_disks(1.8e-8);
  c.skin_m = 0.05e-3;
  c.threads = threads;
  SpecimenReport rep;
  System s = make_specimen(sp, c, rep);
  install_bonds(s, 1e-6, BondStrengths{}, 9);
  s.set_grain_friction(0.6);
  s.set_damping(0.5, 0);
  return s;
}

// A disk in a box of four walls: enough for a CompressionTest to check its plan (the specimen's
// genesis is the cost of the tests above, 30x at sanitizer speed, and a plan check needs none).
System boxed_disk() {
  SystemConfig c;
  c.dimension = 2;
  c.gravity_m_s2 = Vec3::Zero();
  c.dt_s = 1.8e-8;
  System s(c);
  s.add_grain(Vec3(1e-3, 1e-3, 0), 0.25e-3, 0);
  s.add_wall(Vec3(0, 0, 0), Vec3::UnitX());
  s.add_wall(Vec3(2e-3, 0, 0), -Vec3::UnitX());
  s.add_wall(Vec3(0, 0, 0), Vec3::UnitY());
  s.add_wall(Vec3(0, 2e-3, 0), -Vec3::UnitY());
  return s;
}
}  // namespace

TEST(CompressionTest, RestartInTheMiddleEqualsTheUninterruptedRun) {
  const System specimen = small_bonded_specimen(1);  // one genesis; each thread count tests it
  for (int threads : {1, 2}) {
    CompressionPlan plan;
    plan.strain_rate_per_s = 60;  // a short test: only the restart is checked here, not quasi-statics
    plan.max_strain = 0.008;
    System a = specimen;
    a.set_threads(threads);
    System b = a;
    CompressionTest ta(a, plan);
    ta.confine();
    ta.load();
    // The same run, checkpointed once during loading (the app's periodic hook), then resumed.
    const std::string path = testing::TempDir() + "/restart_bonds_" + std::to_string(threads) + ".bin";
    CompressionTest tb(b, plan);
    tb.confine();
    const long ckpt_step = b.step_count() + 777;
    RunHooks hooks;
    hooks.periodic_every = 1;
    bool saved = false;
    hooks.periodic = [&](System& s) {
      if (!saved && s.step_count() == ckpt_step) {
        s.save_checkpoint(path);
        saved = true;
      }
    };
    tb.load(hooks);
    ASSERT_TRUE(saved);
    System c = System::load_checkpoint(path);
    CompressionTest second(c, plan);
    second.restore_state();
    second.load();
    ASSERT_GT(ta.cracks().size(), 0u) << "the test should break bonds";
    ASSERT_EQ(ta.samples().size(), second.samples().size());
    for (std::size_t k = 0; k < ta.samples().size(); ++k) {
      EXPECT_EQ(ta.samples()[k].sigma1_pa, second.samples()[k].sigma1_pa);
      EXPECT_EQ(ta.samples()[k].broken, second.samples()[k].broken);
    }
    ASSERT_EQ(ta.cracks().size(), second.cracks().size());
    for (std::size_t k = 0; k < ta.cracks().size(); ++k) {
      EXPECT_EQ(ta.cracks()[k].event.bond, second.cracks()[k].event.bond);
      EXPECT_EQ(ta.cracks()[k].event.point_m, second.cracks()[k].event.point_m);
    }
    EXPECT_EQ(a.bonds().state, c.bonds().state);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.position_m(int(i)), c.position_m(int(i)));
  }
}

TEST(CompressionTest, ServoHoldsTheConfiningStress) {
  CompressionPlan plan;
  plan.strain_rate_per_s = 20;
  plan.max_strain = 0.003;
  System s = small_bonded_specimen(1);
  CompressionTest t(s, plan);
  EXPECT_TRUE(t.confine());
  t.load();
  // 1%: the requirement of the paper's constant-lateral-stress test (samples average 50 steps).
  EXPECT_LT(t.confining_max_deviation(), 0.01);
}

TEST(CompressionTest, BadPlansAreRefused) {
  System s = boxed_disk();
  EXPECT_NO_THROW(CompressionTest(s, CompressionPlan{}));  // the default plan is a valid one
  CompressionPlan p;
  p.confining_stress_pa = 0;
  EXPECT_THROW(CompressionTest(s, p), InputError);
  p = CompressionPlan{};
  p.strain_rate_per_s = -1;
  EXPECT_THROW(CompressionTest(s, p), InputError);
  p = CompressionPlan{};
  p.servo_alpha = 0.9;
  EXPECT_THROW(CompressionTest(s, p), InputError);
  // A system without its box walls is no specimen for the test.
  SystemConfig c;
  c.dimension = 2;
  c.gravity_m_s2 = Vec3::Zero();
  System open(c);
  open.add_grain(Vec3(1e-3, 1e-3, 0), 0.25e-3, 0);
  open.add_wall(Vec3(0, 0, 0), Vec3::UnitY());
  EXPECT_THROW(CompressionTest(open, CompressionPlan{}), InputError);
}

TEST(System2D, GravityOutOfThePlaneIsAnError) {
  SystemConfig c;
  c.dimension = 2;
  c.gravity_m_s2 = Vec3(0, 0, -9.81);
  EXPECT_THROW(System{c}, InputError);
  c.gravity_m_s2 = Vec3(0, -9.81, 0);
  EXPECT_NO_THROW(System{c});
}

TEST(BondedAssembly, RigidlyRotatedItFeelsNoForce) {
  // A hexagonal patch of 19 bonded disks (pairs 0.5 µm apart, bonded across the gap at zero force),
  // spun as a rigid body, v = ω × (x − c) and every disk's spin ω, turns by 0.1 rad. Its bonds'
  // springs stay unloaded but for the centripetal tension a spinning patch needs, m ω² ρ ≈ 0.01 N
  // a disk here, five million times below a bond's strength Sc·A ≈ 5e4 N. (The check is of the
  // outcome, not of each term: the stiff bonds correct a small kinematic error of the law, such as
  // lever arms of R instead of the distance to the contact point, within a few steps; with that
  // error the forces here are 0.034 N normal and 0.048 N shear.)
  SystemConfig c = paper_disks(1.8e-8);
  c.material.local_damping = 0;
  System s(c);
  const double r = 0.23e-3, pitch = 2 * r + 0.5e-6;
  int n = 0;
  for (int q = -2; q <= 2; ++q)
    for (int p = -2; p <= 2; ++p)
      if (std::abs(p + q) <= 2)
        s.add_grain(Vec3(pitch * (p + 0.5 * q), pitch * (std::sqrt(3.0) / 2) * q, 0), r, n++);
  ASSERT_EQ(n, 19);
  s.initialize();
  for (const auto& [i, j] : s.pairs_within_gap(1e-6)) s.add_bond(i, j, 1e12, 1e12);
  ASSERT_EQ(s.bond_count(), 42u);  // the 19-disk hexagon's nearest-neighbour pairs
  const double omega = 0.1 / (40000 * c.dt_s);  // rad/s: 0.1 rad in 40,000 steps
  for (int i = 0; i < n; ++i) {
    const Vec3 x = s.position_m(i);
    s.set_velocity(i, Vec3(-omega * x.y(), omega * x.x(), 0));
    s.set_angular_velocity(i, Vec3(0, 0, omega));
  }
  std::vector<double> d0(s.bond_count());
  auto centre_distance = [&](std::size_t b) {
    return (s.position_m(s.index_of_id(s.bond_grain_id(int(b), 1))) -
            s.position_m(s.index_of_id(s.bond_grain_id(int(b), 0)))).norm();
  };
  for (std::size_t b = 0; b < d0.size(); ++b) d0[b] = centre_distance(b);
  const Vec3 x0 = s.position_m(s.index_of_id(2));  // a disk on the rim: it must have turned
  for (int k = 0; k < 40000; ++k) s.step();
  const Vec3 x1 = s.position_m(s.index_of_id(2));
  EXPECT_NEAR(std::atan2(x1.y(), x1.x()) - std::atan2(x0.y(), x0.x()), 0.1, 1e-3);
  const double length_m = s.scales().length_m;  // the bond's shear history is in solver units
  double max_normal_N = 0, max_shear_N = 0;
  for (std::size_t b = 0; b < d0.size(); ++b) {
    ASSERT_TRUE(s.bonds().intact(b));
    max_normal_N = std::max(max_normal_N, c.material.kn_N_m * std::abs(centre_distance(b) - d0[b]));
    max_shear_N = std::max(max_shear_N, c.material.kt_N_m * s.bonds().shear[b].norm() * length_m);
  }
  // The normal force is the centripetal tension (m ω² ρ of a rim disk is 7.8e-3 N; a bond of the
  // inner ring carries part of the outer ring's): measured 0.0104 N. The shear: measured 0.00097 N.
  // With the lever arms put back to R (the bug this test is named after) they are 0.034 N and
  // 0.048 N, so both bounds fail on it (checked by hand, 2026-12-23) and hold with a margin of
  // 1.4x and 5x on the law as it is.
  EXPECT_LT(max_normal_N, 0.015);
  EXPECT_LT(max_shear_N, 0.005);
}
