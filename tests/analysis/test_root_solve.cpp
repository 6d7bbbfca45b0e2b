// Unit tests of the calibration solver: a smooth 2x2 system, and one with noise far below the
// Jacobian step (the situation of a calibration over whole simulations).
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/analysis/root_solve.hpp"

using sedrock::analysis::solve_roots;

TEST(RootSolve, FindsTheRootOfASmoothSystem) {
  auto f = [](const std::vector<double>& x) {
    return std::vector<double>{std::exp(x[0]) - 1.25, std::exp(x[1]) * (1 + 0.1 * x[0]) - 1.2};
  };
  const auto r = solve_roots(f, {0.0, 0.0}, 1e-6, 50);
  ASSERT_TRUE(r.converged);
  // 10× the stopping test |f_i| < 1e-6.
  EXPECT_NEAR(std::exp(r.x[0]), 1.25, 1e-5);
  EXPECT_NEAR(std::exp(r.x[1]) * (1 + 0.1 * r.x[0]), 1.2, 1e-5);
}

TEST(RootSolve, ToleratesNoiseBelowTheJacobianStep) {
  // A deterministic 0.2% "noise" that changes at the 1e-6 scale: GSL's default 1.5e-8 difference
  // step would see slopes of 1e5; a 0.05 step sees the true slope.
  auto f = [](const std::vector<double>& x) {
    const double n0 = 0.002 * std::sin(1e6 * x[0]), n1 = 0.002 * std::sin(1e6 * x[1] + 1);
    return std::vector<double>{x[0] - 0.223 + n0, x[1] - 0.182 + 0.3 * x[0] + n1};
  };
  const auto r = solve_roots(f, {0.0, 0.0}, 0.005, 30, 0.05);
  ASSERT_TRUE(r.converged);
  // |f_i| < 0.005 plus the 0.002 noise: x0 within 0.007; x1 within 0.007 + 0.3 × 0.007 = 0.0091.
  EXPECT_NEAR(r.x[0], 0.223, 0.01);
  EXPECT_NEAR(r.x[1], 0.182 - 0.3 * 0.223, 0.01);
}

TEST(RootSolve, RejectsBadArguments) {
  auto f = [](const std::vector<double>& x) { return x; };
  EXPECT_THROW(solve_roots(f, {}, 1e-6, 10), std::invalid_argument);
  EXPECT_THROW(solve_roots(f, {1.0}, 0, 10), std::invalid_argument);
  EXPECT_THROW(solve_roots(f, {1.0}, 1e-6, 10, 0), std::invalid_argument);
}
