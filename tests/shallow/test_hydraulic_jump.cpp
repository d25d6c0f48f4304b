// Standing jumps and the brink control of the steady path (shallow/hydraulic_jump.hpp,
// shallow/steady_profile_jump.hpp):
//  - conjugate depths against the closed-form Belanger relation h2/h1 = (sqrt(1 + 8 F^2) - 1)/2,
//    F^2 = beta u1^2 / (k g' h1), which mass and momentum conservation across a jump of zero length give
//    for constant beta (Gray, Tai & Noelle, J. Fluid Mech. 491, 161, 2003; Faug et al., Phys. Fluids 27,
//    073304, 2015, Eq. 4 without its length corrections);
//  - the brink-controlled branch leaves the critical depth like a square root;
//  - the default scene (20 deg, Eq. 2 with b = 0.5, h1 = H = 2 cm, examples/paper_default.toml): the
//    incoming flow is supercritical (beta Fr^2 = 2.1), the dead zone chokes it, and the steady path places
//    a jump; the finite-volume steady state of the same scene puts its shock at the same place and
//    gives the same wall force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/inertial_number.hpp"
#include "calib/rheology_law.hpp"
#include "shallow/hydraulic_jump.hpp"
#include "shallow/scene.hpp"
#include "shallow/steady_profile_cvode.hpp"

using namespace wallforce::shallow;
namespace calib = wallforce::calib;

namespace {
constexpr double deg = M_PI / 180.0;
}

TEST(HydraulicJump, ConjugateDepthIsBelangerForConstantBeta) {
  ModelParams m;
  m.theta = 20 * deg;
  m.h_beta = 0.0;  // constant beta, where the closed form holds
  for (const double beta : {1.0, 1.25}) {
    for (const double k : {0.8, 1.0}) {
      m.beta = beta;
      m.k = k;
      for (const double F2 : {1.5, 4.0, 25.0}) {
        const double h1 = 0.01, u1 = std::sqrt(F2 * k * m.g_cos() * h1 / beta), q = h1 * u1;
        const auto h2 = jump_conjugate_depth(h1, q, m);
        ASSERT_TRUE(h2.has_value());
        EXPECT_NEAR(*h2 / h1, 0.5 * (std::sqrt(1.0 + 8.0 * F2) - 1.0), 1e-11) << beta << " " << k << " " << F2;
        const auto back = jump_conjugate_depth(*h2, q, m);  // the relation is symmetric
        ASSERT_TRUE(back.has_value());
        EXPECT_NEAR(*back, h1, 1e-12);
      }
    }
  }
  // at the critical depth there is no other side
  m.beta = 1.25;
  m.k = 1.0;
  EXPECT_FALSE(jump_conjugate_depth(critical_depth(0.01, m), 0.01, m).has_value());
}

namespace {

/// examples/paper_default.toml at 20 deg, as `wallforce shallow` builds it (src/scene/shallow_scene.cpp):
/// channel 3 L, inflow h1 = 2 cm with the uniform-flow velocity of Eq. 2 (b = 0.5), rho1 from phi = 0.55.
SceneConfig default_scene(std::size_t cells) {
  SceneConfig sc;
  sc.model.theta = 20 * deg;
  sc.friction.law.friction = calib::FrictionLaw::linear_eq2;
  sc.friction.law.b = 0.5;
  sc.friction.kind = FrictionKind::mu_i_law;
  const double I = *calib::uniform_flow_inertial_number(sc.model.theta, sc.friction.law);
  const double u = velocity_from_inertial_number(I, 0.02, 1e-3, sc.model.g_cos(), sc.friction.inertial);
  sc.upstream = {BoundaryKind::inflow, 0.02, 0.02 * u};
  const double L = 0.02 / std::tan(6 * deg);
  sc.grid = {0.0, 3 * L, cells};
  sc.obstacle = ObstacleConfig{};
  sc.obstacle->x_wall = 3 * L;
  sc.wall.x_section1 = 2 * L;
  sc.wall.rho1 = 0.55 * 2450.0;
  sc.t_end = 8 * 3 * L / u;  // as flow_throughs = 8
  sc.output_interval = sc.t_end / 200;
  sc.average_from = 0.75 * sc.t_end;
  return sc;
}

/// Where the FV depth crosses the mean of the two conjugate depths (linear between cell centres).
double shock_position(const std::vector<double>& x, const std::vector<double>& h, double h_mid) {
  for (std::size_t i = 0; i + 1 < h.size(); ++i)
    if (h[i] < h_mid && h[i + 1] >= h_mid) return x[i] + (h_mid - h[i]) / (h[i + 1] - h[i]) * (x[i + 1] - x[i]);
  return NAN;
}

}  // namespace

TEST(HydraulicJump, BrinkControlLeavesTheCriticalDepthLikeASquareRoot) {
  const SceneConfig sc = default_scene(400);
  const SteadyPrediction p = scene_steady_profile(sc);
  const ControlledProfile& c = p.profile;
  const double hc = critical_depth(p.q, sc.model);
  ASSERT_TRUE(std::isfinite(c.x_control));
  EXPECT_NEAR(c.h_control, hc * 1.002, 1e-15);
  // x_brink - x_control = D(h_s)(h_s - h_c) / (2 |N_c|): of order 1e-6 m here, and upstream of the brink
  EXPECT_LT(c.x_control, p.x.back() + 0.5 * (p.x[1] - p.x[0]));
  EXPECT_GT(c.x_control, p.x.back() + 0.5 * (p.x[1] - p.x[0]) - 1e-4);
  // the last cell (dx/2 upstream of the brink) sits on the square-root branch: h - h_c ~ sqrt(dx)
  const double dx = p.x[1] - p.x[0];
  const double last = p.h.back() - hc, half = p.h[p.h.size() - 2] - hc;  // at dx/2 and 3 dx/2
  EXPECT_NEAR(half / last, std::sqrt(3.0), 0.15 * std::sqrt(3.0)) << "dx = " << dx;
}

TEST(HydraulicJump, DefaultSceneJumpMatchesTheFiniteVolumeSteadyState) {
  const std::size_t n = 400;
  const SceneConfig sc = default_scene(n);
  const SteadyPrediction p = scene_steady_profile(sc);
  ASSERT_TRUE(p.supercritical_inflow);
  ASSERT_EQ(p.profile.regime, ProfileRegime::jump);
  const double h_up = p.profile.h_jump_upstream, h_down = p.profile.h_jump_downstream;
  EXPECT_GT(h_down, h_up);
  EXPECT_NEAR(jump_momentum_function(h_up, p.q, sc.model), jump_momentum_function(h_down, p.q, sc.model),
              1e-9 * jump_momentum_function(h_up, p.q, sc.model));

  const SceneResult r = scene_run(sc);
  const Snapshot& last = r.run.snapshots.back();
  const double dx = sc.grid.dx();
  const double x_fv = shock_position(r.x, last.h, 0.5 * (h_up + h_down));
  std::printf("default scene 20 deg: jump at x = %.5f m (steady path, h %.5f -> %.5f m), FV shock at %.5f m "
              "(n = %zu, dx = %.2e m); Fn steady %.4f N/m, FV %.4f N/m\n",
              p.profile.x_jump, h_up, h_down, x_fv, n, dx, p.force.total, r.mean_wall_force->total);
  const WallForce& a = p.force;
  const WallForce& b = *r.mean_wall_force;
  std::printf("  steady: dyn %.4f pres %.4f wf %.4f h1 %.5f u1 %.4f h2 %.5f u2 %.4f V0 %.6e\n", a.dynamic, a.pressure,
              a.weight_friction, a.h1, a.u1, a.h2, a.u2, a.V0);
  std::printf("  FV:     dyn %.4f pres %.4f wf %.4f h1 %.5f u1 %.4f h2 %.5f u2 %.4f V0 %.6e\n", b.dynamic, b.pressure,
              b.weight_friction, b.h1, b.u1, b.h2, b.u2, b.V0);
  // The FV shock is a few cells wide and the sources act across those cells; 3 dx bounds its offset.
  EXPECT_NEAR(x_fv, p.profile.x_jump, 3 * dx);
  // Away from the shock the two profiles agree to the FV's discretisation error (first cells: 1st-order
  // boundary data; last cells: the brink's square root). 2 % of the depth on the interior.
  double worst = 0.0;
  for (std::size_t i = 5; i + 5 < n; ++i)
    if (std::abs(r.x[i] - p.profile.x_jump) > 6 * dx) worst = std::max(worst, std::abs(last.h[i] - p.h[i]) / p.h[i]);
  EXPECT_LT(worst, 0.02);
  EXPECT_NEAR(p.force.total, r.mean_wall_force->total, 0.01 * r.mean_wall_force->total);
}
