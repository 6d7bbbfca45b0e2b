// Unit: quadratic least squares (the paper's Eq. 17 data as a check of the fitting code), Spearman
// rank correlation, the box-counting fit with its local slopes, and the damage parameter (Eq. 20).
#include <gtest/gtest.h>

#include <cmath>

#include "sedrock/analysis/fractal.hpp"
#include "sedrock/analysis/regression.hpp"

using namespace sedrock::analysis;

namespace {
// The paper's ten states (Figs. 18-19): x = 100 ε (axial strain in %), D.
const std::vector<double> kPaperX{0.407, 0.495, 0.523, 0.557, 0.585, 0.614, 0.633, 0.660, 0.689, 0.714};
const std::vector<double> kPaperD{0.44, 0.66, 0.78, 0.97, 1.07, 1.17, 1.23, 1.28, 1.33, 1.38};
}  // namespace

TEST(QuadraticFit, RecoversAnExactParabola) {
  std::vector<double> x{-1, 0, 0.5, 2, 3}, y;
  for (double v : x) y.push_back(1.25 * v * v - 0.5 * v + 3);
  const auto f = fit_quadratic(x, y);
  // Exact data: the coefficients and R² are round-off away from the parabola's.
  EXPECT_NEAR(f.a, 1.25, 1e-12);
  EXPECT_NEAR(f.b, -0.5, 1e-12);
  EXPECT_NEAR(f.c, 3, 1e-12);
  EXPECT_NEAR(f.r_squared, 1, 1e-12);
  // Loose: GSL forms the residual directly, ‖y − U Uᵀy‖ ≈ few·ε·‖y‖ ≈ 1e-14 (‖y‖ = 16), and
  // a_stderr = ‖r‖/√(n−3) · √((XᵀX)⁻¹₂₂) with √((XᵀX)⁻¹₂₂) = 0.28: ~2e-15. Even a χ² formed by
  // cancellation (‖y‖² − ‖Uᵀy‖² ≈ ε‖y‖²) would give only ~5e-8. 1e-6 just asserts "no scatter".
  EXPECT_NEAR(f.a_stderr, 0, 1e-6);  // exact data: zero residuals
  EXPECT_NEAR(f(2.0), 1.25 * 4 - 1 + 3, 1e-12);
}

TEST(QuadraticFit, ThePapersTenPointsGiveTheLeastSquaresCoefficients) {
  // Eq. 17 prints -1.40x² + 4.90x - 1.35, which is not the least-squares fit of the paper's own
  // points; that fit is -2.42x² + 6.03x - 1.65 (quoted to two decimals: tolerance 0.005).
  const auto f = fit_quadratic(kPaperX, kPaperD);
  EXPECT_NEAR(f.a, -2.42, 0.005);
  EXPECT_NEAR(f.b, 6.03, 0.005);
  EXPECT_NEAR(f.c, -1.65, 0.005);
  EXPECT_GT(f.r_squared, 0.98);  // the fit's R² is 0.982 (docs/cracks.md)
  // Its residual sum is smaller than Eq. 17's: the least-squares property itself.
  double ss_fit = 0, ss_eq17 = 0;
  for (size_t i = 0; i < kPaperX.size(); ++i) {
    const double x = kPaperX[i];
    ss_fit += std::pow(kPaperD[i] - f(x), 2);
    ss_eq17 += std::pow(kPaperD[i] - (-1.40 * x * x + 4.90 * x - 1.35), 2);
  }
  EXPECT_LT(ss_fit, ss_eq17);
}

TEST(QuadraticFit, StandardErrorsMatchTheNormalEquations) {
  // Independent check: cov = s² (XᵀX)⁻¹ with s² = RSS/(n-3), (XᵀX)⁻¹ by the adjugate.
  const auto f = fit_quadratic(kPaperX, kPaperD);
  double m[3][3] = {};
  for (double x : kPaperX) {
    const double p[3] = {1, x, x * x};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] += p[i] * p[j];
  }
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const double inv00 = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  const double inv22 = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  double rss = 0;
  for (size_t i = 0; i < kPaperX.size(); ++i) rss += std::pow(kPaperD[i] - f(kPaperX[i]), 2);
  const double s2 = rss / (kPaperX.size() - 3);
  EXPECT_NEAR(f.c_stderr, std::sqrt(s2 * inv00), 1e-6 * std::sqrt(s2 * inv00));  // relative 1e-6: conditioning of XᵀX
  EXPECT_NEAR(f.a_stderr, std::sqrt(s2 * inv22), 1e-6 * std::sqrt(s2 * inv22));
}

TEST(QuadraticFit, RejectsBadInput) {
  EXPECT_THROW(fit_quadratic({1, 2}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(fit_quadratic({1, 1, 2, 2}, {1, 2, 3, 4}), std::invalid_argument);
  EXPECT_THROW(fit_quadratic({1, 2, 3}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(fit_quadratic({1, 2, 3}, {1, NAN, 2}), std::invalid_argument);
}

TEST(Spearman, RanksAndTies) {
  // Closed forms of rank sums: 1e-12 is round-off.
  EXPECT_NEAR(spearman_rank_correlation({1, 2, 3, 4}, {10, 20, 25, 100}), 1.0, 1e-12);
  EXPECT_NEAR(spearman_rank_correlation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0, 1e-12);
  // 1 - 6 Σd² / (n (n² - 1)) with d = (-1, 1, -1, 1, 0): 1 - 24/120.
  EXPECT_NEAR(spearman_rank_correlation({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-12);
  // Ties share the mean rank: ranks (1, 2.5, 2.5, 4) against (1, 2, 3, 4): 4.5 / sqrt(4.5 · 5).
  EXPECT_NEAR(spearman_rank_correlation({1, 2, 2, 3}, {1, 2, 3, 4}), 4.5 / std::sqrt(22.5), 1e-12);
  EXPECT_NEAR(spearman_rank_correlation(kPaperX, kPaperD), 1.0, 1e-12);
  EXPECT_THROW(spearman_rank_correlation({1, 1, 1}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(spearman_rank_correlation({1}, {1}), std::invalid_argument);
}

TEST(BoxCountingFit, PowerLawGivesItsExponentAndLocalSlopes) {
  std::vector<double> a{0.04, 0.02, 0.01, 0.005}, n;
  for (double v : a) n.push_back(3.0 * std::pow(v / 0.04, -1.5));
  const auto f = fit_box_counting(a, n);
  // An exact power law (and exact slopes 2 and 1 below): round-off of the logarithms only.
  EXPECT_NEAR(f.dimension, 1.5, 1e-12);
  EXPECT_NEAR(f.r_squared, 1, 1e-12);
  EXPECT_EQ(f.n, 4);
  ASSERT_EQ(f.local_slopes.size(), 3u);
  for (double s : f.local_slopes) EXPECT_NEAR(s, 1.5, 1e-12);
  // A kink: slope 2 then 1 between the sizes, the fit in between.
  const auto k = fit_box_counting({8, 4, 2, 1}, {1, 4, 8, 16});
  EXPECT_NEAR(k.local_slopes[0], 2, 1e-12);
  EXPECT_NEAR(k.local_slopes[2], 1, 1e-12);
  EXPECT_GT(k.dimension, 1);
  EXPECT_LT(k.dimension, 2);
  EXPECT_GT(k.dimension_stderr, 0);
  EXPECT_THROW(fit_box_counting({1}, {1}), std::invalid_argument);
  EXPECT_THROW(fit_box_counting({2, 1}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(fit_box_counting({1, 1}, {2, 3}), std::invalid_argument);
}

// The scaling range the local slopes show (issue 19): a series by √2 from 8 mm to 0.125 mm.
TEST(ScalingRange, FindsThePowerLawAndNothingWhereThereIsNone) {
  std::vector<double> a;
  for (int k = 0; k <= 12; ++k) a.push_back(8e-3 / std::pow(std::sqrt(2.0), k));
  const std::vector<bool> all(a.size(), true);
  // One power law over all 1.8 decades: the whole series, D exact.
  std::vector<double> n;
  for (double v : a) n.push_back(5 * std::pow(v / 8e-3, -1.3));
  auto r = find_scaling_range(a, n, all, 0.1, 0.6);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->first, 0u);
  EXPECT_EQ(r->last, a.size() - 1);
  EXPECT_NEAR(r->fit.dimension, 1.3, 1e-12);  // an exact power law: round-off only
  EXPECT_NEAR(r->decades, std::log10(64.0), 1e-12);
  // Two regimes: slope 2 over the 5 largest sizes (4 local slopes), then slope 1 from the kink
  // (index 4) to the smallest (9 sizes, 8 local slopes): the wider one, slope 1, is found.
  std::vector<double> kink(a.size());
  kink[0] = 1;
  for (std::size_t k = 1; k < a.size(); ++k) kink[k] = kink[k - 1] * std::pow(std::sqrt(2.0), k <= 4 ? 2.0 : 1.0);
  r = find_scaling_range(a, kink, all, 0.1, 0.6);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->first, 4u);
  EXPECT_EQ(r->last, a.size() - 1);
  EXPECT_NEAR(r->fit.dimension, 1.0, 1e-12);
  // The same with the small sizes unusable (saturated, say): only the slope-2 run is left.
  std::vector<bool> coarse(a.size(), false);
  for (std::size_t k = 0; k <= 4; ++k) coarse[k] = true;
  r = find_scaling_range(a, kink, coarse, 0.1, 0.6);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->fit.dimension, 2.0, 1e-12);
  EXPECT_EQ(r->last, 4u);
  // Local slopes that drift steadily, 0.05 a step (0.6 over the series): no run of a factor 4
  // (4 local slopes, whose drift spans 0.15, ±0.075 about the fit) stays within 0.05 of its fit,
  // but every run stays within 0.1.
  std::vector<double> drift(a.size());
  drift[0] = 1;
  for (std::size_t k = 1; k < a.size(); ++k) drift[k] = drift[k - 1] * std::pow(std::sqrt(2.0), 1.0 + 0.05 * double(k));
  EXPECT_FALSE(find_scaling_range(a, drift, all, 0.05, 0.6).has_value());
  r = find_scaling_range(a, drift, all, 0.1, 0.6);
  ASSERT_TRUE(r.has_value());
  EXPECT_LE(r->max_deviation, 0.1);
  EXPECT_THROW(find_scaling_range({1, 2, 3}, {1, 1, 1}, {true, true, true}, 0.1, 0.6), std::invalid_argument);
  EXPECT_THROW(find_scaling_range(a, n, all, -0.1, 0.6), std::invalid_argument);
}

TEST(Damage, Eq20) {
  EXPECT_DOUBLE_EQ(damage_parameter(1806, 24084), 1806.0 / 24084.0);
  EXPECT_DOUBLE_EQ(damage_parameter(0, 10), 0);
  EXPECT_THROW(damage_parameter(1, 0), std::invalid_argument);
  EXPECT_THROW(damage_parameter(-1, 10), std::invalid_argument);
}
