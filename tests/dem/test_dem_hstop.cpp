// h_stop scene: the bisection on a synthetic monotone predicate, and the arrest/flow verdict of real chute
// trials on either side of the friction range (a thin layer stops at 12 deg, flows at 30 deg).
#include <cmath>

#include <gtest/gtest.h>

#include "dem/hstop_scene.hpp"

using namespace wallforce::dem;

TEST(HstopBisection, BracketsAMonotoneThreshold) {
  int calls = 0;
  const HstopResult r = hstop_bisect(1.0, 17.0, 6, [&](double h) {
    ++calls;
    return HstopTrial{h, h < 7.3, 0.0};
  });
  EXPECT_TRUE(r.bracketed);
  EXPECT_EQ(calls, 8);
  EXPECT_LE(r.bracket_low_over_d, 7.3);
  EXPECT_GE(r.bracket_high_over_d, 7.3);
  EXPECT_NEAR(r.bracket_high_over_d - r.bracket_low_over_d, 16.0 / 64.0, 1e-12);
  EXPECT_NEAR(r.hstop_over_d, 7.3, 16.0 / 128.0);
  // Not bracketed: everything flows.
  const HstopResult none = hstop_bisect(1.0, 17.0, 6, [](double h) { return HstopTrial{h, false, 0.0}; });
  EXPECT_FALSE(none.bracketed);
  EXPECT_EQ(none.trials.size(), 2u);
  EXPECT_THROW(hstop_bisect(5.0, 2.0, 3, [](double h) { return HstopTrial{h, false, 0.0}; }), std::invalid_argument);
}

TEST(HstopTrialVerdict, ThinLayerStopsOnGentleSlopeFlowsOnSteepOne) {
  ChuteConfig c;
  c.length_over_d = 20.0;
  c.sample_interval = 0.01;
  c.steady_window = 0.1;
  c.max_transient = 1.0;
  c.slope_deg = 12.0;
  const HstopTrial gentle = hstop_trial(c, 4.0);
  EXPECT_TRUE(gentle.arrested);
  EXPECT_LT(gentle.end_time, 1.0);
  c.slope_deg = 30.0;
  EXPECT_FALSE(hstop_trial(c, 4.0).arrested);
}
