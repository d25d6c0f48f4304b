// Measured convergence orders on smooth problems and mass conservation to round-off.
//  - frictionless periodic smooth wave (before shock formation): self-convergence order about 2;
//  - perturbed steady-uniform mu*(I) flow on a periodic incline (gravity, Eq. 3 friction, beta = 5/4,
//    Strang splitting): order about 2, which checks that the split step does not degrade the scheme;
//  - inflow/outflow mass ledger closes to round-off.
// Self-convergence: e(n) = || U_n - <U_2n> ||_1 with <.> the average onto the coarse grid; the
// observed order is log2(e(n) / e(2n)) (Roache 1998, Sec. 5.4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "shallow/solver.hpp"

using namespace wallforce::shallow;

namespace {
constexpr double deg = M_PI / 180.0;

struct SmoothCase {
  double theta = 0.0;
  FrictionKind friction = FrictionKind::none;
  double h_mean = 1.0, amplitude = 0.05, u0 = 0.5, t_end = 0.1, length = 1.0;
  Splitting splitting = Splitting::strang;
  TimeIntegrator integrator = TimeIntegrator::ssp_rk2;
  Limiter limiter = Limiter::van_leer;
  FluxKind flux = FluxKind::hll;
  double cfl = NumericsConfig{}.cfl;
};

std::vector<double> run_smooth(const SmoothCase& cs, std::size_t n) {
  SolverConfig c;
  c.model.theta = cs.theta;
  c.grid = {0.0, cs.length, n};
  c.friction.kind = cs.friction;
  c.numerics.splitting = cs.splitting;
  c.numerics.integrator = cs.integrator;
  c.numerics.limiter = cs.limiter;
  c.numerics.flux = cs.flux;
  c.numerics.cfl = cs.cfl;
  c.left.kind = c.right.kind = BoundaryKind::periodic;
  std::vector<double> h(n), q(n);
  const double w = 2 * M_PI / cs.length;
  for (std::size_t i = 0; i < n; ++i) {
    // exact cell averages of h = h_mean (1 + a sin(w x)); q = h_mean u0 uniform
    const double xl = c.grid.x_face(i), xr = xl + c.grid.dx();
    h[i] = cs.h_mean * (1.0 + cs.amplitude * (std::cos(w * xl) - std::cos(w * xr)) / (w * c.grid.dx()));
    q[i] = cs.h_mean * cs.u0;
  }
  Solver s(c, h, q);
  RunOptions o;
  o.t_end = cs.t_end;
  const RunResult r = s.run(o);
  EXPECT_LT(std::abs(r.mass_final - r.mass_initial) / r.mass_initial, 1e-13);
  return s.depth();
}

double self_error(const SmoothCase& cs, std::size_t n) {
  const auto coarse = run_smooth(cs, n), fine = run_smooth(cs, 2 * n);
  double e = 0;
  for (std::size_t i = 0; i < n; ++i) e += std::abs(coarse[i] - 0.5 * (fine[2 * i] + fine[2 * i + 1]));
  return e / static_cast<double>(n);
}

double order(const SmoothCase& cs, std::size_t n) { return std::log2(self_error(cs, n) / self_error(cs, 2 * n)); }

SmoothCase granular_case() {
  SmoothCase cs;
  cs.theta = 20 * deg;
  cs.friction = FrictionKind::mu_i_law;  // paper Eq. (3), d = 1 mm
  cs.h_mean = 0.02;
  cs.u0 = 1.03;  // close to the uniform-flow speed at h = 20 d
  cs.t_end = 0.3;
  return cs;
}
}  // namespace

TEST(Convergence, SmoothFrictionlessWaveIsSecondOrder) {
  for (Limiter l : {Limiter::van_leer, Limiter::mc}) {
    SmoothCase cs;
    cs.limiter = l;
    const double p = order(cs, 100);
    std::printf("smooth frictionless limiter %d: self-convergence order %.2f (n = 100/200/400)\n", int(l), p);
    EXPECT_GT(p, 1.8) << int(l);
    EXPECT_LT(p, 2.4) << int(l);
  }
}

TEST(Convergence, FirstOrderSchemeIsFirstOrder) {
  // The measurement distinguishes orders: Godunov (no reconstruction) gives about 1.
  SmoothCase cs;
  cs.limiter = Limiter::first_order;
  const double p = order(cs, 100);
  std::printf("smooth frictionless first order: self-convergence order %.2f\n", p);
  EXPECT_GT(p, 0.8);
  EXPECT_LT(p, 1.2);
}

TEST(Convergence, MuIFrictionWithStrangSplittingIsSecondOrder) {
  SmoothCase cs = granular_case();
  const double p = order(cs, 100);
  std::printf("smooth mu(I) Strang: self-convergence order %.2f (n = 100/200/400)\n", p);
  EXPECT_GT(p, 1.8);
  EXPECT_LT(p, 2.4);
}

TEST(Convergence, MusclHancockAtCfl09IsSecondOrderOnTheSmoothProblems) {
  // The one-stage predictor-corrector at 2.25 times the SSP-RK2 step: the same orders on the smooth
  // frictionless wave (both limiters) and on the mu*(I) flow with Strang splitting. Measured from n = 200:
  // the observed order is pre-asymptotic, high on the coarse grids and falling towards 2 (van Leer 2.36 / 2.21 / 2.13, MC
  // 2.29 / 2.14 / 2.04, mu*(I) 2.55 / 2.30 / 2.29 from n = 100 / 200 / 400).
  for (Limiter l : {Limiter::van_leer, Limiter::mc}) {
    SmoothCase cs;
    cs.limiter = l;
    cs.integrator = TimeIntegrator::muscl_hancock;
    cs.cfl = 0.9;
    const double p = order(cs, 200);
    std::printf("smooth frictionless MUSCL-Hancock limiter %d: self-convergence order %.2f (n = 200/400/800)\n", int(l), p);
    EXPECT_GT(p, 1.8) << int(l);
    EXPECT_LT(p, 2.4) << int(l);
  }
  SmoothCase cs = granular_case();
  cs.integrator = TimeIntegrator::muscl_hancock;
  cs.cfl = 0.9;
  const double p = order(cs, 200);
  std::printf("smooth mu(I) Strang MUSCL-Hancock: self-convergence order %.2f (n = 200/400/800)\n", p);
  EXPECT_GT(p, 1.8);
  EXPECT_LT(p, 2.4);
}

TEST(Convergence, DeferredStrangHalfStepsAgreeWithSynchronisedSteps) {
  // run() merges each closing Strang half step into the next opening one; a loop of step() applies
  // both. The two are the same scheme up to S(a)S(b) - S(a + b), far below the discretisation error.
  const SmoothCase cs = granular_case();
  SolverConfig c;
  c.model.theta = cs.theta;
  c.grid = {0.0, cs.length, 100};
  c.friction.kind = cs.friction;
  c.numerics.limiter = cs.limiter;
  c.left.kind = c.right.kind = BoundaryKind::periodic;
  std::vector<double> h(100), q(100, cs.h_mean * cs.u0);
  for (std::size_t i = 0; i < 100; ++i) h[i] = cs.h_mean * (1.0 + cs.amplitude * std::sin(2 * M_PI * c.grid.x_center(i)));
  Solver fused(c, h, q), synced(c, h, q);
  RunOptions o;
  o.t_end = cs.t_end;
  const RunResult r = fused.run(o);
  std::size_t steps = 0;
  while (cs.t_end - synced.time() > 1e-12) {
    synced.step(cs.t_end - synced.time());
    ++steps;
  }
  EXPECT_EQ(steps, r.steps);
  const auto a = fused.depth(), b = synced.depth();
  double d = 0;
  for (std::size_t i = 0; i < 100; ++i) d = std::max(d, std::abs(a[i] - b[i]) / cs.h_mean);
  std::printf("deferred vs synchronised half steps: max rel. depth difference %.2e\n", d);
  EXPECT_LT(d, 1e-6);  // the scheme's own error here is ~ 4e-5 / h (Convergence tests)
}

TEST(MassConservation, InflowOutflowLedgerClosesToRoundOff) {
  SolverConfig c;
  c.model.theta = 20 * deg;
  c.grid = {0.0, 1.0, 200};
  c.left = {BoundaryKind::inflow, 0.03, 0.03 * 1.2};
  c.right.kind = BoundaryKind::transmissive;
  std::vector<double> h(200, 0.0), q(200, 0.0);
  for (std::size_t i = 0; i < 200; ++i) h[i] = c.grid.x_center(i) < 0.5 ? 0.02 : 0.0;
  Solver s(c, h, q);
  RunOptions o;
  o.t_end = 1.5;  // front leaves through the outflow
  const RunResult r = s.run(o);
  EXPECT_GT(r.mass_inflow, 0.01);
  EXPECT_LT(std::abs(r.mass_final - r.mass_initial - r.mass_inflow) / r.mass_final, 1e-13);
  EXPECT_LT(r.mass_error_max, 1e-13);
}
