// Closure equations of Faug et al. (2009), Sec. III B-D and IV A, one by one.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "control_volume/wall_force_closure.hpp"

namespace wallforce {
namespace {

constexpr double kDeg = M_PI / 180.0;

ClosureParameters paper() { return ClosureParameters{}; }

TEST(Closure, KappaIs032ForRestitutionOneHalf) {
  // Sec. IV A: kappa_e = (1 - e)/(pi/2) = 0.32 with e = 0.5.
  EXPECT_NEAR(kappa_from_restitution(0.5), 0.32, 0.005);
  EXPECT_DOUBLE_EQ(kappa_from_restitution(0.5), 1.0 / M_PI);
  EXPECT_DOUBLE_EQ(paper().kappa, kappa_from_restitution(0.5));
}

TEST(Closure, FreeSurfaceAngleFollowsEquations23And24) {
  const ClosureParameters p = paper();
  const double tmin = 14 * kDeg, tmax = 24 * kDeg;
  for (double theta_deg : {15.0, 18.0, 22.0, 24.0}) {
    const double theta = theta_deg * kDeg;
    EXPECT_NEAR(free_surface_angle(theta, p), tmin / (tmax - tmin) * (theta - tmin), 1e-15) << theta_deg;  // Eq. 23
  }
  for (double theta_deg : {24.5, 28.0, 32.0, 60.0}) {
    const double theta = theta_deg * kDeg;
    const double eq24 = M_PI / 2 - (tmin - M_PI / 2) / (tmax - M_PI / 2) * (M_PI / 2 - theta);
    EXPECT_NEAR(free_surface_angle(theta, p), eq24, 1e-15) << theta_deg;
  }
  EXPECT_NEAR(free_surface_angle(20 * kDeg, p), 8.4 * kDeg, 1e-15);  // 14/10 * (20 - 14) deg
}

TEST(Closure, FreeSurfaceAngleIsContinuousAtThetaMaxAndReachesRightAngleAtThetaC) {
  ClosureParameters p = paper();
  for (double alpha_c_deg : {14.0, 9.0, 20.0}) {
    p.alpha_sl_c = alpha_c_deg * kDeg;
    const double below = free_surface_angle(p.theta_max - 1e-12, p);
    const double above = free_surface_angle(p.theta_max + 1e-12, p);
    EXPECT_NEAR(below, p.alpha_sl_c, 1e-10);
    EXPECT_NEAR(above, p.alpha_sl_c, 1e-10);
  }
  p.theta_c = 60 * kDeg;
  EXPECT_NEAR(free_surface_angle(p.theta_c - 1e-13, p), M_PI / 2, 1e-10);
}

TEST(Closure, FinalClosureOfSectionIV) {
  const ClosureParameters p = paper();
  const double theta = 20 * kDeg, H = 0.02;
  const ClosureState s = solve_closure(theta, 0.02, H, p);
  EXPECT_NEAR(s.alpha_zm, 6 * kDeg, 1e-15);                               // theta - theta_min
  EXPECT_NEAR(s.alpha, 0.5 * (s.alpha_sl + s.alpha_zm), 1e-15);           // Eq. 19
  EXPECT_NEAR(s.alpha, 7.2 * kDeg, 1e-15);
  EXPECT_NEAR(s.delta_u, 1 - p.kappa * s.alpha, 1e-15);                   // Eq. 21
  EXPECT_NEAR(s.delta_u, 0.96, 1e-14);                                    // 1 - 7.2/180
  EXPECT_NEAR(s.delta_h * s.delta_u, 1.0, 1e-15);                         // Eq. 22
  EXPECT_NEAR(s.L, H / std::tan(theta - p.theta_min), 1e-15);             // L = H / tan(theta - theta_min)
}

TEST(Closure, ImplicitEquation20SolvedToItsTolerance) {
  for (Eq20Form form : {Eq20Form::geometric, Eq20Form::as_printed})
    for (double theta_deg : {15.0, 20.0, 26.0, 32.0})
      for (double H_over_h1 : {0.5, 1.0, 2.0}) {
        ClosureParameters p = paper();
        p.kind = ClosureKind::implicit_sec3;
        p.eq20_form = form;
        p.root_tolerance = 1e-13;
        const double h1 = 0.02, H = H_over_h1 * h1, theta = theta_deg * kDeg;
        const ClosureState s = solve_closure(theta, h1, H, p);
        // The root-finder bracket is below 1e-13 rad; tan has slope ~1 there, so the residual is tiny.
        EXPECT_LT(std::abs(std::tan(s.alpha_zm) - eq20_tan_alpha_zm(s.alpha_zm, s.alpha_sl, h1, H, p)), 1e-12);
        EXPECT_LT(std::abs(s.eq20_residual), 1e-12);
        EXPECT_GT(s.alpha_zm, 0.0);
        EXPECT_LT(s.alpha_zm, s.alpha_sl);  // the dead zone lies under the free surface
        if (form == Eq20Form::geometric) {
          // The geometric form makes the dead zone end exactly where Eq. (11) puts S1: H = L tan(alpha_zm).
          EXPECT_NEAR(s.L * std::tan(s.alpha_zm), H, 1e-11 * H);
        }
      }
}

TEST(Closure, ImplicitRootNotBracketedIsReported) {
  // For finite parameters Eq. (20) always changes sign on (0, alpha_zm_cap): its residual is
  // -tan(alpha_sl)/(...) < 0 at 0 and positive at the cap, where tan(alpha_zm) -> infinity or
  // delta_h -> infinity (docs/control_volume_model.md). Only a non-finite parameter, which the scene
  // schema refuses but a library caller could pass, leaves the solver without a bracket.
  ClosureParameters p = paper();
  p.kind = ClosureKind::implicit_sec3;
  p.beta = 1.25;
  p.kappa = std::nan("");
  try {
    solve_closure(20 * kDeg, 0.02, 0.02, p);
    FAIL() << "expected ModelDomainError";
  } catch (const ModelDomainError& e) {
    EXPECT_NE(std::string(e.what()).find("Eq. (20) root not bracketed"), std::string::npos) << e.what();
  }
}

TEST(Closure, DomainErrorsCarryTheirDocumentedMessages) {
  ClosureParameters p = paper();
  const auto message = [](auto&& call) {
    try {
      call();
    } catch (const ModelDomainError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { solve_closure(14 * kDeg, 0.02, 0.02, p); }).find("at or below theta_min"), std::string::npos);
  EXPECT_NE(message([&] { solve_closure(10 * kDeg, 0.02, 0.02, p); }).find("dead zone grows without bound"),
            std::string::npos);
  p.kappa = 0.99;  // delta_u = 1 - kappa alpha <= 0 needs alpha >= 1/kappa ~ 58 deg
  EXPECT_NE(message([&] { solve_closure(80 * kDeg, 0.02, 0.02, p); }).find("delta_u = 1 - kappa alpha"),
            std::string::npos);
}

}  // namespace
}  // namespace wallforce
