// core/statistics.hpp against published values and exact cases.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/statistics.hpp"

namespace wallforce {
namespace {

TEST(Statistics, QuantileInterpolatesBetweenOrderStatistics) {
  // Hyndman & Fan (1996) type 7, R's default: quantile(1:20, 0.95) = 19.05, quantile(c(1,2,3,4), 0.5) = 2.5.
  // The order statistics are exact in binary, so 1e-12 fails any other interpolation rule (types 4-9 differ
  // by >= 0.01 here).
  std::vector<double> twenty;
  for (int k = 20; k >= 1; --k) twenty.push_back(k);  // unsorted on purpose
  EXPECT_NEAR(quantile(twenty, 0.95), 19.05, 1e-12);
  EXPECT_NEAR(quantile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.5, 1e-12);
  EXPECT_EQ(quantile({7.0}, 0.95), 7.0);
  EXPECT_EQ(quantile({}, 0.5), 0.0);
}

TEST(Statistics, StudentQuantileMatchesTheTable) {
  // t_{0.975, nu}: NIST/SEMATECH e-Handbook of Statistical Methods, Table 1.3.6.7.2 (12.706, 2.262, 2.042,
  // 1.984 to three decimals); six decimals as R's qt(0.975, nu). Tolerance 1e-6: the reference is rounded to
  // six decimals (<= 5e-7) and GSL's inversion is far more accurate; the three-decimal table fails it.
  EXPECT_NEAR(student_t_975(1), 12.706205, 1e-6);
  EXPECT_NEAR(student_t_975(9), 2.262157, 1e-6);
  EXPECT_NEAR(student_t_975(30), 2.042272, 1e-6);
  EXPECT_NEAR(student_t_975(100), 1.983972, 1e-6);
  EXPECT_EQ(student_t_975(0), 0.0);
}

TEST(Statistics, PolynomialFitRecoversAnExactCubic) {
  // Data on an exact cubic: least squares returns it to round-off. The Vandermonde matrix on [-1, 0] has a
  // condition number ~1e2, so 1e-12 is a hundredfold margin over double round-off and far below any
  // coefficient error a wrong column or degree would make.
  const std::vector<double> c = {0.4, 0.1, -0.2, 0.05};
  std::vector<double> x, y;
  for (int k = 0; k < 9; ++k) {
    x.push_back(-1.0 + k / 8.0);
    y.push_back(polynomial_value(c, x.back()));
  }
  EXPECT_NEAR(polynomial_value(c, -1.0 / 3.0), 0.4 - 0.1 / 3.0 - 0.2 / 9.0 - 0.05 / 27.0, 1e-15);
  const std::vector<double> fit = polynomial_fit(x, y, 3);
  ASSERT_EQ(fit.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(fit[k], c[k], 1e-12) << "coefficient " << k;
  // Two points: the degree drops to the line through them; none: no polynomial.
  const std::vector<double> line = polynomial_fit({0.0, 2.0}, {1.0, 5.0}, 3);
  ASSERT_EQ(line.size(), 2u);
  EXPECT_NEAR(line[0], 1.0, 1e-14);
  EXPECT_NEAR(line[1], 2.0, 1e-14);
  EXPECT_TRUE(polynomial_fit({}, {}, 3).empty());
  EXPECT_EQ(polynomial_value({}, 2.0), 0.0);
}

TEST(Statistics, LeastSquaresSlopeOfALineAndOfScatterAboutIt) {
  // Residuals +e, -e, -e, +e about y = 1 - 0.3 x are orthogonal to (1, x) for symmetric x: slope -0.3 exactly.
  const std::vector<double> x = {-3.0, -1.0, 1.0, 3.0};
  const std::vector<double> y = {1.9 + 0.01, 1.3 - 0.01, 0.7 - 0.01, 0.1 + 0.01};
  EXPECT_NEAR(least_squares_slope(x, y), -0.3, 1e-14);
  EXPECT_EQ(least_squares_slope({2.0, 2.0}, {1.0, 3.0}), 0.0);  // no spread in x
  EXPECT_EQ(least_squares_slope({}, {}), 0.0);
}

}  // namespace
}  // namespace wallforce
