// Transport on label images (pore_graph, stokes_lbm, conduction): closed forms (plane Poiseuille,
// the square duct's series, Zick & Homsy's sphere arrays, Maxwell's dilute suspension), the
// independence of k from the relaxation time, the reservoirs against the periodic cell, and the
// cases with no path. TransportUnit.* are unit tier; TransportVerification.* verification.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sedrock/voxel/conduction.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/pore_graph.hpp"
#include "sedrock/voxel/stokes_lbm.hpp"
#include "transport_cases.hpp"

using namespace sedrock::voxel;
namespace tc = sedrock::voxel::testing;

namespace {
TransportBoundaries periodic_cell() {
  TransportBoundaries b;
  b.periodic = true;
  return b;
}
StokesOptions tight(int threads = 1) {
  StokesOptions o;
  o.tolerance = 1e-9;
  o.threads = threads;
  return o;
}
}  // namespace

// --- the pore graph ---------------------------------------------------------------------------

TEST(TransportUnit, EnclosedPoresAreDroppedAndAPathIsFound) {
  // A 6³ block of grain with a straight 1-voxel channel along z and an enclosed pore voxel.
  LabelVolume v = tc::empty_volume(6, 6, 6);
  for (auto& l : v.labels) l = 1;
  for (int k = 0; k < 6; ++k) v.labels[v.index(2, 2, k)] = 0;
  v.labels[v.index(4, 4, 3)] = 0;  // enclosed
  TransportBoundaries b;
  const PoreGraph z = build_pore_graph(v, 2, b, 0);
  EXPECT_TRUE(z.percolates);
  EXPECT_EQ(z.sample_pore_voxels, 7);
  EXPECT_EQ(z.node_count(), 6);  // the channel only
  const PoreGraph x = build_pore_graph(v, 0, b, 0);
  EXPECT_FALSE(x.percolates);    // the channel touches neither x face
  const PoreGraph zr = build_pore_graph(v, 2, b, 3);
  EXPECT_EQ(zr.dims[2], 12);
  EXPECT_EQ(zr.node_count(), 6 + 2 * 3 * 36);  // the reservoirs are all fluid
  EXPECT_EQ(zr.sample_nodes, 6);
}

TEST(TransportUnit, PeriodicPercolationNeedsAWindingPath) {
  // A U-shaped pore: two legs along z at x = 1 and x = 4 (z = 0..4) joined at z = 0. It crosses
  // the periodic seams along x and y (the grain there is solid, so it does not) and lies within one
  // period along z: it does not percolate ...
  LabelVolume v = tc::empty_volume(6, 3, 6);
  for (auto& l : v.labels) l = 1;
  for (int k = 0; k < 5; ++k) {
    v.labels[v.index(1, 1, k)] = 0;
    v.labels[v.index(4, 1, k)] = 0;
  }
  for (int i = 1; i <= 4; ++i) v.labels[v.index(i, 1, 0)] = 0;
  const PoreGraph u = build_pore_graph(v, 2, periodic_cell(), 0);
  EXPECT_FALSE(u.percolates);
  EXPECT_EQ(u.node_count(), 0);
  // ... until one leg reaches the top face, where it meets its own image across the seam.
  v.labels[v.index(1, 1, 5)] = 0;
  const PoreGraph w = build_pore_graph(v, 2, periodic_cell(), 0);
  EXPECT_TRUE(w.percolates);
  EXPECT_EQ(w.node_count(), 13);
}

TEST(TransportUnit, BadOptionsAreRefusedNamingTheKey) {
  const LabelVolume v = tc::slit(2, 4);
  StokesOptions o;
  o.tau = 0.5;
  try {
    solve_stokes(v, 0, periodic_cell(), o);
    FAIL() << "tau 0.5 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("flow.tau"), std::string::npos) << e.what();
  }
  o = StokesOptions{};
  o.magic = std::nan("");
  EXPECT_THROW(solve_stokes(v, 0, periodic_cell(), o), InputError);
  o = StokesOptions{};
  o.check_every = 0;
  EXPECT_THROW(solve_stokes(v, 0, periodic_cell(), o), InputError);
  EXPECT_THROW(solve_stokes(v, 3, periodic_cell(), StokesOptions{}), InputError);
  ConductionOptions c;
  c.tolerance = -1;
  EXPECT_THROW(solve_conduction(v, 0, periodic_cell(), c), InputError);
}

// flow.tau = auto (the default): ν = (τ+ − ½)/3 = 2.4 r_h²/L with τ+ kept in [0.55, 3]
// (stokes_lbm.hpp). A slit of h pore rows in a periodic cell has h pore voxels and two pore–solid
// faces per column: r_h = h/2 exactly. A τ+ given is used as given.
TEST(TransportUnit, AutoTauFollowsTheHydraulicRadiusOverTheLength) {
  EXPECT_DOUBLE_EQ(auto_tau_plus(1.5, 120), 0.5 + 3 * 2.4 * 2.25 / 120);
  EXPECT_DOUBLE_EQ(auto_tau_plus(0.5, 1000), 0.55);
  EXPECT_DOUBLE_EQ(auto_tau_plus(50, 10), 3.0);
  EXPECT_DOUBLE_EQ(auto_tau_plus(std::numeric_limits<double>::infinity(), 10), 3.0);
  const LabelVolume v = tc::slit(3, 8, 40, 4);
  StokesOptions o;
  const StokesResult r = solve_stokes(v, 0, periodic_cell(), o);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_TRUE(r.tau_chosen);
  EXPECT_DOUBLE_EQ(r.hydraulic_radius_voxels, 1.5);
  EXPECT_EQ(r.length_voxels, 40);
  EXPECT_DOUBLE_EQ(r.tau, auto_tau_plus(1.5, 40));
  EXPECT_DOUBLE_EQ(r.tau_minus, 0.5 + o.magic / (r.tau - 0.5));
  o.tau = 0.8;
  const StokesResult given = solve_stokes(v, 0, periodic_cell(), o);
  EXPECT_FALSE(given.tau_chosen);
  EXPECT_DOUBLE_EQ(given.tau, 0.8);
  EXPECT_NEAR(given.permeability_voxel2 / r.permeability_voxel2, 1.0, 1e-4);
}

TEST(TransportUnit, NoPathGivesZeroPermeabilityAtOnce) {
  // Grain everywhere but a pore layer normal to z: flow along z has no path, along x it has.
  LabelVolume v = tc::empty_volume(8, 8, 8);
  for (auto& l : v.labels) l = 1;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) v.labels[v.index(i, j, 4)] = 0;
  TransportBoundaries b;
  const StokesResult s = solve_stokes(v, 2, b, StokesOptions{});
  EXPECT_FALSE(s.percolates);
  EXPECT_EQ(s.permeability_voxel2, 0.0);
  EXPECT_EQ(s.steps, 0);
  EXPECT_NE(s.message.find("no connected pore path"), std::string::npos);
  const ConductionResult c = solve_conduction(v, 2, b, ConductionOptions{});
  EXPECT_FALSE(c.percolates);
  EXPECT_TRUE(std::isinf(c.formation_factor));
  EXPECT_GT(solve_stokes(v, 0, b, StokesOptions{}).permeability_voxel2, 0.0);
}

TEST(TransportUnit, ASolveThatCannotConvergeSaysSo) {
  const LabelVolume v = tc::square_duct(6);
  StokesOptions o;
  o.max_steps = 50;
  o.check_every = 10;
  o.tolerance = 1e-12;
  const StokesResult r = solve_stokes(v, 0, periodic_cell(), o);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.steps, 50);
  EXPECT_NE(r.message.find("not converged"), std::string::npos);
}

TEST(TransportUnit, TheSolveIsTheSameOnAnyNumberOfThreads) {
  const LabelVolume v = tc::sphere_cell(40, 0.216);  // 50,000 nodes: two threads' worth
  StokesOptions o;
  o.max_steps = 100;
  o.tolerance = 1e-300;
  o.threads = 1;
  const StokesResult one = solve_stokes(v, 1, TransportBoundaries{}, o);
  o.threads = 2;
  const StokesResult two = solve_stokes(v, 1, TransportBoundaries{}, o);
  EXPECT_EQ(one.permeability_voxel2, two.permeability_voxel2);  // bitwise
  ConductionOptions c;
  c.threads = 1;
  const double f1 = solve_conduction(v, 1, TransportBoundaries{}, c).formation_factor;
  c.threads = 2;
  EXPECT_EQ(f1, solve_conduction(v, 1, TransportBoundaries{}, c).formation_factor);
}

// Two channels along y that touch only at an edge (a bump of each, diagonal neighbours in the y–z
// plane, the two voxels beside the edge solid) are two channels: with the edge sealed the pair's k
// is the sum of each alone in the same cell. Each channel is narrowed at a different place, so that
// their pressures differ at the contact: with the D3Q19 diagonal link left open there, fluid crosses
// from one to the other and the sum is off.
TEST(TransportUnit, ChannelsSharingOnlyAnEdgeAreSeparateChannels) {
  auto cell = [](bool with_a, bool with_b) {
    LabelVolume v = tc::empty_volume(2, 12, 10);
    std::fill(v.labels.begin(), v.labels.end(), 1);
    auto open = [&](std::int64_t j, std::int64_t k) {
      for (std::int64_t i = 0; i < 2; ++i) v.labels[v.index(i, j, k)] = 0;
    };
    for (std::int64_t j = 0; j < 12; ++j) {
      if (with_a) {
        for (std::int64_t k = 1; k <= (j == 1 || j == 2 ? 1 : 3); ++k) open(j, k);  // z 1..3, narrowed at y 1, 2
        if (j == 6) open(6, 4);                                                       // its bump
      }
      if (with_b) {
        for (std::int64_t k = 6; k <= (j == 9 || j == 10 ? 6 : 8); ++k) open(j, k);  // z 6..8, narrowed at y 9, 10
        if (j == 7) open(7, 5);                                                       // its bump, diagonal to A's
      }
    }
    return v;
  };
  StokesOptions o = tight();
  o.tolerance = 1e-11;
  const double both = solve_stokes(cell(true, true), 1, periodic_cell(), o).permeability_voxel2;
  const double a = solve_stokes(cell(true, false), 1, periodic_cell(), o).permeability_voxel2;
  const double b = solve_stokes(cell(false, true), 1, periodic_cell(), o).permeability_voxel2;
  ASSERT_GT(a, 0);
  ASSERT_GT(b, 0);
  EXPECT_NEAR(both / (a + b), 1.0, 1e-7);
  o.seal_edges = false;
  const double leaky = solve_stokes(cell(true, true), 1, periodic_cell(), o).permeability_voxel2;
  // The leak is 8e-5 of k here, 800 times the sealed pair's agreement: the geometry exercises the link.
  EXPECT_GT(std::abs(leaky / (a + b) - 1.0), 2e-5) << "the open diagonal link should couple the channels";
}

// --- closed forms ------------------------------------------------------------------------------

// Plane Poiseuille. With Λ = 3/16 the TRT solution at the nodes is the exact parabola; the flux is
// its midpoint sum over the h fluid rows, h³/6 + h/12 (in units of G/2ν), so k = φ (h²/12 + 1/24):
// the relative excess 1/(2h²) is the quadrature of the voxel image, not an error of the solve.
TEST(TransportVerification, SlitFlowIsTheNodalParabola) {
  for (int h : {3, 6, 10}) {
    const LabelVolume v = tc::slit(h, 2 * h);
    const StokesResult r = solve_stokes(v, 0, periodic_cell(), tight());
    ASSERT_TRUE(r.converged) << r.message;
    const double nodal = 0.5 * (h * h / 12.0 + 1.0 / 24.0);
    EXPECT_NEAR(r.permeability_voxel2 / nodal, 1.0, 1e-6) << "h = " << h;
    EXPECT_NEAR(r.permeability_voxel2 / tc::slit_permeability(h, 2 * h), 1.0, 0.5 / (h * h) + 1e-6);
  }
}

// F = 1/φ along a slit, exactly (series conductances), between electrodes and in a periodic cell.
TEST(TransportVerification, SlitFormationFactorIsOneOverPorosity) {
  const LabelVolume v = tc::slit(3, 8, 10, 5);
  for (bool periodic : {false, true}) {
    TransportBoundaries b;
    b.periodic = periodic;
    const ConductionResult r = solve_conduction(v, 0, b, ConductionOptions{});
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(r.formation_factor, 8.0 / 3.0, 1e-7) << (periodic ? "periodic" : "electrodes");
  }
}

// The square duct against its series solution; the error falls with the resolution.
TEST(TransportVerification, SquareDuctConvergesToTheSeriesSolution) {
  double previous = 1;
  for (int a : {6, 12, 18}) {
    const LabelVolume v = tc::square_duct(a);
    const StokesResult r = solve_stokes(v, 0, periodic_cell(), tight());
    ASSERT_TRUE(r.converged) << r.message;
    const double phi = double(a * a) / double((a + 2) * (a + 2));
    const double err = std::abs(r.permeability_voxel2 / (phi * tc::square_duct_permeability(a)) - 1);
    EXPECT_LT(err, previous) << "a = " << a;
    previous = err;
  }
  EXPECT_LT(previous, 0.005);  // 0.3% at a = 18
}

// k does not depend on τ+ at fixed Λ (the TRT property the method is chosen for).
TEST(TransportVerification, PermeabilityDoesNotDependOnTheRelaxationTime) {
  const LabelVolume v = tc::sphere_cell(16, 0.343);
  std::vector<double> k;
  for (double tau : {0.6, 1.0, 2.0, 4.0}) {
    StokesOptions o = tight();
    o.tau = tau;
    const StokesResult r = solve_stokes(v, 0, periodic_cell(), o);
    ASSERT_TRUE(r.converged) << r.message;
    k.push_back(r.permeability_voxel2);
  }
  for (double x : k) EXPECT_NEAR(x / k[0], 1.0, 1e-4);
}

// Nor on the stopping rules: the LBM tolerance from 1e-4 to 1e-8 moves k by less than 1%, the CG
// tolerance from 1e-6 to 1e-11 moves F by less than 1e-4.
TEST(TransportVerification, ResultsDoNotDependOnTheTolerances) {
  const LabelVolume v = tc::sphere_cell(16, 0.343);
  StokesOptions loose = tight(), strict = tight();
  loose.tolerance = 1e-4;
  strict.tolerance = 1e-8;
  const double k_loose = solve_stokes(v, 0, periodic_cell(), loose).permeability_voxel2;
  const double k_strict = solve_stokes(v, 0, periodic_cell(), strict).permeability_voxel2;
  EXPECT_NEAR(k_loose / k_strict, 1.0, 0.01);
  ConductionOptions c_loose, c_strict;
  c_loose.tolerance = 1e-6;
  c_strict.tolerance = 1e-11;
  const double f_loose = solve_conduction(v, 0, TransportBoundaries{}, c_loose).formation_factor;
  const double f_strict = solve_conduction(v, 0, TransportBoundaries{}, c_strict).formation_factor;
  EXPECT_NEAR(f_loose / f_strict, 1.0, 1e-4);
}

// Zick & Homsy's simple cubic arrays (voxel spheres of the array's solid fraction): the staircase
// sphere under bounce-back is a slightly larger obstacle than the sphere, so k is low by an error
// that falls about as 1/a. Measured (Λ = 3/16): c = 0.216 at a = 6.0, 8.2, 10.4 voxels: −7.1%, −3.4%,
// −2.9%; touching spheres (c = 0.5236) at a = 5, 8, 11: −14%, −9.6%, −7.3%. The bounds below are
// those errors with a margin of about a tenth; the full table, to a >= 20, is in docs/transport.md.
// τ+ = 1.5 converges in fewer steps than 1 to the same k (the test above).
TEST(TransportVerification, SphereArraysApproachZickAndHomsy) {
  struct Case {
    double c, K;
    std::vector<int> cells;
    double finest_error;
  };
  for (const Case& cs : {Case{0.216, 7.442, {16, 22, 28}, 0.033}, Case{0.5236, 42.1, {10, 16, 22}, 0.08}}) {
    double previous = 1;
    for (int n : cs.cells) {
      double a = 0;
      const LabelVolume v = tc::sphere_cell(n, cs.c, &a);
      StokesOptions o = tight();
      o.tau = 1.5;
      const StokesResult r = solve_stokes(v, 0, periodic_cell(), o);
      ASSERT_TRUE(r.converged) << r.message;
      const double err = r.permeability_voxel2 / tc::sphere_array_permeability(a, cs.c, cs.K) - 1;
      EXPECT_LT(err, 0.0) << "c = " << cs.c << ", a = " << a;  // low, as a larger obstacle
      EXPECT_LT(std::abs(err), previous) << "c = " << cs.c << ", a = " << a;
      previous = std::abs(err);
    }
    EXPECT_LT(previous, cs.finest_error) << "c = " << cs.c;
  }
}

// Maxwell's F = (2 + c)/(2(1 − c)) for a dilute array of insulating spheres. At a = 11 voxels F is
// 0.24% above it (F − 1 is 5.9% above: the staircase surface, as for the flow, makes a larger
// obstacle; 3.5% at a = 20).
TEST(TransportVerification, DiluteSphereArrayFormationFactorIsMaxwells) {
  const LabelVolume v = tc::sphere_cell(60, 0.027);
  const ConductionResult r = solve_conduction(v, 0, periodic_cell(), ConductionOptions{});
  ASSERT_TRUE(r.converged) << r.message;
  const double maxwell = tc::maxwell_formation_factor(0.027);
  EXPECT_GT(r.formation_factor, maxwell);
  EXPECT_LT(r.formation_factor / maxwell - 1, 0.003);
}

// A sample between reservoirs has nearly the periodic cell's k: four cells of a sphere array along
// the axis (lateral faces periodic) give k 1.2% below the cell's (the entry and exit of the first
// and last cells), and the same F to 1e-8 (the potential is periodic in the column too).
TEST(TransportVerification, ReservoirsAgreeWithThePeriodicCell) {
  const LabelVolume cell = tc::sphere_cell(12, 0.343);
  LabelVolume column = tc::empty_volume(12, 12, 48);  // four cells along z
  for (int k = 0; k < 48; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) column.labels[column.index(i, j, k)] = cell.at(i, j, k % 12);
  const StokesResult p = solve_stokes(cell, 2, periodic_cell(), tight());
  TransportBoundaries b;
  b.lateral_periodic = {true, true, false};
  const StokesResult r = solve_stokes(column, 2, b, tight());
  ASSERT_TRUE(p.converged && r.converged);
  EXPECT_LT(r.permeability_voxel2 / p.permeability_voxel2, 1.0);
  EXPECT_GT(r.permeability_voxel2 / p.permeability_voxel2, 0.98);
  const ConductionResult fp = solve_conduction(cell, 2, periodic_cell(), ConductionOptions{});
  const ConductionResult fr = solve_conduction(column, 2, b, ConductionOptions{});
  EXPECT_NEAR(fr.formation_factor / fp.formation_factor, 1.0, 1e-6);
}
