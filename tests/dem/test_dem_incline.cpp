// Coulomb friction of the tangential law on an incline (a plane wall under tilted gravity):
//  - rotation locked (infinite inertia): sticks below the friction angle atan(mu), slides above it with
//    a = g (sin theta - mu cos theta);
//  - free sphere (I = 0.4 m R^2): rolls without slip with a = (5/7) g sin theta while tan theta < (7/2) mu,
//    slides above with a = g (sin theta - mu cos theta).
#include <cmath>

#include <gtest/gtest.h>

#include "dem/dem_engine.hpp"

using namespace wallforce::dem;

namespace {
constexpr double g0 = 9.81, r = 5e-4, m = 1.28282e-6;

struct InclineRun {
  double displacement = 0.0;  // m along the slope
  double late_displacement = 0.0;  // m along the slope over the second half
  double acceleration = 0.0;  // m/s^2, from the velocity change over the second half of the run
};

InclineRun run_incline(double theta_deg, bool rotation_locked, double duration) {
  DemSetup setup;
  setup.law = make_contact_law(ContactTargets{});
  const double th = theta_deg * M_PI / 180.0;
  setup.gravity = Eigen::Vector2d(g0 * std::sin(th), -g0 * std::cos(th));
  setup.length_x = 1.0;
  setup.skin = 1e-4;
  setup.time_step = 1e-6;
  DemState s;
  const double z_eq = r - m * g0 * std::cos(th) / setup.law.kn;
  s.grains.add(0.1, z_eq, r, m, 0.4 * m * r * r, false);
  if (rotation_locked) s.grains.inv_inertia[0] = 0.0;
  s.walls.push_back(PlaneWall{});
  DemEngine engine(setup, s);
  const auto half = static_cast<std::uint64_t>(0.5 * duration / setup.time_step);
  engine.advance(half);
  const double v1 = engine.state().grains.vx[0];
  const double x1 = engine.state().grains.x[0];
  engine.advance(half);
  InclineRun out;
  out.displacement = engine.state().grains.x[0] - 0.1;
  out.late_displacement = engine.state().grains.x[0] - x1;
  out.acceleration = (engine.state().grains.vx[0] - v1) / (static_cast<double>(half) * setup.time_step);
  return out;
}
}  // namespace

TEST(CoulombIncline, LockedGrainSticksBelowFrictionAngle) {
  // atan(0.5) = 26.57 deg. The undamped tangential spring keeps oscillating; the first overshoot may slip a
  // little (the spring peaks at twice the load), after which the grain stays within the oscillation of a
  // spring capped at mu N_e: no drift over the second half beyond 2 mu m g cos(theta) / kt, while a slide
  // would cover millimetres. Without slip at all (theta < 14 deg) the bound is 2 m g sin(theta) / kt.
  for (double theta : {10.0, 20.0, 25.0, 26.0}) {
    const double th = theta * M_PI / 180.0;
    const InclineRun run = run_incline(theta, true, 0.05);
    EXPECT_LE(std::abs(run.late_displacement), 2.0 * 0.5 * m * g0 * std::cos(th) / 5e3) << theta;
    if (std::tan(th) < 0.25) {
      EXPECT_LE(std::abs(run.displacement), 1.01 * 2.0 * m * g0 * std::sin(th) / 5e3);
    }
  }
}

TEST(CoulombIncline, LockedGrainSlidesAboveFrictionAngleWithAnalyticAcceleration) {
  for (double theta : {28.0, 35.0, 50.0}) {
    const double th = theta * M_PI / 180.0;
    const double a = g0 * (std::sin(th) - 0.5 * std::cos(th));
    const InclineRun run = run_incline(theta, true, 0.05);
    EXPECT_NEAR(run.acceleration, a, 5e-3 * a) << theta;
  }
}

TEST(CoulombIncline, SphereRollsWithFiveSeventhsBelowRollingLimit) {
  for (double theta : {10.0, 30.0, 55.0}) {
    const double a = 5.0 / 7.0 * g0 * std::sin(theta * M_PI / 180.0);
    const InclineRun run = run_incline(theta, false, 0.05);
    EXPECT_NEAR(run.acceleration, a, 5e-3 * a) << theta;
  }
}

TEST(CoulombIncline, SphereSlidesAboveRollingLimit) {
  // tan(theta) > 3.5 mu = 1.75, theta > 60.3 deg.
  for (double theta : {65.0, 75.0}) {
    const double th = theta * M_PI / 180.0;
    const double a = g0 * (std::sin(th) - 0.5 * std::cos(th));
    const InclineRun run = run_incline(theta, false, 0.05);
    EXPECT_NEAR(run.acceleration, a, 5e-3 * a) << theta;
  }
}
