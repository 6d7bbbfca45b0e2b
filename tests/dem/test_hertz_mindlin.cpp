// Verification of the Hertz-Mindlin law (dem/include/sedrock/dem/laws/hertz_mindlin.hpp) after
// Chung & Ooi (2011), Granular Matter 13:643, tests 1-4: the normal impact of a sphere on a rigid
// plane and of two spheres against Hertz's closed forms, the coefficient of restitution against its
// input, and the oblique impact of Kharaz's alumina sphere across the impact angles, against
// rigid-body theory where it slides and against an independent integration of Mindlin's no-slip
// contact where it sticks. The materials of tests 1-2 are those of Chung & Ooi's tables as we
// read them (their values do not change the closed forms the tests compare with).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/laws/hertz_mindlin.hpp"
#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Material {
  double e_pa, nu, rho;
};

SystemConfig hertz_config(const Material& m, double restitution, double friction, double dt_s, double wall_e = kInf) {
  SystemConfig c;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.density_kg_m3 = m.rho;
  c.material.friction = friction;
  c.contact.model = "hertz_mindlin";
  c.contact.values = {{"youngs_modulus_Pa", m.e_pa}, {"poisson_ratio", m.nu}, {"restitution", restitution},
                      {"wall_youngs_modulus_Pa", wall_e}};
  c.dt_s = dt_s;
  return c;
}

double sphere_mass(double r, double rho) { return 4.0 / 3.0 * M_PI * rho * r * r * r; }

/// Hertz's elastic normal impact at approach speed v: peak overlap, peak force, duration.
struct HertzImpact {
  double overlap_m, force_N, duration_s;
};
HertzImpact hertz_impact(double m_eff, double r_eff, double e_star, double v) {
  HertzImpact h;
  h.overlap_m = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  h.force_N = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(h.overlap_m, 1.5);
  // t_c = 2 (δ_max/v) ∫0^1 dx / sqrt(1 - x^(5/2)) = 2 (δ_max/v) (2/5) B(2/5, 1/2)
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  h.duration_s = 2.0 * h.overlap_m / v * integral;
  return h;
}

struct Measured {
  double overlap_m = 0, force_N = 0, duration_s = 0, v_after = 0;
};

/// A sphere of radius r dropped onto a rigid floor at speed v (gravity off), run to separation.
Measured sphere_on_wall(const Material& mat, double r, double v, double restitution, double steps_per_contact) {
  const double m = sphere_mass(r, mat.rho);
  const double e_star = mat.e_pa / (1 - mat.nu * mat.nu);
  const HertzImpact h = hertz_impact(m, r, e_star, v);
  const double dt = h.duration_s / steps_per_contact;
  System s(hertz_config(mat, restitution, 0.5, dt));
  s.add_grain(Vec3(0, 0, r + 2 * v * dt), r, 0);
  const int floor = s.add_wall(Vec3::Zero(), Vec3::UnitZ());
  s.set_velocity(0, Vec3(0, 0, -v));
  Measured out;
  long in_contact = 0;
  bool touched = false;
  for (long k = 0; k < long(4 * steps_per_contact); ++k) {
    s.step();
    const double ov = r - s.position_m(0).z();
    if (ov > 0) {
      touched = true;
      ++in_contact;
      out.overlap_m = std::max(out.overlap_m, ov);
      out.force_N = std::max(out.force_N, s.wall_normal_force_N(floor));
    } else if (touched) {
      break;
    }
  }
  out.duration_s = double(in_contact) * dt;
  out.v_after = s.velocity_m_s(0).z();
  return out;
}
}  // namespace

// Unit: the constants the law derives, and its refusals naming the key.
TEST(HertzMindlinLaw, ConstantsAndRefusals) {
  EXPECT_DOUBLE_EQ(HertzMindlinLaw::effective_modulus(70e9, 0.3, 70e9, 0.3), 70e9 / (2 * (1 - 0.09)));
  EXPECT_DOUBLE_EQ(HertzMindlinLaw::effective_modulus(70e9, 0.3, kInf, 0.3), 70e9 / (1 - 0.09));
  EXPECT_DOUBLE_EQ(HertzMindlinLaw::effective_shear_modulus(70e9, 0.3, 70e9, 0.3), 70e9 / (4 * 1.7 * 1.3));
  EXPECT_EQ(HertzMindlinLaw::damping_for_restitution(1.0), 0.0);
  EXPECT_NEAR(HertzMindlinLaw::restitution_of_damping(0.0), 1.0, 1e-6);  // undamped: elastic
  for (double e : {0.1, 0.5, 0.9})
    EXPECT_NEAR(HertzMindlinLaw::restitution_of_damping(HertzMindlinLaw::damping_for_restitution(e)), e, 1e-8);
  EXPECT_GT(HertzMindlinLaw::damping_for_restitution(0.2), HertzMindlinLaw::damping_for_restitution(0.8));
  // LAMMPS's polynomial at e = 1 leaves a little damping, 3e-4.
  EXPECT_NEAR(HertzMindlinLaw::lammps_tsuji_damping(1.0), 3e-4, 1e-6);
  // The Rayleigh time of a quartz grain of 50 µm: π R sqrt(ρ/G)/(0.1631 ν + 0.8766).
  LawSettings quartz;
  quartz.model = "hertz_mindlin";
  MaterialSI m;
  const double g = 94.5e9 / (2 * 1.074);
  EXPECT_NEAR(HertzMindlinLaw::critical_dt_s(m, quartz, 50e-6, 0),
              M_PI * 50e-6 * std::sqrt(2650 / g) / (0.1631 * 0.074 + 0.8766), 1e-20);

  const Material glass{4.8e10, 0.2, 2800};
  auto refused = [&](SystemConfig c, const std::string& names) {
    try {
      System s(c);
      ADD_FAILURE() << "accepted; expected an error naming " << names;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
    }
  };
  SystemConfig c = hertz_config(glass, 0.5, 0.5, 1e-7);
  c.dimension = 2;
  refused(c, "dimension 3");
  c = hertz_config(glass, 0.5, 0.5, 1e-7);
  c.contact.values["poisson_ratio"] = 0.5;
  refused(c, "contact.poisson_ratio");
  c = hertz_config(glass, 0, 0.5, 1e-7);
  refused(c, "contact.restitution");
  c = hertz_config(glass, 0.5, 0.5, 1e-7);
  c.contact.values["youngs_modulus"] = 1e9;  // the unit is part of the key
  refused(c, "contact.youngs_modulus");
  c = hertz_config(glass, 0.5, 0.5, 1e-7);
  c.contact.values["youngs_modulus_Pa"] = std::nan("");
  refused(c, "contact.youngs_modulus_Pa");
  c = hertz_config(glass, 0.5, 0.5, 1e-7);
  c.material.cohesion_N = 1;
  refused(c, "material.cohesion_N");
  c = hertz_config(glass, 0.5, 0.5, 1e-7);
  c.contact.model = "hertz";
  refused(c, "\"linear\", \"hertz_mindlin\"");
}

// Chung & Ooi test 1: glass and limestone spheres (R = 10 mm) hit a rigid plane at 0.2 m/s,
// elastic. Peak overlap, peak force and duration against Hertz; the rebound speed against the
// impact speed. Tolerance 0.3%: the contact is resolved in 2,000 steps (the duration is counted in
// whole steps, ±1 step = 0.05%, and velocity Verlet's error in the peak is of order (Δt/t_c)²).
TEST(Verification, HertzNormalImpactOnARigidPlaneMatchesHertz) {
  for (const Material& mat : {Material{4.8e10, 0.2, 2800}, Material{2.0e10, 0.25, 2500}}) {
    const double r = 0.01, v = 0.2;
    const double e_star = mat.e_pa / (1 - mat.nu * mat.nu);
    const HertzImpact h = hertz_impact(sphere_mass(r, mat.rho), r, e_star, v);
    const Measured got = sphere_on_wall(mat, r, v, 1.0, 2000);
    EXPECT_NEAR(got.overlap_m / h.overlap_m, 1.0, 3e-3) << "E = " << mat.e_pa;
    EXPECT_NEAR(got.force_N / h.force_N, 1.0, 3e-3) << "E = " << mat.e_pa;
    EXPECT_NEAR(got.duration_s / h.duration_s, 1.0, 3e-3) << "E = " << mat.e_pa;
    EXPECT_NEAR(got.v_after / v, 1.0, 1e-4) << "elastic: no energy lost";
  }
}

// Chung & Ooi test 2: two identical spheres (R = 0.1 m, aluminium and magnesium alloys) meet head
// on at 10 m/s each: m* = m/2, R* = R/2, E* = E/(2(1-ν²)). Tolerances as above.
TEST(Verification, HertzNormalImpactOfTwoSpheresMatchesHertz) {
  for (const Material& mat : {Material{7.0e10, 0.33, 2699}, Material{4.0e10, 0.35, 1800}}) {
    const double r = 0.1, v = 10;
    const double m = sphere_mass(r, mat.rho);
    const double e_star = mat.e_pa / (2 * (1 - mat.nu * mat.nu));
    const HertzImpact h = hertz_impact(m / 2, r / 2, e_star, 2 * v);
    const double dt = h.duration_s / 2000;
    System s(hertz_config(mat, 1.0, 0.5, dt));
    s.add_grain(Vec3(0, 0, 0), r, 0);
    s.add_grain(Vec3(2 * r + 4 * v * dt, 0, 0), r, 1);
    s.set_velocity(0, Vec3(v, 0, 0));
    s.set_velocity(1, Vec3(-v, 0, 0));
    double peak_ov = 0, peak_f = 0;
    long in_contact = 0;
    for (int k = 0; k < 8000; ++k) {
      s.step();
      const double ov = 2 * r - (s.position_m(1) - s.position_m(0)).norm();
      if (ov > 0) {
        ++in_contact;
        peak_ov = std::max(peak_ov, ov);
        peak_f = std::max(peak_f, s.stats().max_contact_N);
      } else if (in_contact > 0) {
        break;
      }
    }
    EXPECT_NEAR(peak_ov / h.overlap_m, 1.0, 3e-3) << "E = " << mat.e_pa;
    EXPECT_NEAR(peak_f / h.force_N, 1.0, 3e-3) << "E = " << mat.e_pa;
    EXPECT_NEAR(double(in_contact) * dt / h.duration_s, 1.0, 3e-3) << "E = " << mat.e_pa;
    EXPECT_NEAR(s.velocity_m_s(1).x(), v, 1e-3 * v);
  }
}

namespace {
/// An independent integration (classical RK4, 200,000 steps over the contact) of a sphere meeting a
/// rigid plane under Hertz-Mindlin: the normal overlap δ with Tsuji's dashpot, and the tangential
/// displacement u of the contact point with Mindlin's stiffness 8 G* a, its dashpot, the history
/// scaled with a while a shrinks (the continuous form of mindlin_rescale), and no slip. The contact
/// point moves at w = v_t − R ω and obeys ẇ = F_t (1/m + R²/I). Returns the normal restitution and
/// w after / w before.
struct NoSlipResult {
  double e_n, w_ratio;
};
NoSlipResult no_slip_reference(double m, double r, double e_star, double g_star, double alpha, double vn0, double w0) {
  const double inv_mt = 1.0 / m + r * r / (0.4 * m * r * r);
  // y = (δ, δ̇, u, w); δ̇ > 0 while the sphere moves into the plane.
  auto rhs = [&](const std::array<double, 4>& y) {
    const double d = std::max(y[0], 0.0), a = std::sqrt(r * d);
    const double kn_a = 4.0 / 3.0 * e_star * a;
    const double eta = alpha * std::sqrt(m * kn_a);
    const double fn = kn_a * d + eta * y[1];  // the plane's push on the sphere
    const double ft = -8.0 * g_star * a * y[2] - eta * y[3];
    const double rescale = (y[1] < 0 && d > 0) ? y[1] / (2 * d) : 0.0;  // ȧ/a while unloading
    return std::array<double, 4>{y[1], -fn / m, y[3] + rescale * y[2], ft * inv_mt};
  };
  const HertzImpact h = hertz_impact(m, r, e_star, vn0);
  const double dt = h.duration_s / 200000;
  std::array<double, 4> y{0, vn0, 0, w0};
  // Start a hair inside the contact (δ = vn0 dt) so that a > 0 at the first stage.
  y[0] = vn0 * dt;
  for (long k = 0; k < 1000000 && y[0] > 0; ++k) {
    auto add = [](const std::array<double, 4>& a, const std::array<double, 4>& b, double s) {
      return std::array<double, 4>{a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]};
    };
    const auto k1 = rhs(y), k2 = rhs(add(y, k1, dt / 2)), k3 = rhs(add(y, k2, dt / 2)), k4 = rhs(add(y, k3, dt));
    for (int q = 0; q < 4; ++q) y[q] += dt / 6 * (k1[q] + 2 * k2[q] + 2 * k3[q] + k4[q]);
  }
  return NoSlipResult{-y[1] / vn0, y[3] / w0};
}

/// The DEM: an alumina-like sphere hits a rigid plane at `speed` and `angle_deg` from the normal.
struct Oblique {
  double e_n, vt_after, spin_after, w_ratio;
};
Oblique oblique_impact(const Material& mat, double r, double speed, double angle_deg, double restitution,
                       double friction, double steps_per_contact) {
  const double th = angle_deg * M_PI / 180, vn = speed * std::cos(th), vt = speed * std::sin(th);
  const double e_star = mat.e_pa / (1 - mat.nu * mat.nu);
  const HertzImpact h = hertz_impact(sphere_mass(r, mat.rho), r, e_star, vn);
  const double dt = h.duration_s / steps_per_contact;
  System s(hertz_config(mat, restitution, friction, dt));
  s.add_grain(Vec3(0, 0, r + 2 * vn * dt), r, 0);
  s.add_wall(Vec3::Zero(), Vec3::UnitZ());
  s.set_velocity(0, Vec3(vt, 0, -vn));
  bool touched = false;
  for (long k = 0; k < long(4 * steps_per_contact); ++k) {
    s.step();
    const bool now = s.position_m(0).z() < r;
    if (now) touched = true;
    else if (touched) break;
  }
  Oblique o;
  o.e_n = s.velocity_m_s(0).z() / vn;
  o.vt_after = s.velocity_m_s(0).x();
  o.spin_after = s.angular_velocity_rad_s(0).y();
  o.w_ratio = (o.vt_after - r * o.spin_after) / vt;  // contact-point slip speed after / before
  return o;
}

const Material kAlumina{380e9, 0.23, 4000};  // Kharaz et al.'s alumina, as Chung & Ooi's test 4
constexpr double kAluminaR = 2.5e-3, kAluminaMu = 0.092, kAluminaE = 0.98, kKharazSpeed = 3.9;
}  // namespace

// Chung & Ooi test 3: the restitution a glass sphere leaves a rigid plane with, against the input
// e, and against an independent RK4 integration of the same damped Hertz contact in SI units
// (no_slip_reference). Tolerance 0.2%: the contact is resolved in 2,000 steps and the law solves its
// damping for e to 1e-9; a dashpot of the wrong form or strength moves e by more (LAMMPS's polynomial
// for the same form moves e = 0.5 to 0.616). Tsuji's form makes e independent of the speed: the same
// at 0.02, 0.2 and 2 m/s within 0.2%.
TEST(Verification, HertzRestitutionMatchesItsInput) {
  const Material glass{4.8e10, 0.2, 2800};
  const double r = 0.01, m = sphere_mass(r, glass.rho), e_star = glass.e_pa / (1 - glass.nu * glass.nu);
  for (double e_in : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const double alpha = HertzMindlinLaw::damping_for_restitution(e_in);
    const NoSlipResult ref = no_slip_reference(m, r, e_star, 1.0, alpha, 0.2, 1e-30);
    for (double v : {0.02, 0.2, 2.0}) {
      const Measured got = sphere_on_wall(glass, r, v, e_in, 2000);
      EXPECT_NEAR(got.v_after / v, e_in, 2e-3 * e_in) << "e = " << e_in << ", v = " << v;
      if (v == 0.2) {
        EXPECT_NEAR(got.v_after / v, ref.e_n, 2e-3 * e_in) << "e = " << e_in;
      }
    }
  }
}

// Chung & Ooi test 4, where Mindlin's stiffness and its rescaling decide: with friction too large
// to slip (μ = 1000) and no damping, the DEM's spin and tangential rebound against the independent
// integration above, at angles 5-60°; 0.3% of the incident slip speed (2,000 steps per contact),
// a tenth of what the rescaling changes (0.70 with it, 1.01 without).
TEST(Verification, HertzMindlinStickingImpactMatchesAnIndependentIntegration) {
  const double r = kAluminaR, m = sphere_mass(r, kAlumina.rho);
  const double e_star = kAlumina.e_pa / (1 - kAlumina.nu * kAlumina.nu);
  const double g_star = HertzMindlinLaw::effective_shear_modulus(kAlumina.e_pa, kAlumina.nu, kInf, kAlumina.nu);
  for (double angle : {5.0, 20.0, 40.0, 60.0}) {
    const double th = angle * M_PI / 180;
    const NoSlipResult ref = no_slip_reference(m, r, e_star, g_star, 0.0, kKharazSpeed * std::cos(th),
                                               kKharazSpeed * std::sin(th));
    const Oblique o = oblique_impact(kAlumina, r, kKharazSpeed, angle, 1.0, 1000.0, 2000);
    EXPECT_NEAR(o.w_ratio, ref.w_ratio, 3e-3) << angle << "°";
    EXPECT_NEAR(o.e_n, 1.0, 1e-4) << angle << "°";
    // Rigid-body theory has a sticking contact leave rolling (w after = 0); Mindlin's spring
    // returns most of the slip speed (0.70 for alumina on a rigid plane, whatever the angle
    // without slip), and without the rescaling it would return it all and more (1.01).
    EXPECT_GT(o.w_ratio, 0.5) << angle << "°";
  }
}

// Chung & Ooi test 4 above the sliding angle, tan θ > 7/2 μ (1 + e): the sphere slides throughout,
// so rigid-body theory gives the tangential rebound v_t' = v_t − μ (1 + e) v_n and the spin
// ω' R = 5/2 μ (1 + e) v_n, e the normal restitution measured. Within 0.2% of the change of v_t
// and of the spin: the sticking at the start of the contact (Mindlin's spring loads from zero)
// lowers the tangential impulse by 1e-4 of it at these angles (docs/contact-laws.md); a lever arm
// other than R, or another limit, moves it by more.
TEST(Verification, HertzMindlinSlidingImpactMatchesRigidBodyTheory) {
  const double r = kAluminaR, mu = kAluminaMu;
  for (double angle : {40.0, 50.0, 60.0, 70.0, 80.0}) {
    const double th = angle * M_PI / 180, vn = kKharazSpeed * std::cos(th), vt = kKharazSpeed * std::sin(th);
    const Oblique o = oblique_impact(kAlumina, r, kKharazSpeed, angle, kAluminaE, mu, 2000);
    ASSERT_GT(std::tan(th), 3.5 * mu * (1 + o.e_n)) << "a sliding angle";
    const double dvt = mu * (1 + o.e_n) * vn;
    EXPECT_NEAR((vt - o.vt_after) / dvt, 1.0, 2e-3) << angle << "°";
    EXPECT_NEAR(o.spin_after * r / (2.5 * dvt), 1.0, 2e-3) << angle << "°";
    EXPECT_NEAR(o.e_n, kAluminaE, 2e-3) << angle << "°";
  }
}

// The law is carried by checkpoints: a small Hertz-Mindlin pack under gravity with a PFC servo on
// its top wall, saved half way and resumed, ends bit for bit where the uninterrupted run ends; the
// loaded system runs the same law with the same constants.
TEST(Verification, HertzMindlinCheckpointResumesBitwise) {
  auto make = [] {
    SystemConfig c = hertz_config(Material{1e8, 0.25, 2650}, 0.5, 0.5, 2e-7, 1e8);
    c.gravity_m_s2 = Vec3(0, 0, -9.81);
    System s(c);
    int id = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          s.add_grain(Vec3(1.2e-4 + 2.1e-4 * i, 1.2e-4 + 2.1e-4 * j, 1.05e-4 + 2.05e-4 * k), 1e-4 * (1 - 0.01 * id), id), ++id;
    Box b;
    b.lo = {0, 0, 0};
    b.hi = {6.6e-4, 6.6e-4, 6.2e-4};
    s.add_box_walls(b, true);
    s.set_wall_servo_pfc(5, 20.0, 0.5, 0.05);
    return s;
  };
  const auto path = (std::filesystem::temp_directory_path() / "sedrock_hertz_checkpoint.bin").string();
  System whole = make();
  whole.run(4000);
  System first = make();
  first.run(2000);
  first.save_checkpoint(path);
  System resumed = System::load_checkpoint(path);
  std::filesystem::remove(path);
  EXPECT_EQ(resumed.config().contact.model, "hertz_mindlin");
  EXPECT_EQ(resumed.critical_dt_s(), first.critical_dt_s());
  resumed.run(2000);
  EXPECT_GT(whole.wall_stress_pa(5), 0.0) << "the servo wall is loaded";
  for (int i = 0; i < int(whole.size()); ++i) {
    EXPECT_EQ(resumed.position_m(i), whole.position_m(i)) << i;
    EXPECT_EQ(resumed.angular_velocity_rad_s(i), whole.angular_velocity_rad_s(i)) << i;
  }
  EXPECT_EQ(resumed.wall_point_m(5), whole.wall_point_m(5));
  EXPECT_EQ(resumed.elastic_energy_J(), whole.elastic_energy_J());
}
