// Steady uniform mu*(I) flow (Faug et al. 2009, Eq. 3 with tan(theta) = mu*(I); I from Eq. 1):
//  - the FV solver preserves it to round-off;
//  - from a perturbed inflow depth (same discharge) the flow relaxes to it downstream, and the FV
//    steady state agrees with the CVODE backwater profile (Eq. 4), to second order in dx;
//  - the CVODE path stops at the critical point and reproduces the uniform depth as its fixed point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/inertial_number.hpp"
#include "calib/rheology_law.hpp"
#include "shallow/solver.hpp"
#include "shallow/steady_profile_cvode.hpp"

using namespace wallforce::shallow;
namespace calib = wallforce::calib;

namespace {
constexpr double deg = M_PI / 180.0;

struct Uniform {
  double theta = 20 * deg, h = 0.02, u = 0.0, q = 0.0;
};

Uniform uniform_flow(const FrictionModel& f, double theta, double h) {
  Uniform s;
  s.theta = theta;
  s.h = h;
  const double I = *calib::uniform_flow_inertial_number(theta, f.law);
  s.u = velocity_from_inertial_number(I, h, f.grain_diameter, 9.81 * std::cos(theta), f.inertial);
  s.q = s.h * s.u;
  return s;
}

SolverConfig channel(const Uniform& uf, double h_in, std::size_t n, double length, FrictionKind kind) {
  SolverConfig c;
  c.model.theta = uf.theta;
  c.grid = {0.0, length, n};
  c.friction.kind = kind;
  if (kind == FrictionKind::mu_i_table) c.friction.table = FrictionTable::from_law(c.friction.law, 10.0);
  c.left = {BoundaryKind::inflow, h_in, uf.q};
  c.right.kind = BoundaryKind::transmissive;
  return c;
}
}  // namespace

TEST(UniformFlow, SteadyUniformMuIFlowIsPreservedToRoundOff) {
  for (double theta : {15 * deg, 20 * deg, 23 * deg}) {
    const Uniform uf = uniform_flow(FrictionModel{}, theta, 0.02);
    const SolverConfig c = channel(uf, uf.h, 200, 1.0, FrictionKind::mu_i_law);
    Solver s(c, std::vector<double>(200, uf.h), std::vector<double>(200, uf.q));
    RunOptions o;
    o.t_end = 1.0;
    s.run(o);
    const auto h = s.depth(), q = s.discharge();
    for (std::size_t i = 0; i < 200; ++i) {
      // round-off level: at 23 deg the defect saturates at 2e-13 (same after 1 s and 4 s)
      ASSERT_NEAR(h[i], uf.h, 1e-12 * uf.h) << i;
      ASSERT_NEAR(q[i], uf.q, 1e-12 * uf.q) << i;
    }
  }
}

namespace {
SteadyProfile cvode_profile(const Uniform& uf, double h_in, double length, const std::vector<double>& x) {
  SteadyProfileConfig pc;
  pc.model.theta = uf.theta;
  pc.q = uf.q;
  pc.h_start = h_in;
  pc.x_start = 0.0;
  pc.x_end = length;
  pc.x_out = x;
  return steady_profile_cvode(pc);
}

/// FV steady state from a perturbed inflow; returns the mean of |h_FV - h_CVODE| / h_u over the cells
/// (the max sits in the first cell, where the boundary data are first order, and converges at order 1).
double fv_vs_cvode(std::size_t n, double* relax_residual = nullptr) {
  const Uniform uf = uniform_flow(FrictionModel{}, 20 * deg, 0.02);
  const double h_in = 1.3 * uf.h, length = 2.0;
  const SolverConfig c = channel(uf, h_in, n, length, FrictionKind::mu_i_law);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = c.grid.x_center(i);
  Solver s(c, std::vector<double>(n, uf.h), std::vector<double>(n, uf.q));
  RunOptions o;
  o.t_end = 6.0;  // several transit times (u ~ 1 m/s over 2 m)
  s.run(o);
  // The inflow state sits in the ghost cells, i.e. at x = -dx/2 for first-order boundary data:
  // the profile starts from the inflow face x = 0 with h_in.
  const SteadyProfile p = cvode_profile(uf, h_in, length, x);
  EXPECT_EQ(p.status, SteadyProfileStatus::complete);
  const auto h = s.depth();
  double e = 0;
  for (std::size_t i = 0; i < n; ++i) e += std::abs(h[i] - p.h[i]) / uf.h / static_cast<double>(n);
  if (relax_residual) *relax_residual = std::abs(h[n - 1] - uf.h) / uf.h;
  return e;
}
}  // namespace

TEST(UniformFlow, RelaxesToUniformFromPerturbedInflowAndMatchesCvodeProfile) {
  double residual = 0;
  const double e1 = fv_vs_cvode(100, &residual);
  const double e2 = fv_vs_cvode(200);
  std::printf("FV vs CVODE steady profile: mean rel. diff n=100 %.3e, n=200 %.3e, outlet residual %.3e\n", e1,
              e2, residual);
  EXPECT_LT(residual, 0.03);  // relaxed towards h_u (perturbation was 30 %)
  EXPECT_LT(e2, 5e-5);
  EXPECT_GT(std::log2(e1 / e2), 1.6);  // second order on this smooth steady state
}

TEST(SteadyProfileCvode, UniformDepthIsAFixedPointAndPerturbationsDecayDownstream) {
  const Uniform uf = uniform_flow(FrictionModel{}, 20 * deg, 0.02);
  const SteadyProfile same = cvode_profile(uf, uf.h, 1.0, {});
  ASSERT_EQ(same.status, SteadyProfileStatus::complete);
  for (double h : same.h) EXPECT_NEAR(h, uf.h, 1e-9 * uf.h);
  const SteadyProfile thick = cvode_profile(uf, 1.3 * uf.h, 2.0, {});
  ASSERT_EQ(thick.status, SteadyProfileStatus::complete);
  EXPECT_LT(std::abs(thick.h.back() - uf.h), 0.1 * std::abs(thick.h.front() - uf.h));
  // Slope formula: the backwater equation's numerator and denominator at a known state
  const FrictionModel f;
  ModelParams m;
  m.theta = uf.theta;
  const double h = 1.3 * uf.h, u = uf.q / h;
  const double I = inertial_number(u, h, f.grain_diameter, m.g_cos(), f.inertial);
  m.h_beta = 0.0;  // the paper's constant beta
  const double expected = (std::tan(m.theta) - calib::friction_mu(I, f.law)) / (1.0 - 1.25 * u * u / (m.g_cos() * h));
  EXPECT_NEAR(steady_profile_slope(h, uf.q, 0.0, m, f), expected, 1e-14);
}

TEST(SteadyProfileCvode, StopsAtTheCriticalPointOverARisingBed) {
  // Supercritical uniform flow onto an up-slope ramp (the dead-zone shape, db/dx = tan(6 deg)): the
  // flow thickens and slows until beta u^2 = k g' h; the integration must stop exactly there.
  const Uniform uf = uniform_flow(FrictionModel{}, 20 * deg, 0.02);
  SteadyProfileConfig pc;
  pc.model.theta = uf.theta;
  pc.q = uf.q;
  pc.h_start = uf.h;
  pc.x_start = 0.0;
  pc.x_end = 2.0;
  pc.bed_x = {0.0, 0.5, 2.0};
  pc.bed_b = {0.0, 0.0, 1.5 * std::tan(6 * deg)};
  const SteadyProfile p = steady_profile_cvode(pc);
  ASSERT_EQ(p.status, SteadyProfileStatus::critical_point);
  EXPECT_GT(p.x_stop, 0.5);
  EXPECT_LT(p.x_stop, 2.0);
  const double u = uf.q / p.h_stop;
  const BetaEffective b = beta_effective(p.h_stop, pc.model.beta, pc.model.h_beta);
  EXPECT_NEAR((b.value - b.h_derivative) * u * u / (pc.model.g_cos() * p.h_stop), 1.0, 1.1e-3);  // stop band
}
