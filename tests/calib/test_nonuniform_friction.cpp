// Eq. (5) of Faug et al. 2009: mu* from a gradually accelerating flow. Reference: a flow made by
// integrating Eq. (4) itself (RK4, dx = 1e-5 m, far finer than the window) with a known mu*(I); Eq. (5)
// must return that mu*(I(x0)), with a centred-difference error falling as the window squared.
#include <gtest/gtest.h>

#include <cmath>

#include "calib/nonuniform_friction.hpp"
#include "calib/rheology_calibration.hpp"
#include "calib/rheology_law.hpp"

namespace wallforce::calib {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct AcceleratingFlow {
  ChannelProfile profile;
  RheologyLaw law;  // the paper's Eq. 3
  InertialNumberDefinition definition;
  double theta = 28 * kDeg, d = 1e-3, beta = 1.0, k = 1.0, g = 9.81;
};

AcceleratingFlow make_flow() {
  AcceleratingFlow f;
  const double q = 0.02 * 1.0;  // h = 2 cm, u = 1 m/s at x = 0: beta Fr^2 = 5.8 > k (supercritical)
  const double g_cos = f.g * std::cos(f.theta);
  // Eq. (4) with h u = q: dh/dx = (tan theta - mu*) g h cos / (k g h cos - beta u^2).
  const auto slope = [&](double h) {
    const double u = q / h;
    const double mu = friction_mu(inertial_number(u, h, f.d, g_cos, f.definition), f.law);
    return (std::tan(f.theta) - mu) * g_cos * h / (f.k * g_cos * h - f.beta * u * u);
  };
  double h = 0.02;
  const double dx = 1e-5;
  for (int i = 0; i <= 100000; ++i) {  // 1 m
    f.profile.x.push_back(i * dx);
    f.profile.h.push_back(h);
    f.profile.u.push_back(q / h);
    const double k1 = slope(h), k2 = slope(h + 0.5 * dx * k1), k3 = slope(h + 0.5 * dx * k2), k4 = slope(h + dx * k3);
    h += dx / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return f;
}

TEST(Eq5, RecoversTheFrictionLawOfAnAcceleratingFlow) {
  const AcceleratingFlow f = make_flow();
  ASSERT_LT(f.profile.h.back(), 0.99 * f.profile.h.front());  // it does accelerate (h falls)
  Eq5Parameters p;
  p.beta = f.beta;
  p.k = f.k;
  double error[2];
  const double windows[2] = {0.2, 0.1};  // the paper's 200 d, and half of it
  for (int w = 0; w < 2; ++w) {
    p.window = windows[w];
    const NonuniformPoint point = nonuniform_point(f.profile, 0.5, f.theta, f.d, f.definition, p);
    const double exact = friction_mu(point.I, f.law);
    EXPECT_LT(point.mu_star, std::tan(f.theta));  // basal friction below tan(theta) (Sec. III D)
    error[w] = std::abs(point.mu_star - exact);
  }
  EXPECT_LT(error[0], 2e-3) << error[0];
  EXPECT_NEAR(error[0] / error[1], 4.0, 1.0);  // centred differences: second order in the window
}

TEST(Eq5, PrintedDifferencesPutAnAcceleratingFlowAboveTanTheta) {
  const AcceleratingFlow f = make_flow();
  Eq5Parameters p;
  p.differences = Eq5Differences::as_printed;
  const NonuniformPoint point = nonuniform_point(f.profile, 0.5, f.theta, f.d, f.definition, p);
  EXPECT_GT(point.mu_star, std::tan(f.theta));  // the sign finding documented in nonuniform_friction.hpp
  p.window = 2.0;
  EXPECT_THROW(nonuniform_point(f.profile, 0.5, f.theta, f.d, f.definition, p), std::exception);
}

TEST(Eq5, NonuniformPointsEnterTheCalibrationWithTheirOwnErrors) {
  std::vector<ChutePointInput> runs;
  const RheologyLaw law;
  for (double theta : {18.0, 20.0, 22.0}) {  // uniform points
    ChutePointInput r;
    r.theta_deg = theta;
    r.steady_reached = true;
    r.I = *uniform_flow_inertial_number(theta * kDeg, law);
    r.I_se = 0.002;
    r.phi = volume_fraction_phi(r.I, law);
    r.phi_se = 0.002;
    runs.push_back(r);
  }
  for (double I : {0.4, 0.6}) {  // accelerating flows at 28 deg, mu* from Eq. 5
    ChutePointInput r;
    r.theta_deg = 28.0;
    r.nonuniform = true;
    r.I = I;
    r.I_se = 0.005;
    r.mu_star = friction_mu(I, law);
    r.mu_star_se = 0.004;
    r.phi = volume_fraction_phi(I, law);
    r.phi_se = 0.002;
    runs.push_back(r);
  }
  const RheologyCalibration c = calibrate_rheology(runs);
  ASSERT_EQ(c.points.mu.size(), 5u);
  EXPECT_EQ(c.kind[3], "eq5");
  EXPECT_DOUBLE_EQ(c.points.mu[4], friction_mu(0.6, law));  // not tan(28 deg)
  EXPECT_DOUBLE_EQ(c.points.mu_se[4], 0.004);
  EXPECT_TRUE(c.rejected.empty());
}

}  // namespace
}  // namespace wallforce::calib
