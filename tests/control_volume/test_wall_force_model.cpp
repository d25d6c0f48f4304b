// Eqs. (12)-(16) assembled, the paper's dense-regime finding, and the model's validity checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calib/rheology_law.hpp"
#include "core/error.hpp"
#include "control_volume/momentum_balance.hpp"
#include "control_volume/wall_force_model.hpp"
#include "tests/support/approach_flow.hpp"

namespace wallforce {
namespace {

constexpr double kDeg = M_PI / 180.0;

using test::flow_at;

TEST(WallForceModel, ContributionsFollowEquations12To16) {
  const ClosureParameters p;
  const ApproachFlow f = flow_at(20.0);
  const WallForcePrediction r = predict_wall_force(f, p);
  const ClosureState& c = r.closure;
  const double rho = f.rho1, g = f.g, h = f.h1, u = f.u1;
  const double V0 = 0.5 * h * ((2 + c.delta_h / std::cos(c.alpha)) * c.L - h * c.delta_h * c.delta_h * std::tan(c.alpha));
  EXPECT_NEAR(r.V0, V0, 1e-15);
  EXPECT_NEAR(r.F_dyn, p.beta * rho * u * u * h * (1 - c.delta_u * std::cos(c.alpha)), 1e-12);
  EXPECT_NEAR(r.F_pressure, 0.5 * p.k * rho * g * h * h * std::cos(f.theta), 1e-12);
  EXPECT_NEAR(r.F_weight_friction, rho * g * V0 * (std::sin(f.theta) - p.mu_zm * std::cos(f.theta)), 1e-12);
  EXPECT_DOUBLE_EQ(r.Fn, r.F_dyn + r.F_pressure + r.F_weight_friction);
  // Eq. (13) with the paper's Ft = 0.
  EXPECT_NEAR(r.Ft, -p.beta * rho * u * u * h * c.delta_u * std::sin(c.alpha) - rho * g * V0 * std::cos(f.theta) + r.R_y,
              1e-12);
  EXPECT_NEAR(r.P_y, -rho * g * V0 * std::cos(f.theta), 1e-12);
  EXPECT_NEAR(r.momentum_y, -p.beta * rho * u * u * h * c.delta_u * std::sin(c.alpha), 1e-12);
  EXPECT_NEAR(r.F0_hydro, 0.5 * rho * g * h * h * std::cos(f.theta), 1e-12);
  EXPECT_NEAR(r.F0_dyn, 0.5 * rho * u * u * h, 1e-12);
  EXPECT_NEAR(r.I, 5 * u * 1e-3 / (std::pow(h, 1.5) * std::sqrt(2 * g * std::cos(f.theta))), 1e-15);  // Eq. 1
  EXPECT_NEAR(r.Fr, u / std::sqrt(g * h * std::cos(f.theta)), 1e-15);
}

TEST(WallForceModel, DenseRegimeForceIsAboutFourTimesHydrostatic) {
  // Faug et al. (2009), Sec. IV B and Fig. 8(b): for 0 < I < 0.3-0.4 the force "scales like the
  // hydrostatic force F0_hydro but it is four times greater". Incoming flows are the steady uniform
  // flows of Eq. (2) (b = 0.5) at h1 = H = 20 d, the paper's H/h1 = 1, over the lower bound of that
  // range, I < 0.3 (theta <= 21 deg). The tolerance, +-0.75 (19 %), is the resolution of a round
  // statement read off a log-scale figure.
  calib::RheologyLaw law;
  law.friction = calib::FrictionLaw::linear_eq2;
  for (double theta_deg = 16.0; theta_deg <= 21.0; theta_deg += 0.5) {
    const double theta = theta_deg * kDeg;
    const double I = *calib::uniform_flow_inertial_number(theta, law);
    ASSERT_LT(I, 0.3);
    const double h = 0.02;
    const double u = I * std::pow(h, 1.5) * std::sqrt(2 * 9.81 * std::cos(theta)) / (5 * 1e-3);
    const WallForcePrediction r = predict_wall_force(flow_at(theta_deg, h, u), ClosureParameters{});
    EXPECT_NEAR(r.Fn / r.F0_hydro, 4.0, 0.75) << "theta = " << theta_deg;
  }
}

TEST(WallForceModel, ImplicitClosureSolvesEqs11And20AndKeepsThePapersFindings) {
  ClosureParameters p;
  p.kind = ClosureKind::implicit_sec3;
  const WallForcePrediction r = predict_wall_force(flow_at(22.0), p);
  const ClosureState& c = r.closure;
  // Eq. 20 in its geometric form (denominator 1 + (h1/H)(delta_h / cos(alpha) - 1), docs/control_volume_model.md)
  // recomputed from the state's own alpha_sl and delta_h (H = h1): the root is a root.
  const double alpha = 0.5 * (c.alpha_sl + c.alpha_zm);
  EXPECT_NEAR(std::tan(c.alpha_zm), std::tan(c.alpha_sl) / (1.0 + (c.delta_h / std::cos(alpha) - 1.0)), 1e-10);
  // Eq. 11 for L.
  EXPECT_NEAR(c.L, 0.02 * c.delta_h / (std::cos(c.alpha) * std::tan(c.alpha_sl)), 1e-12);
  // The paper's findings the final closure rests on (issue 21, item 9: this was Fn < 20 F0): theta - alpha_zm
  // stays near theta_min = 14 deg (Fig. 6b; 11.6 deg here), and in the dense regime Fn ~ 4 F0_hydro
  // (Fig. 8b; 3.67 here), read with the +-0.75 of the paper checks.
  EXPECT_NEAR((22.0 * kDeg - c.alpha_zm) / kDeg, 14.0, 3.0);
  EXPECT_NEAR(r.Fn / r.F0_hydro, 4.0, 0.75);
}

std::string input_error(const ApproachFlow& f) {
  try {
    predict_wall_force(f, ClosureParameters{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(WallForceModel, InvalidInputsGiveTheirDocumentedMessages) {
  ApproachFlow f = flow_at(20.0);
  f.theta = 90 * kDeg;
  EXPECT_NE(input_error(f).find("allowed (0, 90) deg"), std::string::npos) << input_error(f);
  f = flow_at(20.0);
  f.wall_height = 0.0;
  EXPECT_NE(input_error(f).find("allowed H > 0 m"), std::string::npos);
  f = flow_at(20.0);
  f.h1 = -0.01;
  EXPECT_NE(input_error(f).find("allowed h1 > 0 m"), std::string::npos);
  f = flow_at(20.0);
  f.u1 = -0.1;
  EXPECT_NE(input_error(f).find("allowed u1 > 0 m/s"), std::string::npos);
  f = flow_at(20.0);
  f.theta = 14 * kDeg;
  EXPECT_THROW(predict_wall_force(f, ClosureParameters{}), ModelDomainError);
}

TEST(WallForceModel, NeverReturnsNonFiniteValues) {
  // Random inputs across and beyond the domain: each call either throws or returns finite fields.
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> theta(0.5, 89.9), depth(1e-4, 1.0), speed(1e-6, 50.0), ratio(0.05, 5.0),
      friction(0.0, 1.5);
  int answered = 0;
  for (int i = 0; i < 20000; ++i) {
    ApproachFlow f = flow_at(theta(rng), depth(rng), speed(rng));
    f.wall_height = ratio(rng) * f.h1;
    f.mu1 = friction(rng);
    for (ClosureKind kind : {ClosureKind::final_sec4, ClosureKind::implicit_sec3, ClosureKind::influence_zone}) {
      ClosureParameters p;
      p.kind = kind;
      p.influence_length_factor = 2.0;  // the influence-zone closure brings the flow above theta_max to S1
      try {
        const WallForcePrediction r = predict_wall_force(f, p);
        ++answered;
        for (double v : {r.Fn, r.R_y, r.V0, r.closure.L, r.F0_dyn, r.I, r.Fn / r.F0_hydro, r.Fn / r.F0_dyn, r.S1.h, r.S1.u})
          ASSERT_TRUE(std::isfinite(v));
      } catch (const ModelDomainError&) {
      }
    }
  }
  EXPECT_GT(answered, 15000);
}


// Issue 18, item 8: outside its domain the model refuses (ModelDomainError, exit 3) rather than report a
// negative control volume, a wall pulled upstream or an infinite ratio as a result.
std::string domain_error(const ApproachFlow& f) {
  try {
    const WallForcePrediction p = predict_wall_force(f, ClosureParameters{});
    return "no error, Fn = " + std::to_string(p.Fn) + ", V0 = " + std::to_string(p.V0);
  } catch (const ModelDomainError& e) {
    return e.what();
  }
}

// Issue 21, item 1: F_dyn checked against numbers worked by hand from the paper's equations (in Python,
// not from wall_force_model.cpp), at a slope where F_dyn dominates: theta = 30 deg > theta_max, h1 = H =
// 2 cm, u1 = 1.5 m/s (I = 0.64), rho1 = 0.55 x 2450 = 1347.5 kg/m^3, the final closure of Sec. IV with
// theta_min = 14, theta_max = 24 deg, kappa = 0.5 / (pi/2), mu_zm = tan 14 deg, beta = 5/4, k = 1:
//   alpha_sl = pi/2 - (theta_min - pi/2)/(theta_max - pi/2) (pi/2 - theta)        = 20.909091 deg (Eq. 24)
//   alpha_zm = theta - theta_min = 16 deg;  alpha = (alpha_sl + alpha_zm)/2        = 18.454545 deg (Eq. 19)
//   delta_u = 1 - kappa alpha = 0.8974747;  delta_h = 1/(1 - kappa alpha) = 1.1142375  (Eqs. 21, 22)
//   L = H / tan(theta - theta_min) = 0.069748289 m                                    (Sec. IV B)
//   V0 = h1/2 [(2 + delta_h / cos alpha) L - h1 delta_h^2 tan alpha] = 2.1313967e-3 m^2  (Eq. 10)
//   F_dyn = beta rho u1^2 h1 (1 - delta_u cos alpha)     = 11.269314 N/m              (Eq. 14)
//   F_pressure = k rho g h1^2 cos(theta) / 2              =  2.2895936 N/m              (Eq. 15)
//   F_weight-friction = rho g V0 (sin theta - mu_zm cos theta) = 8.0037965 N/m         (Eq. 16)
//   Fn = 21.562704 N/m (Eq. 12), F_dyn = 4.9 F0_hydro.
// Relative tolerance 1e-7: the printed digits; any beta off by 1 % moves Fn by 0.5 %.
TEST(WallForceModel, HandWorkedForceWhereTheMomentumTermDominates) {
  const WallForcePrediction p = predict_wall_force(flow_at(30.0, 0.02, 1.5), ClosureParameters{});
  EXPECT_NEAR(p.closure.alpha * 180.0 / M_PI, 18.454545454545, 1e-9);
  EXPECT_NEAR(p.closure.L, 0.0697482888768, 1e-12);
  EXPECT_NEAR(p.V0 / 2.1313967438e-3, 1.0, 1e-7);
  EXPECT_NEAR(p.F_dyn / 11.2693138008, 1.0, 1e-7);
  EXPECT_NEAR(p.F_pressure / 2.2895936324, 1.0, 1e-7);
  EXPECT_NEAR(p.F_weight_friction / 8.00379645933, 1.0, 1e-7);
  EXPECT_NEAR(p.Fn / 21.5627038925, 1.0, 1e-7);
  EXPECT_NEAR(p.F0_hydro / 2.2895936324, 1.0, 1e-7);
}

TEST(WallForceModel, RefusesWhatNoGranularFlowCanDo) {
  // theta = 80 deg: the final closure gives alpha = 72 deg, the section S2 overhangs V0 (V0 < 0).
  EXPECT_NE(domain_error(flow_at(80.0)).find("no positive area"), std::string::npos) << domain_error(flow_at(80.0));
  // theta = 89.9 deg: g cos(theta) is so small that u1 = 0.3 m/s in h1 = 2 cm is I = 2.8, no dense flow.
  EXPECT_NE(domain_error(flow_at(89.9)).find("describe dense flows, I <= 2.5"), std::string::npos) << domain_error(flow_at(89.9));
  // At 30 deg, h1 = 2 cm: I = 5/sqrt(2) u1 d / (h1 sqrt(g h1 cos theta)) (Eq. 1) = 0.4289 u1 s/m, so u1 = 5.8 m/s
  // is I = 2.488 and answers, u1 = 5.9 m/s is I = 2.531 and is refused.
  EXPECT_NO_THROW(predict_wall_force(flow_at(30.0, 0.02, 5.8), ClosureParameters{}));
  EXPECT_NE(domain_error(flow_at(30.0, 0.02, 5.9)).find("has I = 2.53:"), std::string::npos) << domain_error(flow_at(30.0, 0.02, 5.9));
  // u1 = 1e-300 m/s: F0_dyn = rho u1^2 h1 / 2 underflows to 0 and Fn / F0_dyn would be infinite.
  EXPECT_NE(domain_error(flow_at(20.0, 0.02, 1e-300)).find("non-finite"), std::string::npos);
  // The slopes the model is for still answer, with V0 > 0 and Fn > 0.
  for (double theta = 16.0; theta <= 40.0; theta += 2.0) {
    const WallForcePrediction p = predict_wall_force(flow_at(theta), ClosureParameters{});
    EXPECT_GT(p.V0, 0.0) << theta;
    EXPECT_GT(p.Fn, 0.0) << theta;
  }
}

// The shared domain check of every model's Eq. 12 (issue 18, item 8: the finite-volume path reported
// Fn = -1.56e8 N/m with exit 0): a pushing wall passes, a pulled or non-finite one is refused and named.
TEST(WallForceModel, EveryModelsBalanceMustPushOnTheWall) {
  EXPECT_NO_THROW(require_pushing_wall_force({1.0, 2.0, 3.0, 6.0}, 20.0 * kDeg, "test"));
  EXPECT_NO_THROW(require_pushing_wall_force({0.0, 0.0, 0.0, 0.0}, 20.0 * kDeg, "test"));
  const auto refusal = [](const MomentumBalance& b) -> std::string {
    try {
      require_pushing_wall_force(b, 30.0 * kDeg, "finite-volume solver");
    } catch (const ModelDomainError& e) {
      return e.what();
    }
    return "";
  };
  const std::string pulled = refusal({-9.0, 1.0, 2.0, -6.0});
  EXPECT_NE(pulled.find("at theta = 30 deg the finite-volume solver gives Fn = -6 N/m"), std::string::npos) << pulled;
  EXPECT_NE(pulled.find("pulled upstream"), std::string::npos) << pulled;
  EXPECT_NE(refusal({std::nan(""), 1.0, 2.0, 3.0}).find("not a number"), std::string::npos);
  EXPECT_NE(refusal({1.0, 1.0, 1.0, HUGE_VAL}).find("not a number"), std::string::npos);
}

}  // namespace
}  // namespace wallforce
