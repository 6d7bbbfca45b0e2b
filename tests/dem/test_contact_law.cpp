// Unit tests of the linear contact law and the servo law as pure functions.
#include <gtest/gtest.h>

#include "sedrock/dem/contact_law.hpp"
#include "sedrock/dem/wall.hpp"

using namespace sedrock::dem;

TEST(ContactLaw, NormalSpring) {
  ContactParams p;
  p.kn = 10;
  Vec3 s = Vec3::Zero();
  const auto f = linear_contact(Vec3::UnitX(), 0.1, Vec3::Zero(), s, 1.0, 0.01, p);
  EXPECT_DOUBLE_EQ(f.normal, 1.0);
  EXPECT_DOUBLE_EQ(f.force_on_b.x(), 1.0);
}

TEST(ContactLaw, TangentialSpringThenCoulombSlip) {
  ContactParams p;
  p.kn = 10;
  p.kt = 5;
  p.friction = 0.5;
  Vec3 s = Vec3::Zero();
  // Small sliding: elastic, Ft = -kt * v dt.
  auto f = linear_contact(Vec3::UnitX(), 0.1, Vec3(0, 0.01, 0), s, 1.0, 1.0, p);
  EXPECT_NEAR(f.force_on_b.y(), -0.05, 1e-15);  // closed form kt·v·dt: round-off of one product
  EXPECT_FALSE(f.slipping);
  // Large sliding: capped at c + mu Fn = 0.5 (Eq. 8-9), history rescaled to match.
  f = linear_contact(Vec3::UnitX(), 0.1, Vec3(0, 1.0, 0), s, 1.0, 1.0, p);
  EXPECT_TRUE(f.slipping);
  // Closed forms: round-off of the cap and of the rescaled history only.
  EXPECT_NEAR(f.force_on_b.y(), -0.5, 1e-12);
  EXPECT_NEAR(s.norm() * p.kt, 0.5, 1e-12);
  // Cohesion raises the limit.
  p.cohesion = 0.25;
  s.setZero();
  f = linear_contact(Vec3::UnitX(), 0.1, Vec3(0, 1.0, 0), s, 1.0, 1.0, p);
  EXPECT_NEAR(f.force_on_b.y(), -0.75, 1e-12);  // closed form c + μ Fn: round-off only
}

TEST(ContactLaw, HistoryRotatesIntoTangentPlaneKeepingLength) {
  ContactParams p;
  Vec3 s(0, 0.01, 0);
  const Vec3 n = Vec3(1, 1, 0).normalized();
  linear_contact(n, 0.1, Vec3::Zero(), s, 1.0, 1.0, p);
  // Projection and rescale of a 0.01 vector: round-off only.
  EXPECT_NEAR(s.dot(n), 0.0, 1e-15);
  EXPECT_NEAR(s.norm(), 0.01, 1e-15);
}

TEST(ContactLaw, DampingTerms) {
  ContactParams p;
  p.kn = 4;
  p.gamma_n = 2;   // m_eff gamma_n = 2
  p.beta = 0.5;    // beta kn = 2
  Vec3 s = Vec3::Zero();
  const auto f = linear_contact(Vec3::UnitX(), 0.0, Vec3(-1, 0, 0), s, 1.0, 0.01, p);
  EXPECT_DOUBLE_EQ(f.normal, 4.0);  // approaching at 1: (2 + 2) * 1
  EXPECT_NEAR(restitution_linear_dashpot(1.0, 1.0, 0.0), 1.0, 1e-15);  // no damping: e = 1 up to round-off
}

TEST(Servo, SpeedTowardsTargetAndCapped) {
  EXPECT_DOUBLE_EQ(servo_speed(0.0, 10.0, 0.1, 5.0), 1.0);   // too little stress: advance
  EXPECT_DOUBLE_EQ(servo_speed(20.0, 10.0, 0.1, 5.0), -1.0); // too much: retreat
  EXPECT_DOUBLE_EQ(servo_speed(0.0, 1000.0, 0.1, 5.0), 5.0); // capped
}
