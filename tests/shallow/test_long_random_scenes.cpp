// Long stability sweep (ctest label "long"): 100 random scenes — slope 0-40 deg, depth 0.1 mm-10 cm,
// speed 0-10 m/s, every flux, limiter, integrator, splitting and friction kind, the three obstacles or
// none, inflow or a released block — must all run with the in-run invariants intact (h >= 0, finite
// fields, mass balance; the solver throws otherwise) and give a finite wall force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "shallow/scene.hpp"

using namespace wallforce::shallow;

TEST(LongRandomScenes, InvariantsHoldAcrossTheParameterSpace) {
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    SceneConfig sc;
    sc.model.theta = 40.0 * U(rng) * M_PI / 180.0;
    sc.model.beta = U(rng) < 0.5 ? 1.0 : 1.25;
    sc.model.k = 0.5 + U(rng);
    sc.numerics.flux = static_cast<FluxKind>(rng() % 4);
    sc.numerics.limiter = static_cast<Limiter>(rng() % 4);
    sc.numerics.integrator = static_cast<TimeIntegrator>(rng() % 3);  // ssp_rk2, ssp_rk3, muscl_hancock
    sc.numerics.splitting = static_cast<Splitting>(rng() % 2);
    // up to each integrator's bound: 0.5 for SSP-RK, 1 for MUSCL-Hancock
    sc.numerics.cfl = (0.1 + 0.4 * U(rng)) * 2.0 * time_integrator_cfl_bound(sc.numerics.integrator);
    sc.friction.kind = static_cast<FrictionKind>(rng() % 4);
    sc.friction.mu_coulomb = std::tan((10.0 + 20.0 * U(rng)) * M_PI / 180.0);
    sc.friction.table = FrictionTable::from_law(sc.friction.law, 5.0);
    const double h = std::pow(10.0, -4.0 + 3.0 * U(rng)), u = 10.0 * U(rng);
    const std::size_t n = 20 + rng() % 300;
    const int obstacle = static_cast<int>(rng() % 4);
    sc.grid = {0.0, 1.0, n};
    sc.upstream = {U(rng) < 0.7 ? BoundaryKind::inflow : BoundaryKind::wall, h, h * u};
    if (sc.upstream.kind == BoundaryKind::wall) sc.initial = {InitialKind::block, h, 0.1, 0.5};
    else sc.initial.kind = U(rng) < 0.5 ? InitialKind::inflow_state : InitialKind::dry;
    ObstacleConfig o;
    o.height = 0.02;
    if (obstacle == 0 && sc.model.theta > 14.5 * M_PI / 180.0 &&
        *dead_zone_length(o.height, sc.model.theta, o.theta_min) < 1.0) {
      o.x_wall = 1.0;
      sc.obstacle = o;
    } else if (obstacle == 1) {
      o.kind = ObstacleKind::overflowable_step;
      o.x_wall = 0.7;
      o.step_width = 0.05;
      sc.obstacle = o;
      sc.wall.x_section1 = 0.3;
    } else if (obstacle == 2) {
      o.kind = ObstacleKind::reflective_wall;
      o.x_wall = 1.0;
      sc.obstacle = o;
      sc.wall.x_section1 = 0.3;
    }
    sc.t_end = 1.0;
    sc.average_from = 0.5;
    SceneResult r;
    ASSERT_NO_THROW(r = scene_run(sc)) << "trial " << trial;
    EXPECT_LT(r.run.mass_error_max, 1e-12) << "trial " << trial;
    if (sc.obstacle) {
      EXPECT_TRUE(std::isfinite(r.mean_wall_force->total)) << "trial " << trial;
    }
  }
}
