// The closure fits recover known constants from synthetic DEM wall sweeps within their reported
// uncertainty. Over 400 noisy sweeps drawn from constants that are not the paper's, the true value lies
// within one reported standard error at about the Gaussian 68.3 % and within two at about 95.4 %. The
// reported errors are Birge-scaled (never below the statistical ones), so the rates may sit a little
// above the Gaussian ones; the bands are three binomial standard errors wide, widened upwards by 8 % at one
// SE (not at two). The noise is portable (tests/support/portable_normal.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "calib/closure_fits.hpp"
#include "core/error.hpp"
#include "tests/support/synthetic_wall_sweep.hpp"

namespace wallforce::calib {
namespace {

using test::kDegree;

struct Rates {
  int one = 0, two = 0, trials = 0;
  void add(double estimate, double se, double truth) {
    const double z = std::abs(estimate - truth) / se;
    one += z <= 1.0;
    two += z <= 2.0;
    ++trials;
  }
};

void expect_coverage(const Rates& r, const char* what, double rate_one = 0.6827, double rate_two = 0.9545) {
  const auto band = [&](double rate) { return 3.0 * std::sqrt(rate * (1.0 - rate) / r.trials); };
  const double one = static_cast<double>(r.one) / r.trials, two = static_cast<double>(r.two) / r.trials;
  std::cout << "  coverage of " << what << ": " << one << " within 1 se, " << two << " within 2 se\n";
  EXPECT_GT(one, rate_one - band(rate_one)) << what;
  EXPECT_LT(one, rate_one + band(rate_one) + 0.08) << what;
  EXPECT_GT(two, rate_two - band(rate_two)) << what;
  // And not too many within 2 SE (issue 21, item 4: SEs 38 % too large passed): a Birge factor of up to
  // 1.08 raises the Gaussian 95.45 % to 96.9 %, inside this bound; SEs 38 % too large give 99.4 %, outside.
  EXPECT_LT(two, rate_two + band(rate_two)) << what;
}

struct AllRates {
  Rates alpha_sl_c, theta_c, dead_zone, kappa, mu_zm, angle_from_L;
};

AllRates coverage(bool give_errors) {
  const DeadZoneClosure truth = test::synthetic_truth();
  test::SyntheticNoise noise;
  noise.give_errors = give_errors;
  AllRates r;
  for (unsigned seed = 0; seed < 400; ++seed) {
    const ClosureCalibration c = calibrate_closure(test::synthetic_wall_sweep(truth, noise, seed), ClosureFitSettings{});
    EXPECT_TRUE(c.closure.theta_c_determined);
    r.alpha_sl_c.add(c.closure.alpha_sl_c, c.closure.alpha_sl_c_se, truth.alpha_sl_c);
    r.theta_c.add(c.closure.theta_c, c.closure.theta_c_se, truth.theta_c);
    r.dead_zone.add(c.closure.dead_zone_angle, c.closure.dead_zone_angle_se, truth.dead_zone_angle);
    r.kappa.add(c.closure.kappa, c.closure.kappa_se, truth.kappa);
    r.mu_zm.add(c.closure.mu_zm, c.closure.mu_zm_se, truth.mu_zm);
    r.angle_from_L.add(c.influence.angle_from_L.value, c.influence.angle_from_L.se, truth.dead_zone_angle);
  }
  return r;
}

TEST(ClosureFits, CoverageWithGivenErrors) {
  const AllRates r = coverage(true);
  expect_coverage(r.alpha_sl_c, "alpha_sl_c");
  expect_coverage(r.theta_c, "theta_c (delta method)");
  expect_coverage(r.dead_zone, "theta - alpha_zm");
  expect_coverage(r.kappa, "kappa");
  expect_coverage(r.mu_zm, "mu_zm");
  expect_coverage(r.angle_from_L, "dead-zone angle from L/H");
}

TEST(ClosureFits, CoverageWithErrorsFromTheScatter) {
  // No <field>_ci: the covariances come from the residuals (Student-t rates for 15-16 dof: 0.667, 0.938).
  const AllRates r = coverage(false);
  expect_coverage(r.alpha_sl_c, "alpha_sl_c", 0.667, 0.938);
  expect_coverage(r.theta_c, "theta_c (delta method)", 0.667, 0.938);
  expect_coverage(r.dead_zone, "theta - alpha_zm", 0.667, 0.938);
  expect_coverage(r.kappa, "kappa", 0.667, 0.938);
  expect_coverage(r.mu_zm, "mu_zm", 0.667, 0.938);
}

TEST(ClosureFits, ExactDataGiveTheConstantsAndThePaperLawChecks) {
  const DeadZoneClosure truth = test::synthetic_truth();
  test::SyntheticNoise none;
  none.alpha_sl = none.alpha_zm = 0.0;
  none.h2_relative = none.L_relative = none.mu_zm = none.Fn_relative = 0.0;
  none.give_errors = false;
  const ClosureCalibration c = calibrate_closure(test::synthetic_wall_sweep(truth, none, 1), ClosureFitSettings{});
  EXPECT_NEAR(c.closure.alpha_sl_c, truth.alpha_sl_c, 1e-9);
  EXPECT_NEAR(c.closure.theta_c, truth.theta_c, 1e-8);
  EXPECT_NEAR(c.closure.dead_zone_angle, truth.dead_zone_angle, 1e-10);
  EXPECT_NEAR(c.closure.kappa, truth.kappa, 1e-10);
  EXPECT_NEAR(c.closure.mu_zm, truth.mu_zm, 1e-12);
  EXPECT_EQ(c.free_surface.dense_points, 9u);  // 16..24 deg, theta_max included (Eq. 17)
  EXPECT_EQ(c.free_surface.dilute_points, 8u);
  // The free lines of each regime meet the paper's identification (Sec. IV A) for these constants.
  EXPECT_NEAR(c.free_surface.dense_zero.value, 14 * kDegree, 1e-9);
  EXPECT_NEAR(c.free_surface.dense_at_theta_max.value, truth.alpha_sl_c, 1e-9);
  EXPECT_NEAR(c.free_surface.dilute_at_theta_max.value, truth.alpha_sl_c, 1e-9);
  EXPECT_NEAR(c.free_surface.dilute_theta_c.value, truth.theta_c, 1e-8);
  EXPECT_NEAR(c.dead_zone.line_slope.value, 1.0, 1e-9);
  EXPECT_NEAR(c.influence.angle_from_L.value, truth.dead_zone_angle, 1e-9);
  EXPECT_LT(c.influence.rms_relative_closure, 1e-12);
  EXPECT_GT(c.influence.rms_relative_paper, 0.05);  // theta_min = 14 deg is not this material's angle
  EXPECT_NEAR(c.kappa.kappa_e, 1.0 / M_PI, 1e-15);
  ASSERT_TRUE(c.kappa_measured_alpha.has_value());  // the sweep's alpha_deg column
  EXPECT_NEAR(c.kappa_measured_alpha->kappa.value, truth.kappa, 1e-10);
  EXPECT_NEAR(c.closure.theta_valid_min, 16 * kDegree, 1e-12);
  EXPECT_NEAR(c.closure.theta_valid_max, 32 * kDegree, 1e-12);
}

TEST(ClosureFits, UnsteadyRowsAreRejectedAndTheRangeShrinks) {
  const ClosureCalibration c = calibrate_closure(
      test::synthetic_wall_sweep(test::synthetic_truth(), {}, 3, {0, 16}), ClosureFitSettings{});
  ASSERT_EQ(c.rejected.size(), 2u);
  EXPECT_NE(c.rejected[0].reason.find("no steady state"), std::string::npos);
  EXPECT_EQ(c.rows.size(), 15u);
  EXPECT_NEAR(c.closure.theta_valid_min, 17 * kDegree, 1e-12);
  EXPECT_NEAR(c.closure.theta_valid_max, 31 * kDegree, 1e-12);
}

TEST(ClosureFits, WithoutDiluteSlopesThetaCIsNotDetermined) {
  WallSweep s = test::synthetic_wall_sweep(test::synthetic_truth(), {}, 4);
  for (std::size_t i = 0; i < s.size(); ++i) s.steady_reached[i] = s.theta[i] <= 24 * kDegree + 1e-12;
  const ClosureCalibration c = calibrate_closure(s, ClosureFitSettings{});
  EXPECT_FALSE(c.closure.theta_c_determined);
  EXPECT_EQ(c.closure.theta_c, M_PI / 2);
  EXPECT_EQ(c.closure.theta_c_se, 0.0);
  EXPECT_FALSE(c.free_surface.dilute_line.has_value());
  EXPECT_NEAR(c.closure.alpha_sl_c, test::synthetic_truth().alpha_sl_c, 5 * c.closure.alpha_sl_c_se);
}

TEST(ClosureFits, TooFewPointsAndBadSettingsAreRefused) {
  WallSweep s = test::synthetic_wall_sweep(test::synthetic_truth(), {}, 5);
  for (std::size_t i = 0; i < s.size(); ++i) s.steady_reached[i] = s.theta[i] > 24 * kDegree;
  try {
    calibrate_closure(s, ClosureFitSettings{});
    ADD_FAILURE() << "no dense point accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no steady point at or below theta_max"), std::string::npos) << e.what();
  }
  ClosureFitSettings bad;
  bad.theta_max = bad.theta_min;
  EXPECT_THROW(calibrate_closure(test::synthetic_wall_sweep(test::synthetic_truth(), {}, 6), bad), InputError);
  std::fill(s.steady_reached.begin(), s.steady_reached.end(), false);
  EXPECT_THROW(calibrate_closure(s, ClosureFitSettings{}), InputError);
}

}  // namespace
}  // namespace wallforce::calib

namespace wallforce::calib {
namespace {

// beta(I) = 1 + (beta_0 - 1)/(1 + I/I_beta): exact points give the constants back; too few are refused.
TEST(MomentumFluxFactorFit, RecoversTheLawOfExactPoints) {
  std::vector<double> I, beta;
  for (double x : {0.1, 0.2, 0.35, 0.5, 0.7, 1.1, 1.7, 2.3}) {
    I.push_back(x);
    beta.push_back(momentum_flux_factor_law(x, 1.35, 0.4));
  }
  const MomentumFluxFactorFit fit = fit_momentum_flux_factor(I, beta);
  EXPECT_NEAR(fit.beta_0.value, 1.35, 1e-7);
  EXPECT_NEAR(fit.I_beta.value, 0.4, 1e-7);
  EXPECT_EQ(fit.points, 8u);
  EXPECT_THROW(fit_momentum_flux_factor({0.1, 0.2}, {1.3, 1.2}), InputError);
}

}  // namespace
}  // namespace wallforce::calib
