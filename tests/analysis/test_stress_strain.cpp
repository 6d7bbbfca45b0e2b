// Unit tier: the stress-strain record's readings (analysis/stress_strain.hpp) on curves whose
// answers are known by hand: a value between samples, σ̄ at the paper's ten strains, the broken
// fraction at a strain.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sedrock/analysis/stress_strain.hpp"

using namespace sedrock::analysis;

TEST(ValueAtStrain, LinearBetweenSamplesFirstCrossingAndUnknownPastTheEnd) {
  const std::vector<double> e = {0.0, 0.001, 0.002, 0.002, 0.003};
  const std::vector<double> v = {0.0, 10.0, 30.0, 50.0, 40.0};
  EXPECT_DOUBLE_EQ(value_at_strain(e, v, 0.0005), 5.0);
  EXPECT_DOUBLE_EQ(value_at_strain(e, v, 0.0015), 20.0);
  EXPECT_DOUBLE_EQ(value_at_strain(e, v, 0.002), 30.0);  // the first sample at that strain
  EXPECT_DOUBLE_EQ(value_at_strain(e, v, 0.0025), 45.0);
  EXPECT_DOUBLE_EQ(value_at_strain(e, v, -1.0), 0.0);    // before the record: its first value
  EXPECT_TRUE(std::isnan(value_at_strain(e, v, 0.0031)));
  EXPECT_THROW(value_at_strain(e, {1.0}, 0.001), std::invalid_argument);
}

TEST(SigmaBar, AtThePapersTenStrainsOverTheLargestSigma1) {
  // A tent: σ1 = 100 ε/0.00614 MPa up to the peak at 0.614%, then down by half a per cent of
  // strain to 0 at 1.114%; the record ends at 0.69%.
  std::vector<double> e, s;
  for (int k = 0; k <= 690; ++k) {
    const double x = k * 1e-5;
    e.push_back(x);
    s.push_back(x <= 0.00614 ? 100e6 * x / 0.00614 : 100e6 * (1 - (x - 0.00614) / 0.005));
  }
  const std::vector<double> bar = sigma_bar_at_paper_strains(e, s);
  ASSERT_EQ(bar.size(), 10u);
  const double peak = 100e6 * 0.00614 / 0.00614;  // the sample at 0.614% is the largest
  for (int k = 0; k < 9; ++k) {
    const double x = kPaperStrains[k];
    const double want = (x <= 0.00614 ? 100e6 * x / 0.00614 : 100e6 * (1 - (x - 0.00614) / 0.005)) / peak;
    EXPECT_NEAR(bar[std::size_t(k)], want, 1e-9) << x;  // linear between samples: exact up to round-off
  }
  EXPECT_TRUE(std::isnan(bar[9]));  // 0.714% is past the record
  EXPECT_THROW(sigma_bar_at_paper_strains(e, std::vector<double>(e.size(), -1.0)), std::invalid_argument);
}

TEST(BrokenFraction, TheLastSampleAtOrBeforeTheStrain) {
  const std::vector<double> e = {0.0, 0.001, 0.002};
  const std::vector<double> b = {0, 5, 20};
  EXPECT_DOUBLE_EQ(broken_fraction_at(e, b, 100, 0.0015), 0.05);
  EXPECT_DOUBLE_EQ(broken_fraction_at(e, b, 100, 0.002), 0.20);
  EXPECT_EQ(broken_fraction_at(e, b, 100, 0.0021), -1);
  EXPECT_DOUBLE_EQ(strain_at_broken_fraction(e, b, 100, 0.05), 0.001);
}

// The paper's σ̄ points are its Eq. 18 (18.88σ̄² − 30.23σ̄ + 12.43, larger root) and Eq. 19
// (63.99σ̄² − 130.53σ̄ + 67.71, smaller root) solved at its Figs. 18-19 D values: the table in
// stress_strain.hpp to its three printed decimals (±0.0005), 1 at the peak state.
TEST(SigmaBar, ThePapersPointsSolveItsFits) {
  const double d[10] = {0.44, 0.66, 0.78, 0.97, 1.07, 1.17, 1.23, 1.28, 1.33, 1.38};
  for (int k = 0; k < 10; ++k) {
    if (k == 5) {
      EXPECT_EQ(kPaperSigmaBar[k], 1.0);
      continue;
    }
    const bool pre = k < 5;
    const double a = pre ? 18.88 : 63.99, b = pre ? -30.23 : -130.53, c = (pre ? 12.43 : 67.71) - d[k];
    const double disc = b * b - 4 * a * c;
    ASSERT_GE(disc, 0) << k;
    const double root = pre ? (-b + std::sqrt(disc)) / (2 * a) : (-b - std::sqrt(disc)) / (2 * a);
    EXPECT_NEAR(kPaperSigmaBar[k], root, 0.0005) << "state " << k;
  }
}
