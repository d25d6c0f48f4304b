// Obstacles and the wall force.
//  - Bore reflected from a reflective wall (c): the Rankine-Hugoniot conditions of the depth-averaged
//    system with beta and k (mass: s (h1 - h0) = -q0; momentum: -s q0 = k g h1^2/2 - beta q0 u0 -
//    k g h0^2/2; e.g. Stoker 1957, Sec. 10.6, for beta = k = 1) give the bore depth h1 and speed s; the
//    computed bore position and the wall-face force k rho g h1^2 / 2 must match them.
//  - Dead-zone closure (a): steady supercritical flow over the dead zone; the FV steady state, the
//    CVODE backwater profile and the wall force of the control-volume balance agree.
//  - Overflowable step (b) and a finite avalanche against a wall (c): stability, steady mass balance
//    and the time history of the force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "calib/rheology_law.hpp"
#include "shallow/reference_solutions.hpp"
#include "shallow/steady_profile_cvode.hpp"
#include "shallow/wall_force.hpp"

using namespace wallforce::shallow;
namespace calib = wallforce::calib;

namespace {
constexpr double deg = M_PI / 180.0;

using reference::reflected_bore_depth;
}  // namespace

TEST(BoreReflection, ShockSpeedAndWallForceMatchJumpConditions) {
  for (FluxKind flux : {FluxKind::hll, FluxKind::hllc, FluxKind::rusanov}) {
    const double h0 = 0.05, u0 = 1.0, beta = 1.25, t_end = 0.6;
    const std::size_t n = 400;
    SolverConfig c;
    c.model.theta = 0.0;
    c.model.beta = beta;
    c.model.h_beta = 0.0;  // constant beta: the jump conditions above
    c.model.k = 1.0;
    c.grid = {0.0, 2.0, n};
    c.friction.kind = FrictionKind::none;
    c.numerics.flux = flux;
    c.left = {BoundaryKind::inflow, h0, h0 * u0};
    ObstacleConfig o;
    o.kind = ObstacleKind::reflective_wall;
    o.x_wall = 2.0;
    o.height = 1.0;
    obstacle_apply(o, c);
    Solver s(c, std::vector<double>(n, h0), std::vector<double>(n, h0 * u0));
    RunOptions opt;
    opt.t_end = t_end;
    const RunResult r = s.run(opt);

    const double kg = c.model.k * c.model.g_cos();
    const double h1 = reflected_bore_depth(h0, u0, beta, kg);
    const double speed = -h0 * u0 / (h1 - h0);
    const auto h = s.depth();
    std::size_t i = n - 1;
    while (i > 0 && h[i] > 0.5 * (h0 + h1)) --i;
    const double x_bore = c.grid.x_face(i + 1);
    const double x_exact = o.x_wall + speed * t_end;
    EXPECT_NEAR(x_bore, x_exact, 3 * c.grid.dx());
    EXPECT_NEAR(h[n - 1], h1, 1e-3 * h1);
    // a wrong beta would be visible: the bore of beta = 1 is at least 5 cells away
    const double h1_beta1 = reflected_bore_depth(h0, u0, 1.0, kg);
    EXPECT_GT(std::abs(o.x_wall - h0 * u0 / (h1_beta1 - h0) * t_end - x_exact), 5 * c.grid.dx());

    // wall-face force, averaged once the bore has left the wall
    double f_mean = 0;
    int count = 0;
    for (std::size_t k = 0; k < r.wall_time.size(); ++k)
      if (r.wall_time[k] > 0.5 * t_end) { f_mean += r.wall_force_right[k]; ++count; }
    f_mean /= count;
    WallForceParams wp;
    wp.x_section1 = 0.1;
    const WallForce F = wall_force_balance(c, s.depth(), s.discharge(), o, wp, f_mean);
    const double expected = F.rho1 * 0.5 * kg * h1 * h1;
    std::printf("bore (flux %d): h1 = %.6f m (exact %.6f), x_bore = %.4f m (exact %.4f), wall force %.4f N/m (exact %.4f)\n",
                int(flux), h[n - 1], h1, x_bore, x_exact, F.face, expected);
    EXPECT_NEAR(F.face, expected, 2e-3 * expected);
    EXPECT_LT(r.mass_error_max, 1e-13);
  }
}

namespace {
struct DeadZoneRun {
  SolverConfig config;
  ObstacleConfig obstacle;
  std::vector<double> h, q;
  double q_in = 0, h_u = 0, q_out = 0;
};

DeadZoneRun run_dead_zone(std::size_t n) {
  DeadZoneRun d;
  const FrictionModel f;
  const double theta = 20 * deg;
  d.h_u = 0.02;
  const double I = *calib::uniform_flow_inertial_number(theta, f.law);
  const double u = velocity_from_inertial_number(I, d.h_u, f.grain_diameter, 9.81 * std::cos(theta), f.inertial);
  d.q_in = d.h_u * u;
  SolverConfig& c = d.config;
  c.model.theta = theta;
  c.grid = {0.0, 0.6, n};
  c.left = {BoundaryKind::inflow, d.h_u, d.q_in};
  d.obstacle.kind = ObstacleKind::dead_zone_closure;
  d.obstacle.height = d.h_u;  // H = h1 as in the paper
  d.obstacle.x_wall = 0.6;
  obstacle_apply(d.obstacle, c);
  Solver s(c, std::vector<double>(n, d.h_u), std::vector<double>(n, d.q_in));
  RunOptions o;
  o.t_end = 2.0;
  const RunResult r = s.run(o);
  d.h = s.depth();
  d.q = s.discharge();
  d.q_out = s.step(1e-9).mass_flux_right;
  (void)r;
  return d;
}
}  // namespace

TEST(DeadZoneClosure, GeometryFollowsThePaper) {
  const double H = 0.02, theta = 20 * deg, theta_min = 14 * deg;
  EXPECT_NEAR(*dead_zone_length(H, theta, theta_min), H / std::tan(6 * deg), 1e-15);
  EXPECT_FALSE(dead_zone_length(H, 13 * deg, theta_min).has_value());
  Grid g{0.0, 0.6, 600};
  const auto b = bed_dead_zone(g, 0.6, H, 6 * deg);
  double area = 0;
  for (double v : b) area += v * g.dx();
  EXPECT_NEAR(area, 0.5 * H * H / std::tan(6 * deg), 1e-12);  // triangle 1/2 H L
  EXPECT_NEAR(b.back(), H - 0.5 * g.dx() * std::tan(6 * deg), 1e-12);
  EXPECT_EQ(b.front(), 0.0);
}

TEST(DeadZoneClosure, SteadyFlowOverDeadZoneMatchesCvodeAndGivesTheWallForce) {
  const DeadZoneRun d = run_dead_zone(300);
  const SolverConfig& c = d.config;
  EXPECT_NEAR(d.q_out, d.q_in, 1e-3 * d.q_in);  // steady: what comes in leaves over the wall

  const double L = *dead_zone_length(d.obstacle.height, c.model.theta, d.obstacle.theta_min);
  SteadyProfileConfig pc;
  pc.model = c.model;
  pc.friction = c.friction;
  pc.q = d.q_in;
  pc.h_start = d.h_u;
  pc.x_start = 0.0;
  pc.x_end = 0.6;
  pc.bed_x = {0.0, 0.6 - L, 0.6};
  pc.bed_b = {0.0, 0.0, d.obstacle.height};
  for (std::size_t i = 0; i < c.grid.n; ++i) pc.x_out.push_back(c.grid.x_center(i));
  const SteadyProfile p = steady_profile_cvode(pc);
  ASSERT_EQ(p.status, SteadyProfileStatus::complete);  // stays supercritical over the dead zone
  double e = 0;
  for (std::size_t i = 0; i < c.grid.n; ++i) e = std::max(e, std::abs(d.h[i] - p.h[i]) / d.h_u);
  EXPECT_LT(e, 0.02);

  WallForceParams wp;
  wp.x_section1 = 0.6 - L;
  const WallForce F_fv = wall_force_balance(c, d.h, d.q, d.obstacle, wp);
  const WallForce F_ode = wall_force_balance(c, p.h, std::vector<double>(c.grid.n, d.q_in), d.obstacle, wp);
  std::printf("dead zone: F = %.3f N/m (dyn %.3f, pressure %.3f, weight-friction %.3f), CVODE path %.3f N/m, "
              "V0 = %.3e m^2\n", F_fv.total, F_fv.dynamic, F_fv.pressure, F_fv.weight_friction, F_ode.total, F_fv.V0);
  EXPECT_NEAR(F_fv.total, F_ode.total, 0.01 * F_ode.total);
  // contributions against the closure's own geometry
  // S1 at the toe of the dead zone: h1 within 1 % of the inflow depth (numerical diffusion at the kink)
  EXPECT_NEAR(F_fv.pressure, 0.5 * F_fv.rho1 * 9.81 * d.h_u * d.h_u * std::cos(c.model.theta), 2e-2 * F_fv.pressure);
  const double V_triangle = 0.5 * d.obstacle.height * L;
  EXPECT_GT(F_fv.V0, V_triangle + 0.9 * d.h_u * L);  // dead zone plus a flowing layer at least ~h1 thick
  EXPECT_LT(F_fv.V0, V_triangle + 1.5 * d.h_u * L);
  EXPECT_GT(F_fv.dynamic, 0.0);  // slowed by the dead zone (delta_u cos(alpha) < 1)
}

namespace {
struct SubcriticalComparison {
  double mean = 0, max = 0;
  WallForce fv, ode;
};

/// theta = 15 deg: the uniform inflow is subcritical (beta Fr^2 = 0.04), so the dead zone (L = 1.15 m)
/// backs the flow up to the inflow and the steady state is controlled by critical flow at the brink.
/// FV (inflow_discharge upstream, free_overfall at the wall top) against the CVODE profile integrated
/// upstream from just above the critical depth at the brink.
SubcriticalComparison subcritical_dead_zone(std::size_t n) {
  const FrictionModel f;
  const double theta = 15 * deg, h_u = 0.02;
  const double I = *calib::uniform_flow_inertial_number(theta, f.law);
  const double u = velocity_from_inertial_number(I, h_u, f.grain_diameter, 9.81 * std::cos(theta), f.inertial);
  const double L = *dead_zone_length(h_u, theta, 14 * deg), x_wall = L + 0.5;
  SolverConfig c;
  c.model.theta = theta;
  c.grid = {0.0, x_wall, n};
  c.left = {BoundaryKind::inflow_discharge, h_u, h_u * u};
  ObstacleConfig o;
  o.height = h_u;
  o.x_wall = x_wall;
  obstacle_apply(o, c);
  Solver s(c, std::vector<double>(n, h_u), std::vector<double>(n, h_u * u));
  RunOptions ro;
  ro.t_end = 60.0;  // several slow adjustment times (u ~ 8 cm/s)
  s.run(ro);
  const auto h = s.depth();
  SteadyProfileConfig pc;
  pc.model = c.model;
  pc.q = h_u * u;
  pc.h_start = critical_depth(pc.q, c.model) * (1.0 + 2e-3);
  pc.x_start = x_wall;
  pc.x_end = 0.0;
  pc.bed_x = {0.0, x_wall - L, x_wall};
  pc.bed_b = {0.0, 0.0, h_u};
  for (std::size_t i = n; i-- > 0;) pc.x_out.push_back(c.grid.x_center(i));
  const SteadyProfile p = steady_profile_cvode(pc);
  EXPECT_EQ(p.status, SteadyProfileStatus::complete);
  SubcriticalComparison r;
  std::vector<double> h_ode(n);
  for (std::size_t k = 0; k < n; ++k) h_ode[n - 1 - k] = p.h[k];
  for (std::size_t i = 0; i + 3 < n; ++i) {  // the last cells hold the brink's steep drawdown
    const double d = std::abs(h[i] - h_ode[i]) / h_u;
    r.max = std::max(r.max, d);
    r.mean += d / static_cast<double>(n - 3);
  }
  WallForceParams wp;
  wp.x_section1 = x_wall - L;
  r.fv = wall_force_balance(c, h, s.discharge(), o, wp);
  r.ode = wall_force_balance(c, h_ode, std::vector<double>(n, pc.q), o, wp);
  return r;
}
}  // namespace

TEST(DeadZoneClosure, SubcriticalApproachIsControlledAtTheBrinkAndMatchesCvode) {
  const SubcriticalComparison a = subcritical_dead_zone(150), b = subcritical_dead_zone(300);
  std::printf("subcritical dead zone: FV vs CVODE mean %.2e / %.2e, max %.2e / %.2e (n = 150 / 300); "
              "F_n %.3f (FV) vs %.3f N/m (CVODE)\n", a.mean, b.mean, a.max, b.max, b.fv.total, b.ode.total);
  EXPECT_LT(b.max, 0.01);
  EXPECT_LT(b.mean, 0.7 * a.mean);
  EXPECT_NEAR(b.fv.total, b.ode.total, 0.01 * b.ode.total);
  EXPECT_GT(b.fv.h1, 1.1 * 0.02);  // the backwater reaches S1: the flow there is thicker than uniform
}

TEST(OverflowableStep, InflowOverflowsTheStepStably) {
  const FrictionModel f;
  const double theta = 20 * deg, h_u = 0.02;
  const double I = *calib::uniform_flow_inertial_number(theta, f.law);
  const double u = velocity_from_inertial_number(I, h_u, f.grain_diameter, 9.81 * std::cos(theta), f.inertial);
  SolverConfig c;
  c.model.theta = theta;
  c.grid = {0.0, 0.8, 400};
  c.left = {BoundaryKind::inflow, h_u, h_u * u};
  ObstacleConfig o;
  o.kind = ObstacleKind::overflowable_step;
  o.height = h_u;
  o.x_wall = 0.6;
  o.step_width = 0.02;
  obstacle_apply(o, c);
  Solver s(c, std::vector<double>(400, h_u), std::vector<double>(400, h_u * u));
  RunOptions opt;
  opt.t_end = 3.0;
  const RunResult r = s.run(opt);
  EXPECT_LT(r.mass_error_max, 1e-13);
  // material has piled up in front of the step
  const auto h = s.depth();
  EXPECT_GT(h[295] + c.bed[295], 1.5 * h_u);
  WallForceParams wp;
  wp.x_section1 = 0.3;
  const WallForce F = wall_force_balance(c, h, s.discharge(), o, wp);
  EXPECT_TRUE(std::isfinite(F.total));
  EXPECT_GT(F.total, F.pressure);
}

TEST(AvalancheImpact, FiniteAvalancheHittingAWallGivesATimeHistory) {
  // A block released 0.5 m upstream of a tall wall (c) on a 30 deg slope with the paper's mu*(I).
  SolverConfig c;
  c.model.theta = 30 * deg;
  c.grid = {0.0, 1.0, 400};
  c.left.kind = BoundaryKind::wall;
  ObstacleConfig o;
  o.kind = ObstacleKind::reflective_wall;
  o.x_wall = 1.0;
  obstacle_apply(o, c);
  std::vector<double> h(400, 0.0), q(400, 0.0);
  for (std::size_t i = 40; i < 200; ++i) h[i] = 0.03;
  Solver s(c, h, q);
  RunOptions opt;
  opt.t_end = 2.0;
  const RunResult r = s.run(opt);
  EXPECT_LT(r.mass_error_max, 1e-13);
  EXPECT_LT(std::abs(r.mass_final - r.mass_initial) / r.mass_initial, 1e-13);  // closed box
  // no force before the front can have arrived (0.5 m at <= 3 m/s), a force after; only the numerical
  // precursor film of a first-order-at-fronts scheme (h ~ 1e-6 m) may touch the wall earlier
  double before = 0, peak = 0, t_peak = 0;
  for (std::size_t k = 0; k < r.wall_time.size(); ++k) {
    if (r.wall_time[k] < 0.15) before = std::max(before, std::abs(r.wall_force_right[k]));
    if (r.wall_force_right[k] > peak) { peak = r.wall_force_right[k]; t_peak = r.wall_time[k]; }
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(before, 1e-3 * peak);
  std::printf("avalanche: peak wall force %.4f m^3/s^2 (x rho) at t = %.3f s, final %.4f\n", peak, t_peak,
              r.wall_force_right.back());
  EXPECT_GT(t_peak, 0.15);
  // above theta_max material keeps sliding into the wall: the final force is at least the hydrostatic
  // force of the deposit resting against it
  const auto hn = s.depth();
  EXPECT_GE(r.wall_force_right.back(), 0.5 * c.model.k * c.model.g_cos() * hn.back() * hn.back() * 0.9);
}

TEST(AvalancheImpact, WallForceHistoryIsTheMomentumTheFlowLoses) {
  // A frictionless block sliding at 1 m/s on a horizontal bed between two walls: the only external
  // forces are the wall pressures, so the momentum change of the whole flow must equal the impulse of
  // the recorded wall forces, int (F_left - F_right) dt, step by step.
  SolverConfig c;
  c.model.theta = 0.0;
  c.grid = {0.0, 1.0, 400};
  c.friction.kind = FrictionKind::none;
  c.left.kind = BoundaryKind::wall;
  ObstacleConfig o;
  o.kind = ObstacleKind::reflective_wall;
  o.x_wall = 1.0;
  obstacle_apply(o, c);
  std::vector<double> h(400, 0.0), q(400, 0.0);
  for (std::size_t i = 80; i < 200; ++i) { h[i] = 0.05; q[i] = 0.05; }
  Solver s(c, h, q);
  double P0 = 0;
  for (double v : q) P0 += v * c.grid.dx();
  RunOptions opt;
  opt.t_end = 1.0;
  const RunResult r = s.run(opt);
  double impulse = 0, t_prev = 0, peak = 0;
  for (std::size_t k = 0; k < r.wall_time.size(); ++k) {
    impulse += (r.wall_time[k] - t_prev) * (r.wall_force_left[k] - r.wall_force_right[k]);
    t_prev = r.wall_time[k];
    peak = std::max(peak, r.wall_force_right[k]);
  }
  double P = 0;
  for (double v : s.discharge()) P += v * c.grid.dx();
  std::printf("impact: momentum change %.6e, wall impulse %.6e m^3/s (per rho); peak %.4e m^3/s^2\n", P - P0,
              impulse, peak);
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(P, 0.5 * P0);  // the wall has stopped / reflected most of it
  // Not to round-off: the front regularisations (film damping below h_thin, q = 0 below h_dry) remove a
  // little momentum at the fronts: measured 3.7e-4 P0 (7e-5 P0 with h_thin = 0). A wrong sign, factor or
  // face would be off by O(P0).
  EXPECT_NEAR(P - P0, impulse, 1e-3 * P0);
}

namespace {
double front_speed_max(double h_beta) {
  SolverConfig c;
  c.model.theta = 30 * deg;
  c.model.h_beta = h_beta;
  c.grid = {0.0, 1.0, 400};
  c.left.kind = c.right.kind = BoundaryKind::transmissive;
  std::vector<double> h(400, 0.0), q(400, 0.0);
  for (std::size_t i = 40; i < 200; ++i) h[i] = 0.03;
  Solver s(c, h, q);
  RunOptions opt;
  opt.t_end = 0.14;
  s.run(opt);
  const auto hn = s.depth(), qn = s.discharge();
  double u_max = 0;
  for (std::size_t i = 0; i < 400; ++i)
    if (hn[i] > 1e-5) u_max = std::max(u_max, qn[i] / hn[i]);
  return u_max;
}
}  // namespace

TEST(AvalancheImpact, ThinFrontsDoNotRunAway) {
  // Hard case h -> 0 at a front with beta = 5/4: with beta_eff -> 1 in thin layers the front speed stays
  // of the order of the Ritter tip speed 2 c0 = 1.0 m/s plus the slope's acceleration; with a constant
  // beta it grows by a factor of about beta per newly wetted cell.
  const double u_default = front_speed_max(1e-3), u_constant_beta = front_speed_max(0.0);
  std::printf("thin front: max speed %.3f m/s (beta_eff), %.3f m/s (constant beta)\n", u_default, u_constant_beta);
  EXPECT_LT(u_default, 2.5);
  EXPECT_GT(u_default, 0.8);
  EXPECT_GT(u_constant_beta, 1.5 * u_default);
}
