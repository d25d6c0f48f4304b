// The scene entry point the CLI wires: assembles the solver from plain structs, reports progress
// through the callback, and returns the mean wall force of the control-volume balance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "calib/rheology_law.hpp"
#include "shallow/hydraulic_jump.hpp"
#include "shallow/scene.hpp"

using namespace wallforce::shallow;
namespace calib = wallforce::calib;

TEST(Scene, DeadZoneSceneReportsProgressAndMeanWallForce) {
  SceneConfig sc;
  sc.model.theta = 20 * M_PI / 180;
  const double I = *calib::uniform_flow_inertial_number(sc.model.theta, sc.friction.law);
  const double u = velocity_from_inertial_number(I, 0.02, 1e-3, sc.model.g_cos(), sc.friction.inertial);
  sc.upstream = {BoundaryKind::inflow, 0.02, 0.02 * u};
  sc.grid = {0.0, 0.6, 300};
  sc.obstacle = ObstacleConfig{};
  sc.obstacle->x_wall = 0.6;
  sc.t_end = 2.0;
  sc.average_from = 1.5;
  std::vector<double> fractions;
  double rate = 0;
  const SceneResult r = scene_run(sc, [&](double f, double cps) { fractions.push_back(f); rate = cps; });
  ASSERT_GT(fractions.size(), 50u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  EXPECT_GT(rate, 0.0);  // a rate is reported; how fast is the benchmarks' business (issue 21, item 6)
  ASSERT_TRUE(r.mean_wall_force.has_value());
  // Regression guard, not an independent reference: 15.29 N/m is this scene's recorded output (the same
  // steady state as DeadZoneClosure.SteadyFlowOverDeadZone...); rerun this test after a deliberate change
  // of the solver and record the new value. The independent checks of the wall force are the jump
  // conditions of BoreReflection.ShockSpeedAndWallForceMatchJumpConditions (tests/shallow/test_obstacle.cpp).
  EXPECT_NEAR(r.mean_wall_force->total, 15.29, 0.05);
  EXPECT_NEAR(r.bed.back(), 0.02, 1e-3);
  EXPECT_EQ(r.run.snapshots.size(), 20u);  // every 0.1 s, the last at t_end
  EXPECT_LT(r.run.mass_error_max, 1e-13);
  EXPECT_LE(r.run.max_cfl, 0.5);
}

TEST(Scene, AvalancheBlockAgainstAWallGivesTheFaceForce) {
  SceneConfig sc;
  sc.model.theta = 30 * M_PI / 180;
  sc.upstream.kind = BoundaryKind::wall;
  sc.grid = {0.0, 1.0, 200};
  sc.obstacle = ObstacleConfig{ObstacleKind::reflective_wall, 0.5, 1.0};
  sc.initial = {InitialKind::block, 0.03, 0.1, 0.5};
  sc.t_end = 2.5;
  sc.average_from = 2.0;
  sc.wall.x_section1 = 0.05;
  const SceneResult r = scene_run(sc);
  ASSERT_TRUE(r.mean_wall_force.has_value());
  // 30 deg > theta_max: the deposit keeps pressing on the wall; face force > 0 and of hydrostatic size
  const double h_wall = r.run.snapshots.back().h.back();
  const double hydro = r.mean_wall_force->rho1 * 0.5 * sc.model.g_cos() * h_wall * h_wall;
  EXPECT_GT(r.mean_face_force, 0.5 * hydro);
  EXPECT_LT(r.mean_face_force, 2.0 * hydro);
  EXPECT_NEAR(r.run.mass_final, r.run.mass_initial, 1e-13 * r.run.mass_initial);
  // time history: one balance per snapshot; no face force before the avalanche arrives, then some
  ASSERT_EQ(r.wall_force_history.size(), r.run.snapshots.size());
  EXPECT_LT(std::abs(r.wall_force_history.front().face), 1e-3 * std::abs(r.wall_force_history.back().face));
  EXPECT_GT(r.wall_force_history.back().face, 0.0);
}

TEST(Scene, SteadyPredictionPicksTheIntegrationDirectionAndMatchesTheFvForce) {
  // Expected figures: the FV steady states of DeadZoneClosure.SteadyFlowOverDeadZone... (20 deg,
  // supercritical inflow, 15.289 N/m at n = 300) and DeadZoneClosure.SubcriticalApproach... (15 deg,
  // 13.808 N/m at n = 300); the CVODE path must agree within 1 %.
  for (const auto& [theta_deg, length_extra, n, fv_force, supercritical] :
       {std::tuple{20.0, 0.6 - 0.02 / std::tan(6 * M_PI / 180), 300u, 15.289, true},
        std::tuple{15.0, 0.5, 300u, 13.808, false}}) {
    SceneConfig sc;
    sc.model.theta = theta_deg * M_PI / 180;
    const double I = *calib::uniform_flow_inertial_number(sc.model.theta, sc.friction.law);
    const double u = velocity_from_inertial_number(I, 0.02, 1e-3, sc.model.g_cos(), sc.friction.inertial);
    sc.upstream = {BoundaryKind::inflow, 0.02, 0.02 * u};
    const double L = 0.02 / std::tan(sc.model.theta - 14 * M_PI / 180);
    sc.grid = {0.0, L + length_extra, n};
    sc.obstacle = ObstacleConfig{};
    sc.obstacle->x_wall = L + length_extra;
    const SteadyPrediction p = scene_steady_profile(sc);
    EXPECT_EQ(p.supercritical_inflow, supercritical);
    EXPECT_EQ(p.profile.regime, supercritical ? ProfileRegime::supercritical : ProfileRegime::subcritical);
    EXPECT_NEAR(p.force.total, fv_force, 0.01 * fv_force) << theta_deg;
    EXPECT_GT(p.rhs_evaluations, 10);
  }
}

TEST(Scene, SteadyPredictionPlacesTheJumpOfAChokedSupercriticalInflow) {
  // HardCases.TranscriticalFlowOverTheDeadZone: 16 deg, h = 5 cm, supercritical but choked by the dead
  // zone: the steady path joins it to the brink-controlled branch by a jump (or, if the subcritical
  // branch out-pushes the inflow, puts the jump at the inflow).
  SceneConfig sc;
  sc.model.theta = 16 * M_PI / 180;
  const double I = *calib::uniform_flow_inertial_number(sc.model.theta, sc.friction.law);
  const double u = velocity_from_inertial_number(I, 0.05, 1e-3, sc.model.g_cos(), sc.friction.inertial);
  sc.upstream = {BoundaryKind::inflow, 0.05, 0.05 * u};
  sc.grid = {0.0, 1.0, 200};
  sc.obstacle = ObstacleConfig{};
  sc.obstacle->x_wall = 1.0;
  const SteadyPrediction p = scene_steady_profile(sc);
  EXPECT_TRUE(p.supercritical_inflow);
  ASSERT_TRUE(p.profile.regime == ProfileRegime::jump || p.profile.regime == ProfileRegime::jump_at_inflow);
  if (p.profile.regime == ProfileRegime::jump) {
    EXPECT_GT(p.profile.h_jump_downstream, p.profile.h_jump_upstream);
    EXPECT_NEAR(jump_momentum_function(p.profile.h_jump_upstream, p.q, sc.model),
                jump_momentum_function(p.profile.h_jump_downstream, p.q, sc.model),
                1e-8 * jump_momentum_function(p.profile.h_jump_upstream, p.q, sc.model));
  }
  EXPECT_TRUE(std::isfinite(p.force.total));
  EXPECT_EQ(p.h.size(), 200u);
}

