// Verification of the cement bonds of the reconstructed rock (sedrock-reconstruct --test triaxial):
// a bond with its own area and springs, bonded "force-free" at the overlap a softened compaction
// left. Closed forms: zero force at the overlap at bonding, (kn_b + kn)·δ beyond it, a tensile
// break at the stretch Sc·A/kn_b, then an ordinary contact that pushes only beyond the reference
// overlap (the contact's kn); and a checkpoint in the middle that carries all of it bitwise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "sedrock/dem/bond_law.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

namespace {

SystemConfig sphere_config() {
  SystemConfig c;
  c.dimension = 3;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.density_kg_m3 = 2650;
  c.material.kn_N_m = 6.0e6;  // a sphere contact at the 3D stiffness of the reconstructed rock
  c.material.kt_N_m = 4.0e6;
  c.material.friction = 0.6;
  c.dt_s = 2e-9;
  return c;
}

constexpr double kR = 0.1e-3, kOverlap = 8.5e-6;  // the compaction's mean overlap

// Two spheres overlapping by kOverlap, joined by a force-free bond of area A and spring kn_b.
System bonded_pair(double kn_b, double area, double sc_pa, double ss_pa) {
  System s(sphere_config());
  s.add_grain(Vec3(0, 0, 0), kR, 1);
  s.add_grain(Vec3(2 * kR - kOverlap, 0, 0), kR, 2);
  System::BondSpec b;
  b.normal_strength_pa = sc_pa;
  b.shear_strength_pa = ss_pa;
  b.area_m2 = area;
  b.kn_N_m = kn_b;
  b.kt_N_m = 0.66 * kn_b;
  b.force_free = true;
  s.add_bond(0, 1, b);
  return s;
}

}  // namespace

TEST(CementBondLaw, SpringsFromTheStateAtCementationBreakAtTheirStrength) {
  ContactParams p;
  p.kn = 6e6;
  p.kt = 4e6;
  BondConstants b;
  b.overlap_ref = 8.5e-6;
  b.kn = 2e6;
  b.kt = 1.3e6;
  b.normal_strength_force = 1e3;
  b.shear_strength_force = 1e3;
  Vec3 shear = Vec3::Zero();
  // At the overlap at cementation: no force.
  BondForce f = cement_bond(Vec3::UnitX(), 8.5e-6, Vec3::Zero(), shear, 1e-9, p, b, false);
  EXPECT_EQ(f.normal, 0.0);
  // 1 µm beyond it: the bond's own kn_b · δ = 2 N (the contact beside it is the pair loop's).
  f = cement_bond(Vec3::UnitX(), 9.5e-6, Vec3::Zero(), shear, 1e-9, p, b, false);
  EXPECT_NEAR(f.normal, 2e6 * 1e-6, 1e-12);  // round-off of 2 N
  // Sheared by 1 µm: −kt_b · s, never capped.
  shear = Vec3(0, 1e-6, 0);
  f = cement_bond(Vec3::UnitX(), 9.5e-6, Vec3::Zero(), shear, 1e-9, p, b, false);
  EXPECT_NEAR(f.force_on_b.y(), -1.3e6 * 1e-6, 1e-12);
  // Stretched by Sc·A/kn_b beyond the reference: a tensile break, no force.
  shear.setZero();
  f = cement_bond(Vec3::UnitX(), 8.5e-6 - 1e3 / 2e6, Vec3::Zero(), shear, 1e-9, p, b, false);
  EXPECT_EQ(f.broke, BondBreak::Tension);
  EXPECT_TRUE(f.force_on_b.isZero());
  // Sheared to Ss·A / kt_b: a shear break.
  shear = Vec3(0, 1e3 / 1.3e6, 0);
  f = cement_bond(Vec3::UnitX(), 8.5e-6, Vec3::Zero(), shear, 1e-9, p, b, false);
  EXPECT_EQ(f.broke, BondBreak::Shear);
  EXPECT_TRUE(f.force_on_b.isZero());
}

TEST(CementBond, RestsAtItsOverlapThenBreaksAtItsStretchAndRecontactsBeyondTheReference) {
  // A weak bond (5 MPa), so that grains pulled apart at 0.4 m/s carry ten times the energy it
  // stores at its break, (Sc·A)²/(2 kn_b) = 5e-11 J, and its stretch is resolved by 8e-10 m steps.
  const double kn_b = 2e6, area = M_PI * 30e-6 * 30e-6, sc = 5e6;
  System s = bonded_pair(kn_b, area, sc, 130e6);
  EXPECT_NEAR(s.bond_area_m2(0), area, 1e-18);  // the stored area, not π min(R)²: round-off only
  // At rest at the softened overlap: no force, no motion (a plain contact would push with kn·δ = 51 N).
  for (int k = 0; k < 1000; ++k) s.step();
  EXPECT_EQ(s.velocity_m_s(0).norm(), 0.0);
  EXPECT_EQ(s.velocity_m_s(1).norm(), 0.0);
  // Pulled apart: the bond breaks in tension at the stretch Sc·A / kn_b beyond the reference.
  s.set_velocity(0, Vec3(-0.2, 0, 0));
  s.set_velocity(1, Vec3(0.2, 0, 0));
  const double stretch_at_break = sc * area / kn_b;  // 5e6 Pa · 2.8e-9 m² / 2e6 N/m = 7.1e-9 m
  double stretch = 0;
  for (int k = 0; k < 1000000 && s.intact_bond_count() == 1; ++k) {
    stretch = kOverlap - (2 * kR - (s.position_m(1) - s.position_m(0)).norm());
    s.step();
  }
  ASSERT_EQ(s.broken_bond_count(BondState::BrokenTension), 1);
  // Within one step's relative displacement (<= 0.4 m/s × 2e-9 s = 8e-10 m) below the break stretch.
  EXPECT_LE(stretch, stretch_at_break);
  EXPECT_GE(stretch, stretch_at_break - 0.4 * 2e-9 * 1.0001);
  const auto ev = s.take_bond_breaks();
  ASSERT_EQ(ev.size(), 1u);
  // Pressed back together: no force until the overlap passes the reference, then the contact's kn.
  s.set_velocity(0, Vec3::Zero());
  s.set_velocity(1, Vec3::Zero());
  s.set_position(1, s.position_m(0) + Vec3(2 * kR - kOverlap + 0.5e-6, 0, 0));  // 0.5 µm short of the reference
  s.step();
  EXPECT_EQ(s.velocity_m_s(1).norm(), 0.0);
  s.set_position(1, s.position_m(0) + Vec3(2 * kR - kOverlap - 1e-6, 0, 0));    // 1 µm beyond it
  s.set_velocity(0, Vec3::Zero());
  s.set_velocity(1, Vec3::Zero());
  s.step();
  // One velocity-Verlet step from rest after a move: the opening half kick uses the force of the
  // last pass (zero: the pair was short of the reference), the drift moves nothing, and the closing
  // half kick gives v = (F/m) dt/2 with F the contact's kn · 1 µm = 6 N along +x. The intact bond
  // and contact in parallel (8 N) or a contact on the full overlap (57 N) would give more.
  const double m = 2650 * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const double v_expected = 0.5 * 6e6 * 1e-6 / m * 2e-9;
  EXPECT_NEAR(s.velocity_m_s(1).x(), v_expected, 1e-6 * v_expected);  // the overlap 1 µm is exact to ~1e-9 of it
}

TEST(CementBond, IntactBondAndContactActInParallel) {
  System s = bonded_pair(2e6, M_PI * 30e-6 * 30e-6, 110e6, 130e6);
  s.step();  // rest: no force
  s.set_position(1, s.position_m(0) + Vec3(2 * kR - kOverlap - 1e-6, 0, 0));  // 1 µm beyond the overlap
  s.step();
  // The closing half kick (as above): (kn + kn_b) · 1 µm = 8 N.
  const double m = 2650 * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const double v_expected = 0.5 * (6e6 + 2e6) * 1e-6 / m * 2e-9;
  EXPECT_NEAR(s.velocity_m_s(1).x(), v_expected, 1e-6 * v_expected);
}

TEST(CementBond, PendingBondIsAContactUntilCementedThenHoldsFromThatState) {
  System s(sphere_config());
  s.add_grain(Vec3(0, 0, 0), kR, 1);
  s.add_grain(Vec3(2 * kR - kOverlap, 0, 0), kR, 2);
  System::BondSpec b;
  b.normal_strength_pa = 5e6;
  b.shear_strength_pa = 130e6;
  b.area_m2 = M_PI * 30e-6 * 30e-6;
  b.kn_N_m = 2e6;
  b.kt_N_m = 1.3e6;
  b.force_free = true;
  b.pending = true;
  s.add_bond(0, 1, b);
  EXPECT_EQ(s.intact_bond_count(), 0);
  // Pending: pressed 1 µm beyond the force-free overlap, only the contact (6 N) pushes.
  s.step();
  s.set_position(1, s.position_m(0) + Vec3(2 * kR - kOverlap - 1e-6, 0, 0));
  s.step();
  const double m = 2650 * 4.0 / 3.0 * M_PI * kR * kR * kR;
  EXPECT_NEAR(s.velocity_m_s(1).x(), 0.5 * 6e6 * 1e-6 / m * 2e-9, 1e-6 * 0.5 * 6e6 * 1e-6 / m * 2e-9);
  // Cemented 0.5 µm short of the force-free overlap (the contact unloaded), at rest: the bond's
  // springs start from this state.
  s.set_position(1, s.position_m(0) + Vec3(2 * kR - kOverlap + 0.5e-6, 0, 0));
  s.set_velocity(0, Vec3::Zero());
  s.set_velocity(1, Vec3::Zero());
  s.refresh_forces();  // the forces of the new state (none), not of the pressed one, for the next kick
  const double d_cemented = (s.position_m(1) - s.position_m(0)).norm();
  EXPECT_EQ(s.cement_pending_bonds(), 1);
  EXPECT_EQ(s.intact_bond_count(), 1);
  // Pulled apart, it breaks at Sc·A/kn_b beyond the cemented separation (not the force-free one).
  s.set_velocity(0, Vec3(-0.2, 0, 0));
  s.set_velocity(1, Vec3(0.2, 0, 0));
  double stretch = 0;
  for (int k = 0; k < 1000000 && s.intact_bond_count() == 1; ++k) {
    stretch = (s.position_m(1) - s.position_m(0)).norm() - d_cemented;
    s.step();
  }
  ASSERT_EQ(s.broken_bond_count(BondState::BrokenTension), 1);
  const double at_break = 5e6 * b.area_m2 / b.kn_N_m;
  EXPECT_LE(stretch, at_break);
  EXPECT_GE(stretch, at_break - 0.4 * 2e-9 * 1.0001);  // within one step's relative displacement
}

TEST(CementBond, RestartAfterABreakEqualsTheUninterruptedRun) {
  const std::string path = (std::filesystem::temp_directory_path() / "sedrock_cement_bond_ckpt.bin").string();
  auto run = [&](bool restart) {
    System s = bonded_pair(2e6, M_PI * 30e-6 * 30e-6, 5e6, 5e6);
    // Pressed and sheared: the bond breaks in shear, then the pair slides as a contact on the
    // overlap beyond its reference (the touch-3 path), across the checkpoint.
    s.set_velocity(0, Vec3(0.01, -0.3, 0));
    s.set_velocity(1, Vec3(-0.01, 0.3, 0));
    for (int k = 0; k < 20000; ++k) {
      if (restart && k == 10000) {
        s.save_checkpoint(path);
        s = System::load_checkpoint(path);
      }
      s.step();
    }
    return std::make_pair(s.position_m(1), s.broken_bond_count(BondState::BrokenShear));
  };
  const auto a = run(false), b = run(true);
  EXPECT_EQ(a.second, 1);
  EXPECT_EQ(a.first.x(), b.first.x());
  EXPECT_EQ(a.first.y(), b.first.y());
  EXPECT_EQ(a.second, b.second);
  std::remove(path.c_str());
}

TEST(CementBond, BadGeometryIsRefused) {
  System s(sphere_config());
  s.add_grain(Vec3(0, 0, 0), kR, 1);
  s.add_grain(Vec3(2 * kR, 0, 0), kR, 2);
  System::BondSpec b;
  b.normal_strength_pa = 1e6;
  b.shear_strength_pa = 1e6;
  b.area_m2 = -1;
  EXPECT_THROW(s.add_bond(0, 1, b), InputError);
  b.area_m2 = 1e-9;
  b.kn_N_m = std::nan("");
  EXPECT_THROW(s.add_bond(0, 1, b), InputError);
  b.kn_N_m = 0;
  b.force_free = true;  // force-free needs the bond's own springs
  EXPECT_THROW(s.add_bond(0, 1, b), InputError);
  b.force_free = false;
  b.pending = true;
  EXPECT_THROW(s.add_bond(0, 1, b), InputError);
}
