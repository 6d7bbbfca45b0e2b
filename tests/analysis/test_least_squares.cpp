// Unit tests of the GSL least-squares wrapper.
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/analysis/least_squares.hpp"

using namespace sedrock::analysis;

TEST(LeastSquares, RecoversExactLine) {
  std::vector<double> x{0, 1, 2, 3}, y;
  for (double v : x) y.push_back(2.5 - 0.75 * v);
  const auto f = fit_line(x, y);
  // Exact data: round-off only.
  EXPECT_NEAR(f.slope, -0.75, 1e-12);
  EXPECT_NEAR(f.intercept, 2.5, 1e-12);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
}

TEST(LeastSquares, RejectsBadInput) {
  EXPECT_THROW(fit_line({1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(fit_line({1.0, 2.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(fit_line({1.0, 2.0}, std::vector<double>{1.0, NAN}), std::invalid_argument);
}

TEST(LeastSquares, MeanStd) {
  const auto m = mean_std({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.stddev, 1.2909944487358056, 1e-12);  // sqrt(5/3): round-off only
}
