// The wall-free flow upstream of the wall (control_volume/wall_free_inflow.hpp): the exact integral of the steady
// depth-averaged momentum balance checked against an independent integration of the same balance written as
// an ODE, u' = g (sin(theta) - mu cos(theta)) / (beta u - g cos(theta) q / u^2), by classical Runge-Kutta.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "control_volume/wall_free_inflow.hpp"

namespace wallforce {
namespace {

constexpr double kG = 9.81, kDeg = M_PI / 180.0;

// u at x + distance downstream of (h, u), integrating the balance's ODE in n RK4 steps.
double velocity_downstream(FlowSection s, double theta, double beta, double mu, double distance, int n) {
  const double q = s.u * s.h, g_cos = kG * std::cos(theta), A = kG * (std::sin(theta) - mu * std::cos(theta));
  const auto du = [&](double u) { return A / (beta * u - g_cos * q / (u * u)); };
  double u = s.u;
  const double dx = distance / n;
  for (int i = 0; i < n; ++i) {
    const double k1 = du(u), k2 = du(u + 0.5 * dx * k1), k3 = du(u + 0.5 * dx * k2), k4 = du(u + dx * k3);
    u += dx / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return u;
}

TEST(WallFreeInflow, TheFlowUpstreamReachesTheGivenFlowUnderTheSteadyMomentumBalance) {
  const FlowSection wall{0.0132, 1.50};  // the DEM reference's 32 deg incoming flow (Fr = 4.5)
  for (double mu : {0.35, 0.5036, 0.70}) {
    const double theta = 32.0 * kDeg, beta = 1.066, L = 0.064;
    const FlowSection S1 = wall_free_flow_upstream(wall, theta, kG, beta, mu, L);
    EXPECT_NEAR(S1.u * S1.h, wall.u * wall.h, 1e-15);  // mass
    EXPECT_NEAR(velocity_downstream(S1, theta, beta, mu, L, 2000), wall.u, 1e-10 * wall.u) << mu;
    // Accelerating towards the wall where mu < tan(theta), decelerating where mu > tan(theta).
    if (mu < std::tan(theta)) EXPECT_LT(S1.u, wall.u);
    if (mu > std::tan(theta)) EXPECT_GT(S1.u, wall.u);
  }
  // Without net force along the bed the flow is the same at S1.
  const FlowSection same = wall_free_flow_upstream(wall, 30.0 * kDeg, kG, 1.1, std::tan(30.0 * kDeg), 0.1);
  EXPECT_NEAR(same.u, wall.u, 1e-12);
  // At the reference's 32 deg, mu*(I) = 0.5036 over its S1 distance slows the flow at S1 by 2.8 %.
  const FlowSection ref = wall_free_flow_upstream(wall, 32.0 * kDeg, kG, 1.066, 0.5036, 0.064);
  EXPECT_NEAR(ref.u / wall.u, 0.972, 0.003);
}

TEST(WallFreeInflow, ASubcriticalFlowOrOneCriticalWithinTheZoneIsRefused) {
  // beta Fr^2 < 1: the integral has two roots and the balance a singular point between them.
  EXPECT_THROW(wall_free_flow_upstream({0.02, 0.2}, 30.0 * kDeg, kG, 1.1, 0.4, 0.05), ModelDomainError);
  // Just supercritical and strongly accelerated: upstream the flow would have been critical.
  const double h = 0.02, u = 1.1 * std::sqrt(kG * std::cos(40.0 * kDeg) * h);
  EXPECT_THROW(wall_free_flow_upstream({h, u}, 40.0 * kDeg, kG, 1.0, 0.1, 1.0), ModelDomainError);
  EXPECT_NO_THROW(wall_free_flow_upstream({h, u}, 40.0 * kDeg, kG, 1.0, 0.1, 1e-4));
}

}  // namespace
}  // namespace wallforce
