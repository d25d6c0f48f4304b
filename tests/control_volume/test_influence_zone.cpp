// The influence-zone closure (issue 16): Eq. (16) scaled by Pi (one per regime) with friction on the jet's share of
// R_y (Eq. 13), and the fit of Pi to measured budgets.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "control_volume/influence_zone_fit.hpp"
#include "control_volume/wall_force_model.hpp"
#include "control_volume/wall_free_inflow.hpp"
#include "tests/support/approach_flow.hpp"

namespace wallforce {
namespace {


ApproachFlow flow_at(double theta_deg, double h1 = 0.012, double u1 = 0.4) { return test::flow_at(theta_deg, h1, u1, 0.52); }

ClosureParameters influence_closure(double Pi_dense, double Pi_dilute) {
  ClosureParameters p;
  p.kind = ClosureKind::influence_zone;
  p.influence_factor = Pi_dense;
  p.influence_factor_dilute = Pi_dilute;
  return p;
}

TEST(InfluenceZoneClosure, IsTheFinalClosureWithEq16ScaledAndFrictionOnTheJet) {
  ClosureParameters final_closure;
  const ClosureParameters p = influence_closure(1.7, 0.9);
  for (double theta : {17.0, 21.0, 24.0, 27.0, 31.0}) {
    const ApproachFlow f = flow_at(theta);
    const WallForcePrediction a = predict_wall_force(f, final_closure), b = predict_wall_force(f, p);
    const double Pi = theta <= 24.0 ? 1.7 : 0.9;  // the dense regime up to theta_max = 24 deg, included
    EXPECT_EQ(influence_zone_factor(f.theta, p), Pi);
    EXPECT_EQ(b.closure.L, a.closure.L);  // the final closure's geometry
    EXPECT_EQ(b.V0, a.V0);
    EXPECT_EQ(b.F_dyn, a.F_dyn);          // Eqs. (14), (15) unchanged: S1 in undisturbed flow has h1
    EXPECT_EQ(b.F_pressure, a.F_pressure);
    const double jet = p.beta * f.rho1 * f.u1 * f.u1 * f.h1 * a.closure.delta_u * std::sin(a.closure.alpha);
    EXPECT_NEAR(b.F_weight_friction, Pi * a.F_weight_friction - p.mu_zm * jet, 1e-12) << theta;
    EXPECT_DOUBLE_EQ(b.Fn, b.F_dyn + b.F_pressure + b.F_weight_friction);
  }
  EXPECT_EQ(influence_zone_factor(0.3, final_closure), 1.0);  // the paper's closures: Eq. (16) as printed
  EXPECT_EQ(influence_zone_factor(0.5, final_closure), 1.0);
}

TEST(InfluenceZoneClosure, MeasuredBetaOfIReplacesBagnoldsInEqs13And14) {
  ClosureParameters p = influence_closure(1.0, 1.0);
  p.beta_law_0 = 1.4;
  p.beta_law_I = 0.3;
  ClosureParameters same = p;
  same.kind = ClosureKind::final_sec4;  // the paper's closures keep beta (5/4) whatever the law
  const ApproachFlow f = flow_at(28.0, 0.009, 0.8);
  const WallForcePrediction a = predict_wall_force(f, same), b = predict_wall_force(f, p);
  const double beta = 1.0 + 0.4 / (1.0 + b.I / 0.3);
  EXPECT_DOUBLE_EQ(momentum_flux_factor(b.I, p), beta);
  EXPECT_EQ(momentum_flux_factor(b.I, same), 1.25);
  EXPECT_NEAR(b.F_dyn, a.F_dyn * beta / 1.25, 1e-12);
  EXPECT_NEAR(b.momentum_y, a.momentum_y * beta / 1.25, 1e-12);
}

TEST(InfluenceZoneClosure, AboveThetaMaxS1TakesTheWallFreeFlowUpstreamOfTheWall) {
  ClosureParameters without = influence_closure(1.7, 0.9);
  ClosureParameters with = without;
  with.influence_length_factor = 2.0;
  ApproachFlow f = flow_at(30.0, 0.014, 1.3);
  f.mu1 = 0.45;  // below tan(30 deg): the flow accelerates towards the wall
  const WallForcePrediction a = predict_wall_force(f, without), b = predict_wall_force(f, with);
  const double beta = momentum_flux_factor(a.I, with), cos_theta = std::cos(f.theta);
  const FlowSection S1 = wall_free_flow_upstream({f.h1, f.u1}, f.theta, f.g, beta, f.mu1, 2.0 * a.closure.L);
  ASSERT_LT(S1.u, f.u1);
  const double q = f.u1 * f.h1, u2 = a.closure.delta_u * f.u1;
  EXPECT_NEAR(b.F_dyn, beta * f.rho1 * q * (S1.u - u2 * std::cos(a.closure.alpha)), 1e-12);  // Eq. (14) at S1
  EXPECT_NEAR(b.F_pressure, 0.5 * with.k * f.rho1 * f.g * S1.h * S1.h * cos_theta, 1e-12);  // Eq. (15) at S1
  EXPECT_EQ(b.F_weight_friction, a.F_weight_friction);  // the zone and the jet are the wall's
  EXPECT_LT(b.Fn, a.Fn);
  EXPECT_EQ(b.S1.u, S1.u);  // reported
  EXPECT_EQ(a.S1.u, f.u1);
  // At or below theta_max the incoming flow is uniform: S1 takes it as given.
  ApproachFlow dense = flow_at(22.0);
  dense.mu1 = 0.1;
  EXPECT_EQ(predict_wall_force(dense, with).Fn, predict_wall_force(dense, without).Fn);
  // Without the rheology's mu*(I) the accelerating regime cannot be brought to S1.
  f.mu1 = NAN;
  EXPECT_THROW(predict_wall_force(f, with), InputError);
}

TEST(InfluenceZoneFit, RecoversTheFactorsOfBudgetsMadeWithThem) {
  const ClosureParameters truth = influence_closure(1.6, 0.9);
  std::vector<InfluenceZoneSlope> slopes;
  for (double theta : {16.0, 18.0, 20.0, 22.0, 24.0, 26.0, 28.0}) {
    InfluenceZoneSlope s;
    s.flow = flow_at(theta, 0.012, 0.05 + 0.04 * (theta - 16.0));
    const WallForcePrediction p = predict_wall_force(s.flow, truth);
    s.F_weight_friction = p.F_weight_friction;
    s.Fn = p.Fn;
    s.S1_distance = (theta <= 24.0 ? 3.0 : theta == 26.0 ? 2.4 : 2.6) * p.closure.L;
    slopes.push_back(s);
  }
  const InfluenceZoneFit fit = fit_influence_zone(slopes, ClosureParameters{});
  EXPECT_NEAR(fit.factor, 1.6, 1e-8);
  // A closure that already carries a length (a refit) needs no mu*(I) of the DEM's flows: the fit reads F_wf only.
  ClosureParameters refit;
  refit.influence_length_factor = 2.0;
  EXPECT_EQ(fit_influence_zone(slopes, refit).dilute, fit.dilute);
  EXPECT_NEAR(fit.dilute, 0.9, 1e-8);
  EXPECT_NEAR(fit.Pi_measured[2], 1.6, 1e-10);
  EXPECT_NEAR(fit.Pi_measured[6], 0.9, 1e-10);
  // S1's distance over L: the mean above theta_max, where the closure uses it.
  EXPECT_NEAR(fit.length_measured[0], 3.0, 1e-12);
  EXPECT_NEAR(fit.length_factor, 2.5, 1e-12);
  EXPECT_NEAR(fit.length_factor_se, 0.1, 1e-12);  // sample sd 0.1 sqrt(2) over sqrt(2)
  // The dense slopes alone: one constant for both regimes, with its variance on both.
  const std::vector<InfluenceZoneSlope> dense(slopes.begin(), slopes.begin() + 5);
  const InfluenceZoneFit one = fit_influence_zone(dense, ClosureParameters{});
  EXPECT_NEAR(one.factor, 1.6, 1e-8);
  EXPECT_EQ(one.dilute, one.factor);
  EXPECT_EQ(one.covariance[1], one.covariance[0]);
  EXPECT_NEAR(one.length_factor, 3.0, 1e-12);  // and the one regime's length
  // A different truth gives a different answer: the fit reads the budgets.
  slopes[0].F_weight_friction *= 1.5;
  EXPECT_GT(std::abs(fit_influence_zone(slopes, ClosureParameters{}).factor - 1.6), 1e-3);
  EXPECT_THROW(fit_influence_zone({slopes[0]}, ClosureParameters{}), InputError);
  slopes[3].S1_distance = NAN;  // a budget without its S1
  EXPECT_THROW(fit_influence_zone(slopes, ClosureParameters{}), InputError);
}

}  // namespace
}  // namespace wallforce
