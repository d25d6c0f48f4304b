// The friction split step and the Coulomb threshold at rest:
//  - the step is exact for Coulomb friction, stops but never reverses, and for mu(I) solves its
//    trapezoidal equation;
//  - a pile on an incline below its friction angle stays at rest bit for bit; above it, it starts;
//    a front steeper than static friction can hold slumps while the rest of the pile stays;
//  - with the paper's mu*(I) law (Eq. 3) the threshold is tan(theta_min).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "shallow/solver.hpp"
#include "shallow/source_friction.hpp"

using namespace wallforce::shallow;

namespace {
constexpr double deg = M_PI / 180.0;
}

TEST(SourceFriction, CoulombStepIsExactAndNeverReverses) {
  FrictionModel m;
  m.kind = FrictionKind::coulomb;
  m.mu_coulomb = 0.5;
  ModelParams mp;
  mp.theta = 0.0;  // friction alone
  const FrictionStepParams p = friction_step_params(mp, m);
  std::vector<double> h{0.1, 0.1, 0.1, 0.0}, q{0.2, -0.2, 0.001, 0.5};
  source_friction(h.data(), q.data(), 4, 0.01, m, p);
  const double du = 0.01 * mp.g_cos() * 0.5;  // exact velocity loss
  EXPECT_NEAR(q[0], 0.1 * (2.0 - du), 1e-15);
  EXPECT_NEAR(q[1], -0.1 * (2.0 - du), 1e-15);
  EXPECT_EQ(q[2], 0.0);  // stopped, not reversed
  EXPECT_EQ(q[3], 0.0);  // dry cell carries no momentum
}

TEST(SourceFriction, CoulombWithGravityIsExactIncludingStopAndStart) {
  FrictionModel m;
  m.kind = FrictionKind::coulomb;
  m.mu_coulomb = std::tan(0.5);
  ModelParams mp;
  mp.theta = 0.3;  // below the friction angle: decelerates and stops
  FrictionStepParams p = friction_step_params(mp, m);
  const double a = mp.g_cos() * (std::tan(0.3) - m.mu_coulomb);  // < 0
  EXPECT_NEAR(source_friction_velocity<FrictionKind::coulomb>(1.0, 0.1, 0.05, m, p), 1.0 + 0.05 * a, 1e-14);
  EXPECT_EQ(source_friction_velocity<FrictionKind::coulomb>(0.01, 0.1, 0.05, m, p), 0.0);
  EXPECT_EQ(source_friction_velocity<FrictionKind::coulomb>(0.0, 0.1, 0.05, m, p), 0.0);  // held at rest
  mp.theta = 0.6;  // above: starts from rest with the exact acceleration
  p = friction_step_params(mp, m);
  const double a2 = mp.g_cos() * (std::tan(0.6) - m.mu_coulomb);
  EXPECT_NEAR(source_friction_velocity<FrictionKind::coulomb>(0.0, 0.1, 0.05, m, p), 0.05 * a2, 1e-14);
}

TEST(SourceFriction, SteadyUniformMuIFlowIsAFixedPoint) {
  FrictionModel m;  // paper defaults: Eq. (3), theta_min = 14, theta_max = 24 deg, I0 = 0.3
  ModelParams mp;
  mp.theta = 20 * deg;
  const FrictionStepParams p = friction_step_params(mp, m);
  const double h = 0.02;
  const double I = *wallforce::calib::uniform_flow_inertial_number(mp.theta, m.law);
  const double u = wallforce::velocity_from_inertial_number(I, h, m.grain_diameter, mp.g_cos(), m.inertial);
  EXPECT_NEAR(source_friction_velocity<FrictionKind::mu_i_law>(u, h, 0.01, m, p), u, 1e-14 * u);
  // and a faster flow is braked towards it, a slower one accelerated
  EXPECT_LT(source_friction_velocity<FrictionKind::mu_i_law>(1.2 * u, h, 0.01, m, p), 1.2 * u);
  EXPECT_GT(source_friction_velocity<FrictionKind::mu_i_law>(0.8 * u, h, 0.01, m, p), 0.8 * u);
}

TEST(SourceFriction, MuILawSolvesTrapezoidalEquationAndStops) {
  FrictionModel m;  // paper defaults
  ModelParams mp;
  mp.theta = 0.0;
  const FrictionStepParams p = friction_step_params(mp, m);
  const double h = 0.02, u0 = 1.5, dt = 0.01;
  const double v = source_friction_velocity<FrictionKind::mu_i_law>(u0, h, dt, m, p);
  const auto I = [&](double u) { return p.inertial_factor * u / (h * std::sqrt(h)); };
  const double mu0 = wallforce::calib::friction_mu(I(u0), m.law), mu1 = wallforce::calib::friction_mu(I(v), m.law);
  EXPECT_NEAR(v, u0 - 0.5 * dt * mp.g_cos() * (mu0 + mu1), 1e-13);
  EXPECT_LT(v, u0);
  EXPECT_GT(v, 0.0);
  // a slow cell is stopped exactly and never reversed
  EXPECT_EQ(source_friction_velocity<FrictionKind::mu_i_law>(1e-3, h, dt, m, p), 0.0);
  EXPECT_EQ(source_friction_velocity<FrictionKind::mu_i_law>(-1e-3, h, dt, m, p), 0.0);
  // the table path agrees with the law to interpolation accuracy
  m.kind = FrictionKind::mu_i_table;
  m.table = FrictionTable::from_law(m.law, 2.0, 4097);
  const FrictionStepParams pt = friction_step_params(mp, m);
  const double vt = source_friction_velocity<FrictionKind::mu_i_table>(u0, h, dt, m, pt);
  EXPECT_NEAR(vt, v, 1e-7);
}

TEST(SourceFriction, ThinLayersAreCappedAndTablesClampBeyondTheirRange) {
  FrictionModel m;
  m.kind = FrictionKind::mu_i_law;
  m.law.friction = wallforce::calib::FrictionLaw::linear_eq2;  // unbounded in I: the cap matters
  EXPECT_DOUBLE_EQ(friction_mu(1e6, m), friction_mu(m.I_cap, m));
  m.kind = FrictionKind::mu_i_table;
  m.table = FrictionTable::from_points({0.05, 0.2, 0.6}, {0.3, 0.4, 0.5});
  EXPECT_DOUBLE_EQ(friction_mu(0.0, m), 0.3);   // below the calibrated range: first value
  EXPECT_DOUBLE_EQ(friction_mu(5.0, m), 0.5);   // above: last value, no extrapolation
  EXPECT_NEAR(friction_mu(0.4, m), 0.45, 1e-3);
}

namespace {
struct PileRun {
  std::vector<double> h0, h, q;
};

/// Trapezoidal pile on a flat bed: back (upslope) face slope s_back, plateau height H, front face slope
/// s_front; values are exact cell averages of that shape.
PileRun run_pile(double theta, FrictionModel fric, double s_back, double s_front, double t_end, std::size_t n = 200,
                 bool rest_threshold = true, TimeIntegrator ti = TimeIntegrator::ssp_rk2, double cfl = 0.4) {
  SolverConfig c;
  c.numerics.integrator = ti;
  c.numerics.cfl = cfl;
  c.model.theta = theta;
  c.grid = {0.0, 1.0, n};
  c.friction = fric;
  c.numerics.rest_threshold = rest_threshold;
  c.left.kind = c.right.kind = BoundaryKind::transmissive;
  const double H = 0.02, xa = 0.2, xb = xa + H / s_back, xc = 0.6, xd = xc + H / s_front;
  auto shape = [&](double x) {  // exact antiderivative is overkill; 64-point midpoint average
    if (x < xa || x > xd) return 0.0;
    if (x < xb) return s_back * (x - xa);
    if (x < xc) return H;
    return s_front * (xd - x);
  };
  std::vector<double> h(n), q(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0;
    for (int k = 0; k < 64; ++k) s += shape(c.grid.x_face(i) + (k + 0.5) / 64.0 * c.grid.dx());
    h[i] = s / 64.0;
  }
  Solver solver(c, h, q);
  RunOptions o;
  o.t_end = t_end;
  solver.run(o);
  return {h, solver.depth(), solver.discharge()};
}

FrictionModel coulomb(double delta) {
  FrictionModel m;
  m.kind = FrictionKind::coulomb;
  m.mu_coulomb = std::tan(delta);
  return m;
}
}  // namespace

TEST(PileAtRest, BelowFrictionAngleStaysAtRestBitForBit) {
  // theta = 20 deg, delta = 30 deg: faces with k dh/dx in [tan(theta) - mu, tan(theta) + mu] can stand.
  const PileRun r = run_pile(20 * deg, coulomb(30 * deg), 0.4, 0.1, 0.5);
  for (std::size_t i = 0; i < r.h.size(); ++i) {
    ASSERT_EQ(r.h[i], r.h0[i]) << i;
    ASSERT_EQ(r.q[i], 0.0) << i;
  }
}

TEST(PileAtRest, WithoutTheRestThresholdThePileCreeps) {
  // Why the threshold exists: with friction only as a split step, the flux's numerical diffusion moves
  // mass between cells at rest and the pile creeps.
  const PileRun r = run_pile(20 * deg, coulomb(30 * deg), 0.4, 0.1, 0.5, 200, false);
  double moved = 0;
  for (std::size_t i = 0; i < r.h.size(); ++i) moved += std::abs(r.h[i] - r.h0[i]);
  EXPECT_GT(moved, 1e-6);
}

TEST(PileAtRest, AboveFrictionAngleStarts) {
  const PileRun r = run_pile(35 * deg, coulomb(30 * deg), 0.4, 0.1, 0.2);
  double q_min = 1e30, moved = 0;
  for (std::size_t i = 0; i < r.h.size(); ++i) {
    if (r.h0[i] > 0.01) q_min = std::min(q_min, r.q[i]);
    moved += std::abs(r.h[i] - r.h0[i]);
  }
  // the whole plateau slides down-slope with a ~ g cos(theta)(tan(theta) - tan(delta)) = 0.94 m/s^2
  EXPECT_GT(q_min, 0.0);
  EXPECT_GT(moved, 1e-4);
}

TEST(PileAtRest, TooSteepFrontSlumpsWhilePlateauStays) {
  // front slope 0.5 > mu - tan(theta) = 0.21: the front fails, the rear of the plateau is held.
  const PileRun r = run_pile(20 * deg, coulomb(30 * deg), 0.4, 0.5, 0.05);
  const std::size_t rear = 60;  // x = 0.3, well inside the plateau, far from the front at x = 0.6
  EXPECT_EQ(r.q[rear], 0.0);
  EXPECT_EQ(r.h[rear], r.h0[rear]);
  double front_q = 0;
  for (std::size_t i = 115; i < 130; ++i) front_q = std::max(front_q, r.q[i]);
  EXPECT_GT(front_q, 0.0);
}

TEST(PileAtRest, MuIThresholdIsThetaMin) {
  FrictionModel law;  // paper defaults, mu_s = tan(14 deg)
  law.kind = FrictionKind::mu_i_law;
  const PileRun below = run_pile(10 * deg, law, 0.05, 0.05, 0.3);
  for (std::size_t i = 0; i < below.h.size(); ++i) ASSERT_EQ(below.q[i], 0.0);
  const PileRun above = run_pile(16 * deg, law, 0.05, 0.05, 0.3);
  double q_max = 0;
  for (double v : above.q) q_max = std::max(q_max, v);
  EXPECT_GT(q_max, 0.0);
}

TEST(PileAtRest, MusclHancockHoldsThePileBitForBitAndReleasesItAboveItsAngle) {
  // The Coulomb threshold is the solver's, not the integrator's: the one-stage scheme at CFL 0.9 keeps the
  // pile exactly, lets a too-steep front slump while the rear stays, and starts the pile above delta.
  const PileRun held = run_pile(20 * deg, coulomb(30 * deg), 0.4, 0.1, 0.5, 200, true, TimeIntegrator::muscl_hancock, 0.9);
  for (std::size_t i = 0; i < held.h.size(); ++i) {
    ASSERT_EQ(held.h[i], held.h0[i]) << i;
    ASSERT_EQ(held.q[i], 0.0) << i;
  }
  const PileRun slump = run_pile(20 * deg, coulomb(30 * deg), 0.4, 0.5, 0.05, 200, true, TimeIntegrator::muscl_hancock, 0.9);
  EXPECT_EQ(slump.q[60], 0.0);
  EXPECT_EQ(slump.h[60], slump.h0[60]);
  double front_q = 0;
  for (std::size_t i = 115; i < 130; ++i) front_q = std::max(front_q, slump.q[i]);
  EXPECT_GT(front_q, 0.0);
  const PileRun starts = run_pile(35 * deg, coulomb(30 * deg), 0.4, 0.1, 0.2, 200, true, TimeIntegrator::muscl_hancock, 0.9);
  // the plateau (h0 = H; part of the back face is held, as with SSP-RK2 early on: there k dh/dx works
  // against the slope) slides
  double q_min = 1e30;
  for (std::size_t i = 0; i < starts.h.size(); ++i)
    if (starts.h0[i] > 0.02 - 1e-12) q_min = std::min(q_min, starts.q[i]);
  EXPECT_GT(q_min, 0.0);
}
