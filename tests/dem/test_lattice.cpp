// Verification: a regular hexagonal lattice of bonded disks under uniaxial stress has the closed-form
// plane moduli of a triangular spring network with normal and shear contact stiffnesses kn, ks:
//   E = 2√3 kn (kn + ks) / (t (3 kn + ks)),  ν = (kn − ks) / (3 kn + ks)
// (6.29e10 Pa and 0.092 for the paper's grains in series: kn = 4.0e10, ks = 2.65e10 N/m, t = 1 m).
// The lattice stands between a floor and a frictionless platen, its sides free; the platen moves
// in slowly, then holds while local damping brings the lattice to rest; the stress is the platen
// force over the lattice width, the strains come from interior disks only (the free edges relax).
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/dem/system.hpp"

using namespace sedrock::dem;

TEST(HexLattice, ModuliMatchTheClosedForm) {
  const double kn = 4.0e10, ks = 2.65e10, r = 0.23e-3, t = 1.0;
  const int nx = 30, ny = 30;
  SystemConfig c;
  c.dimension = 2;
  c.gravity_m_s2 = Vec3::Zero();
  c.material.density_kg_m3 = 2646;
  c.material.kn_N_m = kn;
  c.material.kt_N_m = ks;
  c.material.friction = 0.6;
  c.material.local_damping = 0.7;
  c.dt_s = 1.5e-8;
  c.skin_m = 0.05e-3;
  System s(c);
  const double dy = std::sqrt(3.0) * r;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s.add_grain(Vec3(r + 2 * r * i + (j % 2 ? r : 0), r + dy * j, 0), r, j * nx + i);
  const double top = r + dy * (ny - 1) + r;
  s.add_wall(Vec3::Zero(), Vec3::UnitY());
  const int platen = s.add_wall(Vec3(0, top, 0), -Vec3::UnitY());
  s.set_wall_friction(0, 0.0);
  s.set_wall_friction(platen, 0.0);
  s.initialize();
  for (const auto& [i, j] : s.pairs_within_gap(1e-9)) s.add_bond(i, j, 1e12, 1e12);
  s.set_bonds_unbreakable(true);
  ASSERT_EQ(s.bond_count(), std::size_t((nx - 1) * ny + (ny - 1) * (2 * nx - 1)));
  // Interior disks: the middle half of the rows and, in each, the middle half of the columns.
  auto mean_row_y = [&](int j) {
    double m = 0;
    for (int i = nx / 4; i < 3 * nx / 4; ++i) m += s.position_m(s.index_of_id(j * nx + i)).y();
    return m / (nx / 2);
  };
  auto row_span_x = [&](int j) {
    return s.position_m(s.index_of_id(j * nx + 3 * nx / 4)).x() - s.position_m(s.index_of_id(j * nx + nx / 4)).x();
  };
  const int j1 = ny / 4, j2 = 3 * ny / 4;
  const double h0 = mean_row_y(j2) - mean_row_y(j1);
  double w0 = 0;
  for (int j = j1; j <= j2; ++j) w0 += row_span_x(j);
  // Load to a strain of about 1e-4 in 30,000 steps (the wave crosses the lattice in ~200), hold 30,000.
  const double v = 1e-4 * top / (30000 * c.dt_s);
  s.set_wall_velocity(platen, Vec3(0, -v, 0));
  s.run(30000);
  s.set_wall_velocity(platen, Vec3::Zero());
  s.run(30000);
  const double eps_y = (h0 - (mean_row_y(j2) - mean_row_y(j1))) / h0;  // compression positive
  double w = 0;
  for (int j = j1; j <= j2; ++j) w += row_span_x(j);
  const double eps_x = (w0 - w) / w0;
  const double sigma = s.wall_normal_force_N(platen) / (nx * 2 * r * t);  // a row carries nx disks, 2r apart
  const double e_closed = 2 * std::sqrt(3.0) * kn * (kn + ks) / (t * (3 * kn + ks));
  const double nu_closed = (kn - ks) / (3 * kn + ks);
  ASSERT_GT(eps_y, 5e-5);  // the platen did load: half the ~1e-4 strain aimed for
  // 2%: the tolerance; edge relaxation and the residual motion after the hold are smaller.
  EXPECT_NEAR(sigma / eps_y, e_closed, 0.02 * e_closed);
  EXPECT_NEAR(-eps_x / eps_y, nu_closed, 0.02 * nu_closed);
  RecordProperty("E_pa", std::to_string(sigma / eps_y));
  RecordProperty("nu", std::to_string(-eps_x / eps_y));
  std::printf("hex lattice: E = %.4e Pa (closed form %.4e), nu = %.4f (closed form %.4f)\n", sigma / eps_y, e_closed,
              -eps_x / eps_y, nu_closed);
}
