// Hard cases, each a stability test: the run must finish with every in-run invariant intact (h >= 0,
// finite fields, mass balance to round-off are checked by the solver after every step and throw), plus
// a physical sanity check per case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "calib/rheology_law.hpp"
#include "shallow/steady_profile_cvode.hpp"
#include "shallow/reference_solutions.hpp"
#include "shallow/wall_force.hpp"

using namespace wallforce::shallow;
namespace calib = wallforce::calib;

namespace {
constexpr double deg = M_PI / 180.0;

double uniform_speed(double theta, double h, const FrictionModel& f = {}) {
  const double I = *calib::uniform_flow_inertial_number(theta, f.law);
  return velocity_from_inertial_number(I, h, f.grain_diameter, 9.81 * std::cos(theta), f.inertial);
}

struct Checked {
  RunResult result;
  std::vector<double> h, q;
};

Checked run_checked(const SolverConfig& c, const std::vector<double>& h0, const std::vector<double>& q0, double t_end) {
  Solver s(c, h0, q0);
  RunOptions o;
  o.t_end = t_end;
  Checked out;
  EXPECT_NO_THROW(out.result = s.run(o));
  out.h = s.depth();
  out.q = s.discharge();
  EXPECT_GE(*std::min_element(out.h.begin(), out.h.end()), 0.0);
  EXPECT_LT(out.result.mass_error_max, 1e-13);
  EXPECT_LE(out.result.max_cfl, c.numerics.stage_cfl_limit());
  return out;
}
}  // namespace

TEST(HardCases, ThetaJustAboveThetaMinWithLongDeadZone) {
  const double theta = 14.5 * deg, h = 0.02, u = uniform_speed(theta, h);
  SolverConfig c;
  c.model.theta = theta;
  const double L = *dead_zone_length(h, theta, 14 * deg);  // 2.3 m
  c.grid = {0.0, L + 0.2, 250};
  c.left = {BoundaryKind::inflow, h, h * u};
  ObstacleConfig o;
  o.height = h;
  o.x_wall = L + 0.2;
  obstacle_apply(o, c);
  const Checked r = run_checked(c, std::vector<double>(250, h), std::vector<double>(250, h * u), 2.0);
  EXPECT_GT(r.h.back(), 0.0);  // material still reaches the wall top
}

TEST(HardCases, ThetaAboveThetaMaxAcceleratesWithoutSteadyState) {
  // Above theta_max mu*(I) < tan(theta) for every I (Eq. 3 saturates): the flow accelerates downstream.
  const double theta = 26 * deg, h = 0.02;
  SolverConfig c;
  c.model.theta = theta;
  c.grid = {0.0, 1.0, 200};
  c.left = {BoundaryKind::inflow, h, h * 1.0};
  const Checked r = run_checked(c, std::vector<double>(200, h), std::vector<double>(200, h * 1.0), 2.0);
  const double u_in = r.q[5] / r.h[5], u_out = r.q[195] / r.h[195];
  EXPECT_GT(u_out, u_in);
  EXPECT_LT(r.h[195], r.h[5]);  // constant discharge: thinner where faster
}

TEST(HardCases, StrongImpactOnAWall) {
  // 5 m/s at Fr ~ 12 into a reflective wall on a 30 deg slope: a strong bore.
  const double theta = 30 * deg, h = 0.02, u = 5.0;
  SolverConfig c;
  c.model.theta = theta;
  c.grid = {0.0, 1.0, 400};
  c.left = {BoundaryKind::inflow, h, h * u};
  ObstacleConfig o;
  o.kind = ObstacleKind::reflective_wall;
  o.x_wall = 1.0;
  obstacle_apply(o, c);
  const Checked r = run_checked(c, std::vector<double>(400, h), std::vector<double>(400, h * u), 0.3);
  // the bore is much deeper than the inflow, and the wall force well above the inflow's hydrostatic one
  EXPECT_GT(r.h.back(), 5 * h);
  const double kg = c.model.k * c.model.g_cos();
  // The depth at the wall against the reflected bore's Rankine-Hugoniot depth h_RH (Stoker 1957 Sec. 10.6,
  // shallow/reference_solutions.hpp): gravity along the slope only deepens the layer at rest behind the
  // bore, by at most tan(theta)/k per metre over the s t the bore has travelled, so
  // h_RH <= h_wall <= h_RH + tan(theta) s t / k (2 % below for the captured shock's smearing).
  const double h_rh = wallforce::shallow::reference::reflected_bore_depth(h, u, c.model.beta, kg);
  const double travelled = h * u / (h_rh - h) * 0.3;
  EXPECT_GE(r.h.back(), 0.98 * h_rh);
  EXPECT_LE(r.h.back(), h_rh + std::tan(theta) * travelled / c.model.k);
  EXPECT_GT(r.result.wall_force_right.back(), 10 * 0.5 * kg * h * h);
}

TEST(HardCases, TranscriticalFlowOverTheDeadZone) {
  // Thick, barely supercritical inflow at 16 deg (h = 5 cm = 50 d: beta Fr^2 = 1.25): the dead zone
  // chokes it (the CVODE profile from the inflow meets the critical point), the FV solution forms a
  // jump that travels upstream.
  const double theta = 16 * deg, h = 0.05;
  const FrictionModel f;
  const double u = uniform_speed(theta, h, f);
  const double H = 0.02;
  const double L = *dead_zone_length(H, theta, 14 * deg);
  SteadyProfileConfig pc;
  pc.model.theta = theta;
  pc.q = h * u;
  pc.h_start = h;
  pc.x_start = 0.0;
  pc.x_end = 1.0;
  pc.bed_x = {0.0, 1.0 - L, 1.0};
  pc.bed_b = {0.0, 0.0, H};
  const SteadyProfile p = steady_profile_cvode(pc);
  EXPECT_EQ(p.status, SteadyProfileStatus::critical_point);

  SolverConfig c;
  c.model.theta = theta;
  c.grid = {0.0, 1.0, 200};
  c.left = {BoundaryKind::inflow, h, h * u};
  ObstacleConfig o;
  o.height = H;
  o.x_wall = 1.0;
  obstacle_apply(o, c);
  const Checked r = run_checked(c, std::vector<double>(200, h), std::vector<double>(200, h * u), 2.0);
  EXPECT_GT(*std::max_element(r.h.begin(), r.h.end()), 1.1 * h);
}

TEST(HardCases, VeryCoarseAndVeryFineGrids) {
  const double theta = 20 * deg, h = 0.02, u = uniform_speed(theta, h);
  for (std::size_t n : {8u, 10000u}) {  // dx = 0.125 m (6 h) and 0.1 mm (0.1 d)
    SolverConfig c;
    c.model.theta = theta;
    c.grid = {0.0, 1.0, n};
    c.left = {BoundaryKind::inflow, 1.5 * h, h * u};
    c.right.kind = BoundaryKind::transmissive;
    std::vector<double> h0(n, 0.0), q0(n, 0.0);
    for (std::size_t i = 0; i < n / 2; ++i) h0[i] = h;
    const Checked r = run_checked(c, h0, q0, n > 1000 ? 0.005 : 1.0);
    EXPECT_GT(r.result.steps, 0u);
    // The column released at x = 0.5 m spreads down the slope (a dam break under gravity).
    std::size_t front = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (r.h[i] > 1e-3 * h) front = i;
    EXPECT_GT(c.grid.x_center(front), 0.5) << n;
  }
}

TEST(HardCases, MuIQueriedBeyondItsCalibratedRange) {
  // A calibrated table that only covers I <= 0.2 while the flow reaches I ~ 1 and more at the front:
  // mu is held at the last calibrated value (no extrapolation), the run stays well-behaved.
  const double theta = 22 * deg, h = 0.02;
  SolverConfig c;
  c.model.theta = theta;
  c.grid = {0.0, 1.0, 200};
  c.friction.kind = FrictionKind::mu_i_table;
  std::vector<double> I, mu;
  for (int k = 0; k <= 20; ++k) {
    I.push_back(0.01 * k);
    mu.push_back(calib::friction_mu(0.01 * k, c.friction.law));
  }
  c.friction.table = FrictionTable::from_points(I, mu);
  c.left = {BoundaryKind::inflow, h, h * 2.0};
  c.right.kind = BoundaryKind::transmissive;
  const Checked r = run_checked(c, std::vector<double>(200, 0.0), std::vector<double>(200, 0.0), 1.0);
  EXPECT_GT(r.h[100], 0.0);
}
