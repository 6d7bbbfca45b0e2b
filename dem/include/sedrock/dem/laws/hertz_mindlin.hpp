// Hertz-Mindlin with tangential history: Hertz's normal force, Mindlin's tangential stiffness with
// the history rescaled as the contact area shrinks, Coulomb's limit, and damping from a coefficient
// of restitution after Tsuji et al. (1992). The same law as LAMMPS's
//   pair_style granular hertz/material E e nu damping tsuji tangential mindlin_rescale NULL xt mu
// (Debian's LAMMPS, 29 Sep 2021), in the interaction layer of contact_models.hpp.
//
// For a contact of overlap Un, effective radius R* and effective mass m*, with a = sqrt(R* Un):
//   normal     Fn = 4/3 E* a Un − η_n v_n,      η_n = α(e) sqrt(m* · 4/3 E* a)
//   tangential Ft = −8 G* a s − η_t v_t,         η_t = xt η_n,  |Ft| ≤ μ |Fn|
// α(e) is solved so that a normal impact leaves with the restitution e exactly (Tsuji's form makes e
// independent of the speed; LAMMPS's polynomial fit of α(e) does not give e back, so the LAMMPS
// export translates e: docs/contact-laws.md). The history s
// (the tangential displacement) is rotated into the tangent plane and incremented by v_t Δt as the
// linear law's; while the contact unloads it is first scaled by a/a_prev (mindlin_rescale), a_prev
// the contact radius of the step before, here sqrt(R* (Un + v_n Δt)) from the half-step normal
// velocity (exact for a wall, to O(Δt²) for a pair; LAMMPS stores a_prev). On slip s is set to the
// spring that gives the capped force. The normal force is not clamped at zero (as LAMMPS's default).
//
// Moduli: E* = 1/((1−ν₁²)/E₁ + (1−ν₂²)/E₂) and G* = 1/(2(2−ν₁)(1+ν₁)/E₁ + 2(2−ν₂)(1+ν₂)/E₂)
// (LAMMPS's mixing); a wall may be rigid (contact.wall_youngs_modulus_Pa = inf). The stable step is
// the Rayleigh time of the smallest grain, T_R = π R sqrt(ρ/G)/(0.1631 ν + 0.8766), G = E/(2(1+ν)).
// Spheres only: Hertz's law has no disk counterpart, so 2D runs refuse it.
#pragma once
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sedrock/dem/contact_law.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/material.hpp"
#include "sedrock/dem/pair_geometry.hpp"
#include "sedrock/dem/scales.hpp"

namespace sedrock::dem {

struct HertzMindlinLaw {
  static constexpr const char* name = "hertz_mindlin";
  static constexpr const char* critical_dt_rule = "the Rayleigh time of the smallest grain";

  /// Solver units: moduli in units of force/length², the damping dimensionless.
  struct Params {
    double e_star = 1;              ///< effective Young's modulus E*
    double g_star = 1;              ///< effective shear modulus G*
    double friction = 0.6;          ///< μ
    double damping = 0;             ///< Tsuji's α, solved for the restitution e
    double tangential_damping = 1;  ///< xt: η_t = xt η_n
    double idle_stiffness = 1;      ///< the servo's stiffness while a wall touches nothing
  };

  static const std::vector<LawKey>& keys() {
    static const std::vector<LawKey> k = {
        {"youngs_modulus_Pa", 94.5e9, "the grains' Young's modulus E (Pa); default quartz, K = 37 GPa, G = 44 GPa"},
        {"poisson_ratio", 0.074, "the grains' Poisson ratio ν; default quartz"},
        {"restitution", 0.5, "coefficient of restitution e of a normal impact, in (0, 1]"},
        {"wall_youngs_modulus_Pa", std::numeric_limits<double>::quiet_NaN(),
         "the walls' E (Pa); default the grains', inf a rigid wall"},
        {"wall_poisson_ratio", std::numeric_limits<double>::quiet_NaN(), "the walls' ν; default the grains'"},
        {"tangential_damping_ratio", 1.0, "xt: the tangential dashpot as a fraction of the normal one"},
    };
    return k;
  }
  static double key(const LawSettings& s, const char* k) {
    for (const LawKey& lk : keys())
      if (std::string(lk.key) == k) return s.value(k, lk.default_value);
    return std::numeric_limits<double>::quiet_NaN();
  }
  static double youngs(const LawSettings& s) { return key(s, "youngs_modulus_Pa"); }
  static double poisson(const LawSettings& s) { return key(s, "poisson_ratio"); }
  static double wall_youngs(const LawSettings& s) {
    const double e = key(s, "wall_youngs_modulus_Pa");
    return std::isnan(e) ? youngs(s) : e;
  }
  static double wall_poisson(const LawSettings& s) {
    const double v = key(s, "wall_poisson_ratio");
    return std::isnan(v) ? poisson(s) : v;
  }

  static void validate(const MaterialSI& m, const LawSettings& s, int dimension) {
    auto bad = [](const std::string& what) { throw InputError("'contact." + what); };
    if (dimension != 3)
      throw InputError("'contact.model' = \"hertz_mindlin\" needs spheres (dimension 3): Hertz's law has no disk counterpart");
    if (m.cohesion_N != 0) throw InputError("'material.cohesion_N' must be 0 under contact.model = \"hertz_mindlin\"");
    const double e = youngs(s), nu = poisson(s), ew = wall_youngs(s), nuw = wall_poisson(s);
    const double cor = key(s, "restitution"), xt = key(s, "tangential_damping_ratio");
    if (!std::isfinite(e) || !(e > 0)) bad("youngs_modulus_Pa' must be finite and positive");
    if (!(nu > -1 && nu < 0.5)) bad("poisson_ratio' must lie in (-1, 0.5)");
    if (!(ew > 0)) bad("wall_youngs_modulus_Pa' must be positive (inf: a rigid wall)");
    if (!(nuw > -1 && nuw < 0.5)) bad("wall_poisson_ratio' must lie in (-1, 0.5)");
    if (!(cor > 0 && cor <= 1)) bad("restitution' must lie in (0, 1]");
    if (!std::isfinite(xt) || xt < 0) bad("tangential_damping_ratio' must be finite and >= 0");
  }

  /// E* of two bodies (Pa); an infinite modulus is a rigid body.
  static double effective_modulus(double e1, double nu1, double e2, double nu2) {
    return 1.0 / ((1 - nu1 * nu1) / e1 + (std::isinf(e2) ? 0.0 : (1 - nu2 * nu2) / e2));
  }
  /// G* of two bodies (Pa).
  static double effective_shear_modulus(double e1, double nu1, double e2, double nu2) {
    return 1.0 / (2 * (2 - nu1) * (1 + nu1) / e1 + (std::isinf(e2) ? 0.0 : 2 * (2 - nu2) * (1 + nu2) / e2));
  }
  /// The restitution of a normal impact under Tsuji's damping α: in units where the overlap is
  /// (m v²/k)^(2/5) and the time that over v, every impact is X'' = −X^(3/2) − α X^(1/4) X' from
  /// X = 0, X' = 1, so e depends on α alone (not on the speed, the masses or the moduli). Classical
  /// RK4 in steps of 1e-4 until X returns to 0; e = −X' there.
  static double restitution_of_damping(double alpha) {
    auto acc = [alpha](double x, double v) {
      const double r = std::sqrt(x > 0 ? x : 0.0);
      return -x * r - alpha * std::sqrt(r) * v;
    };
    const double h = 1e-4;
    double x = 0, v = 1;
    for (long k = 0; k < 10000000; ++k) {
      const double a1 = acc(x, v);
      const double x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1, a2 = acc(x2, v2);
      const double x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2, a3 = acc(x3, v3);
      const double x4 = x + h * v3, v4 = v + h * a3, a4 = acc(x4, v4);
      const double xn = x + h / 6 * (v + 2 * v2 + 2 * v3 + v4), vn = v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      if (xn <= 0) return -(v + (vn - v) * x / (x - xn));  // the speed where X crosses 0 (linear)
      x = xn;
      v = vn;
    }
    return 0;
  }
  /// Tsuji's α that gives the restitution e exactly (bisection on restitution_of_damping to 1e-9
  /// in e); 0 for e = 1. The solve takes about 25 ms; the last answer is kept per thread, so that
  /// the pair and wall constants, the LAMMPS export's lines and the import's wall forces of one
  /// run solve it once.
  static double damping_for_restitution(double e) {
    thread_local double last_e = std::numeric_limits<double>::quiet_NaN(), last_alpha = 0;
    if (e == last_e) return last_alpha;
    last_alpha = solve_damping_for_restitution(e);
    last_e = e;
    return last_alpha;
  }
  static double solve_damping_for_restitution(double e) {
    if (e >= 1) return 0.0;
    double lo = 0, hi = 1;
    while (restitution_of_damping(hi) > e) hi *= 2;
    for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double em = restitution_of_damping(mid);
      if (std::abs(em - e) < 1e-9) return mid;
      (em > e ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  /// LAMMPS's polynomial for Tsuji's α(e) (`damping tsuji`); it does not give back e (0.5 gives
  /// 0.616: docs/contact-laws.md), so the law solves α itself. The LAMMPS export inverts it.
  static double lammps_tsuji_damping(double e) {
    const double e2 = e * e, e3 = e2 * e;
    return 1.2728 - 4.2783 * e + 11.087 * e2 - 22.348 * e3 + 27.467 * e2 * e2 - 18.022 * e3 * e2 + 4.8218 * e3 * e3;
  }

  /// K* of the dimensionless units: E* R_max (N/m) of a grain pair.
  static double scale_stiffness_N_m(const MaterialSI&, const LawSettings& s, double r_max_m) {
    return effective_modulus(youngs(s), poisson(s), youngs(s), poisson(s)) * r_max_m;
  }
  static Params build(const MaterialSI& m, const LawSettings& s, const Scales& sc, double r_max, double e2, double nu2) {
    const double stress = sc.force_N() / (sc.length_m * sc.length_m);
    Params p;
    p.e_star = effective_modulus(youngs(s), poisson(s), e2, nu2) / stress;
    p.g_star = effective_shear_modulus(youngs(s), poisson(s), e2, nu2) / stress;
    p.friction = m.friction;
    p.damping = damping_for_restitution(key(s, "restitution"));
    p.tangential_damping = key(s, "tangential_damping_ratio");
    p.idle_stiffness = 2 * p.e_star * std::sqrt(r_max * 1e-3 * r_max);  // R_max on a wall at Un = 1e-3 R_max
    return p;
  }
  static Params make(const MaterialSI& m, const LawSettings& s, const Scales& sc, double r_max) {
    return build(m, s, sc, r_max, youngs(s), poisson(s));
  }
  static Params make_wall(const MaterialSI& m, const LawSettings& s, const Scales& sc, double r_max) {
    return build(m, s, sc, r_max, wall_youngs(s), wall_poisson(s));
  }

  SEDROCK_ALWAYS_INLINE static bool needs_mass(const Params& p) { return p.damping != 0; }

  SEDROCK_ALWAYS_INLINE static ContactForce eval(const PairGeometry& g, Vec3& shear, double dt, const Params& p) {
    ContactForce out;
    const double a = std::sqrt(g.r_eff * g.overlap);
    const double kn_a = (4.0 / 3.0) * p.e_star * a;  // Fe = kn_a Un
    const double vn = g.v_rel.dot(g.n);
    const Vec3 vt = g.v_rel - vn * g.n;
    const double eta_n = p.damping * std::sqrt(g.m_eff * kn_a);
    out.normal = kn_a * g.overlap - eta_n * vn;

    if (vn > 0) {  // unloading: the history shrinks with the contact radius (mindlin_rescale)
      const double a_prev = std::sqrt(g.r_eff * (g.overlap + vn * dt));
      shear *= a / a_prev;
    }
    advance_tangential_history(shear, g.n, vt, dt);
    const double kt_a = 8.0 * p.g_star * a;
    const double eta_t = p.tangential_damping * eta_n;
    Vec3 ft = -kt_a * shear - eta_t * vt;
    const double limit = p.friction * std::abs(out.normal);
    const double ft2 = ft.squaredNorm();
    if (ft2 > limit * limit) {
      ft *= limit / std::sqrt(ft2);
      shear = -(ft + eta_t * vt) / kt_a;  // the spring that gives the capped force
      out.slipping = true;
    }
    out.force_on_b = out.normal * g.n + ft;
    return out;
  }

  /// dFe/dUn = 2 E* a.
  SEDROCK_ALWAYS_INLINE static double tangent_stiffness(const Params& p, double overlap, double r_eff) {
    return 2.0 * p.e_star * std::sqrt(r_eff * overlap);
  }
  /// Σ dFe/dUn of the wall's contacts; while it touches nothing, idle_stiffness.
  static double servo_stiffness(const Params& p, int /*contacts*/, double tangent_sum) {
    return tangent_sum > 0 ? tangent_sum : p.idle_stiffness;
  }
  /// T_R of the smallest grain (s).
  static double critical_dt_s(const MaterialSI& m, const LawSettings& s, double r_min_m, double /*m_min_kg*/) {
    const double nu = poisson(s), g = youngs(s) / (2 * (1 + nu));
    return M_PI * r_min_m * std::sqrt(m.density_kg_m3 / g) / (0.1631 * nu + 0.8766);
  }
  /// 8/15 E* sqrt(R*) Un^(5/2) + ½ (8 G* a) |s|².
  static double energy(const Params& p, double overlap, double r_eff, const Vec3& shear) {
    const double a = std::sqrt(r_eff * overlap);
    return (8.0 / 15.0) * p.e_star * a * overlap * overlap + 4.0 * p.g_star * a * shear.squaredNorm();
  }
  template <class IO>
  static void fields(IO& io, Params& p) {
    io.f(p.e_star); io.f(p.g_star); io.f(p.friction); io.f(p.damping); io.f(p.tangential_damping);
    io.f(p.idle_stiffness);
  }
};

}  // namespace sedrock::dem
