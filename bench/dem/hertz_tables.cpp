// Prints the tables of docs/contact-laws.md: Chung & Ooi's tests 1-4 for the Hertz-Mindlin law
// (normal impacts against Hertz, restitution against its input, the oblique impact of Kharaz's
// alumina sphere against rigid-body theory). The verification tests check the same quantities.
//   build/bench/dem/sedrock-hertz-tables
#include <cmath>
#include <cstdio>

#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

namespace {
SystemConfig hertz(double e_pa, double nu, double rho, double mu, double restitution, double dt) {
  SystemConfig c;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.density_kg_m3 = rho;
  c.material.friction = mu;
  c.contact.model = "hertz_mindlin";
  c.contact.values = {{"youngs_modulus_Pa", e_pa}, {"poisson_ratio", nu}, {"restitution", restitution},
                      {"wall_youngs_modulus_Pa", INFINITY}};
  c.dt_s = dt;
  return c;
}
double hertz_overlap(double m, double r, double es, double v) { return std::pow(15 * m * v * v / (16 * es * std::sqrt(r)), 0.4); }
double hertz_duration(double overlap, double v) { return 2 * overlap / v * 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9); }

// A sphere on a rigid plane: the state after it leaves.
struct After {
  double vt, spin, en, peak_overlap, peak_force, duration;
};
After on_plane(double e_pa, double nu, double rho, double r, double mu, double e, double v, double theta_deg) {
  const double th = theta_deg * M_PI / 180, vn = v * std::cos(th), vt = v * std::sin(th);
  const double m = 4.0 / 3 * M_PI * rho * r * r * r, es = e_pa / (1 - nu * nu);
  const double dt = hertz_duration(hertz_overlap(m, r, es, vn), vn) / 2000;
  System s(hertz(e_pa, nu, rho, mu, e, dt));
  s.add_grain(Vec3(0, 0, r + 2 * vn * dt), r, 0);
  s.add_wall(Vec3::Zero(), Vec3::UnitZ());
  s.set_velocity(0, Vec3(vt, 0, -vn));
  After a{0, 0, 0, 0, 0, 0};
  long n = 0;
  for (int k = 0; k < 8000; ++k) {
    s.step();
    const double ov = r - s.position_m(0).z();
    if (ov > 0) {
      ++n;
      a.peak_overlap = std::max(a.peak_overlap, ov);
      a.peak_force = std::max(a.peak_force, s.wall_normal_force_N(0));
    } else if (n > 0) {
      break;
    }
  }
  a.vt = s.velocity_m_s(0).x();
  a.spin = s.angular_velocity_rad_s(0).y();
  a.en = s.velocity_m_s(0).z() / vn;
  a.duration = double(n) * dt;
  return a;
}
}  // namespace

int main() {
  std::printf("Tests 1-2, elastic normal impacts: sedrock / Hertz\n");
  struct Case { const char* name; double e, nu, rho, r, v; bool pair; };
  for (const Case& c : {Case{"glass on a rigid plane (test 1)", 4.8e10, 0.2, 2800, 0.01, 0.2, false},
                        Case{"limestone on a rigid plane (test 1)", 2.0e10, 0.25, 2500, 0.01, 0.2, false},
                        Case{"aluminium alloy pair (test 2)", 7.0e10, 0.33, 2699, 0.1, 10, true},
                        Case{"magnesium alloy pair (test 2)", 4.0e10, 0.35, 1800, 0.1, 10, true}}) {
    const double m = 4.0 / 3 * M_PI * c.rho * c.r * c.r * c.r;
    const double meff = c.pair ? m / 2 : m, reff = c.pair ? c.r / 2 : c.r, v = c.pair ? 2 * c.v : c.v;
    const double es = c.pair ? c.e / (2 * (1 - c.nu * c.nu)) : c.e / (1 - c.nu * c.nu);
    const double dmax = hertz_overlap(meff, reff, es, v), fmax = 4.0 / 3 * es * std::sqrt(reff) * std::pow(dmax, 1.5);
    const double tc = hertz_duration(dmax, v), dt = tc / 2000;
    double po = 0, pf = 0, dur = 0;
    if (c.pair) {
      System s(hertz(c.e, c.nu, c.rho, 0.5, 1.0, dt));
      s.add_grain(Vec3(0, 0, 0), c.r, 0);
      s.add_grain(Vec3(2 * c.r + 4 * c.v * dt, 0, 0), c.r, 1);
      s.set_velocity(0, Vec3(c.v, 0, 0));
      s.set_velocity(1, Vec3(-c.v, 0, 0));
      long n = 0;
      for (int k = 0; k < 8000; ++k) {
        s.step();
        const double ov = 2 * c.r - (s.position_m(1) - s.position_m(0)).norm();
        if (ov > 0) {
          ++n;
          po = std::max(po, ov);
          pf = std::max(pf, s.stats().max_contact_N);
        } else if (n > 0) {
          break;
        }
      }
      dur = double(n) * dt;
    } else {
      const After a = on_plane(c.e, c.nu, c.rho, c.r, 0.5, 1.0, c.v, 0);
      po = a.peak_overlap, pf = a.peak_force, dur = a.duration;
    }
    std::printf("| %s | %.4g um / %.4g um | %.5g N / %.5g N | %.5g us / %.5g us |\n", c.name, po * 1e6, dmax * 1e6, pf,
                fmax, dur * 1e6, tc * 1e6);
  }
  std::printf("\nTest 3, restitution of a glass sphere on a rigid plane at 0.2 m/s: in, out\n");
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9})
    std::printf("  %.2f  %.5f\n", e, on_plane(4.8e10, 0.2, 2800, 0.01, 0.5, e, 0.2, 0).en);
  std::printf("\nTest 4, alumina (R 2.5 mm) on a rigid plane at 3.9 m/s, mu 0.092, e 0.98\n");
  std::printf("| theta | vt'/vt | spin R (m/s) | e_t | rigid body vt'/vt | spin R |\n");
  const double r = 2.5e-3, mu = 0.092;
  for (double a : {1., 5., 10., 15., 20., 25., 30., 35., 40., 45., 50., 60., 70., 80., 85.}) {
    const After o = on_plane(380e9, 0.23, 4000, r, mu, 0.98, 3.9, a);
    const double th = a * M_PI / 180, vn = 3.9 * std::cos(th), v0 = 3.9 * std::sin(th);
    const bool slides = std::tan(th) > 3.5 * mu * (1 + o.en);
    const double rvt = slides ? v0 - mu * (1 + o.en) * vn : 5.0 / 7 * v0, rw = slides ? 2.5 * mu * (1 + o.en) * vn : 5.0 / 7 * v0;
    std::printf("| %g | %.4f | %.4f | %.3f | %.4f%s | %.4f |\n", a, o.vt / v0, o.spin * r, (o.vt - r * o.spin) / v0, rvt / v0,
                slides ? "" : " (rolls)", rw);
  }
  return 0;
}
