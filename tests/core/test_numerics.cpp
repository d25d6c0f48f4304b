// GSL behind the root finder and the interpolation tables.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/interpolation_1d.hpp"
#include "core/root_bracketed.hpp"

namespace wallforce {
namespace {

TEST(RootBracketed, FindsRootsToTolerance) {
  const auto r = find_root_bracketed([](double x) { return std::cos(x) - x; }, 0.0, 1.0, 1e-14);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->x, 0.7390851332151607, 1e-13);  // the Dottie number
  EXPECT_FALSE(find_root_bracketed([](double x) { return x * x + 1.0; }, -1.0, 1.0));
  EXPECT_FALSE(find_root_bracketed([](double) { return std::nan(""); }, -1.0, 1.0));
}

TEST(Interpolation1D, LinearIsExactOnLinesAndSteffenKeepsMonotoneDataMonotone) {
  const Interpolation1D line({0.0, 1.0, 3.0}, {1.0, 3.0, 7.0}, InterpolationKind::linear);
  EXPECT_DOUBLE_EQ(line(2.0), 5.0);
  EXPECT_DOUBLE_EQ(line(-1.0), 1.0);  // end value outside
  // A step-like monotone table: a plain cubic spline overshoots, Steffen's may not.
  const Interpolation1D steffen({0, 1, 2, 3, 4, 5}, {0, 0, 0, 1, 1, 1}, InterpolationKind::steffen_monotone);
  double previous = -1.0;
  for (double x = 0.0; x <= 5.0; x += 0.01) {
    const double y = steffen(x);
    EXPECT_GE(y, previous - 1e-15);
    EXPECT_GE(y, 0.0);
    EXPECT_LE(y, 1.0);
    previous = y;
  }
  EXPECT_THROW(Interpolation1D({0, 0, 1}, {1, 2, 3}, InterpolationKind::linear), InputError);
  EXPECT_THROW(Interpolation1D({0, 1}, {1, 2}, InterpolationKind::steffen_monotone), InputError);
}

}  // namespace
}  // namespace wallforce
