// Dam breaks against exact solutions: Ritter (flat, frictionless, dry bed) and Mangeney et al. (2000)
// (inclined plane with Coulomb friction). Checks the L1 depth error, its convergence order (about 1: the
// solution has kinks and a wet/dry front), mass conservation, positivity and the absence of overshoot
// at the front, for every flux.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shallow/reference_solutions.hpp"
#include "shallow/verification.hpp"
#include "shallow/solver.hpp"

using namespace wallforce::shallow;
namespace ref = wallforce::shallow::reference;

namespace {

struct Case {
  double theta = 0.0, delta = 0.0, k = 1.0, h0 = 1.0, x0 = 0.0, t_end = 0.15, x_left = -1.0, length = 2.4;
};

struct Outcome {
  double l1_error = 0.0;
  double h_min = 0.0, h_max = 0.0;
  double mass_error = 0.0;
  double mass_drift = 0.0;
};

/// Runs the case and measures it against the exact solution for friction angle delta_ref (< 0: cs.delta).
Outcome run_dam_break(const Case& cs, std::size_t n, FluxKind flux, Limiter lim,
                      TimeIntegrator ti = TimeIntegrator::ssp_rk2, double delta_ref = -1.0) {
  SolverConfig c;
  c.model.theta = cs.theta;
  c.model.beta = 1.0;
  c.model.k = cs.k;
  c.grid = {cs.x_left, cs.length, n};
  c.numerics.flux = flux;
  c.numerics.limiter = lim;
  c.numerics.integrator = ti;
  if (ti == TimeIntegrator::muscl_hancock) c.numerics.cfl = 0.9;  // its usual Courant number
  if (cs.delta > 0.0) {
    c.friction.kind = FrictionKind::coulomb;
    c.friction.mu_coulomb = std::tan(cs.delta);
  } else {
    c.friction.kind = FrictionKind::none;
  }
  c.left.kind = c.right.kind = BoundaryKind::transmissive;
  std::vector<double> h(n), q(n, 0.0);
  // cell averages of the step, so the initial mass is exact wherever the dam falls
  for (std::size_t i = 0; i < n; ++i) {
    const double wet = std::clamp((cs.x0 - c.grid.x_face(i)) / c.grid.dx(), 0.0, 1.0);
    h[i] = cs.h0 * wet;
  }
  Solver s(c, h, q);
  RunOptions o;
  o.t_end = cs.t_end;
  const RunResult r = s.run(o);
  const double kg = cs.k * c.model.g_cos();
  const double m = c.model.g_cos() * (std::tan(cs.theta) - std::tan(delta_ref < 0.0 ? cs.delta : delta_ref));
  Outcome out;
  const auto hn = s.depth();
  out.h_min = *std::min_element(hn.begin(), hn.end());
  out.h_max = *std::max_element(hn.begin(), hn.end());
  for (std::size_t i = 0; i < n; ++i) {
    const ref::HU e = ref::mangeney(c.grid.x_center(i), cs.t_end, cs.x0, cs.h0, kg, m);
    out.l1_error += std::abs(hn[i] - e.h) * c.grid.dx();
  }
  out.l1_error /= cs.h0 * cs.length;
  out.mass_error = r.mass_error_max;
  out.mass_drift = std::abs(r.mass_final - r.mass_initial - r.mass_inflow) / r.mass_initial;
  return out;
}

Case ritter_case() {
  Case c;
  c.k = 0.8;  // exercises the k g cos(theta) scaling of the celerity
  return c;
}

Case mangeney_case() {
  Case c;
  c.theta = 30.0 * M_PI / 180.0;
  c.delta = 20.0 * M_PI / 180.0;
  c.t_end = 0.3;
  c.x_left = -1.5;
  c.length = 3.9;
  return c;
}

}  // namespace

TEST(DamBreakRitter, ConvergesToExactSolutionForEveryFlux) {
  for (FluxKind f : {FluxKind::hll, FluxKind::hll_einfeldt, FluxKind::hllc, FluxKind::rusanov}) {
    const Outcome coarse = run_dam_break(ritter_case(), 200, f, Limiter::minmod);
    const Outcome fine = run_dam_break(ritter_case(), 400, f, Limiter::minmod);
    const double order = std::log2(coarse.l1_error / fine.l1_error);
    std::printf("Ritter flux %d: L1 n=200 %.3e, n=400 %.3e, order %.2f, mass drift %.1e\n", int(f), coarse.l1_error,
                fine.l1_error, order, fine.mass_drift);
    EXPECT_LT(fine.l1_error, 3e-3) << int(f);
    EXPECT_GT(order, 0.6) << int(f);
    EXPECT_GE(fine.h_min, 0.0);
    EXPECT_LE(fine.h_max, 1.0 + 1e-12);  // no overshoot
    EXPECT_LT(fine.mass_drift, 1e-13);
    EXPECT_LT(fine.mass_error, 1e-13);
  }
}

TEST(DamBreakMangeney, InclinedCoulombDamBreakMatchesTranslatedRitterFan) {
  for (Limiter l : {Limiter::minmod, Limiter::van_leer, Limiter::mc}) {
    const Outcome coarse = run_dam_break(mangeney_case(), 200, FluxKind::hll, l);
    const Outcome fine = run_dam_break(mangeney_case(), 400, FluxKind::hll, l);
    const double order = std::log2(coarse.l1_error / fine.l1_error);
    std::printf("Mangeney limiter %d: L1 n=200 %.3e, n=400 %.3e, order %.2f\n", int(l), coarse.l1_error,
                fine.l1_error, order);
    EXPECT_LT(fine.l1_error, 3e-3) << int(l);
    EXPECT_GT(order, 0.6) << int(l);
    EXPECT_GE(fine.h_min, 0.0);
    EXPECT_LT(fine.mass_drift, 1e-13);
  }
}

TEST(DamBreakMangeney, ReferenceDiscriminatesTheFrictionAngle) {
  // The comparison must be able to fail: the delta = 20 deg run measured against the fan of
  // delta = 25 deg (a different acceleration m) is an order of magnitude further off.
  const Case cs = mangeney_case();
  const Outcome right = run_dam_break(cs, 400, FluxKind::hll, Limiter::minmod);
  const Outcome wrong =
      run_dam_break(cs, 400, FluxKind::hll, Limiter::minmod, TimeIntegrator::ssp_rk2, 25.0 * M_PI / 180.0);
  EXPECT_GT(wrong.l1_error, 5.0 * right.l1_error);
}

TEST(DamBreakRitter, SspRk3MatchesSspRk2Accuracy) {
  const Outcome rk2 = run_dam_break(ritter_case(), 400, FluxKind::hll, Limiter::van_leer);
  const Outcome rk3 = run_dam_break(ritter_case(), 400, FluxKind::hll, Limiter::van_leer, TimeIntegrator::ssp_rk3);
  EXPECT_LT(rk3.l1_error, 1.2 * rk2.l1_error);
  EXPECT_GE(rk3.h_min, 0.0);
  EXPECT_LT(rk3.mass_drift, 1e-13);
}

TEST(DamBreak, MusclHancockAtCfl09KeepsPositivityAndTheAccuracyOfSspRk2) {
  // The one-stage scheme over a dry front (Ritter) and with the split Coulomb step (Mangeney): the depth
  // stays >= 0 (the predictor is skipped where it would make a face depth negative), mass to round-off,
  // first order as the kinks and the front dictate, and an error within 20 % of SSP-RK2's at CFL 0.4
  // (measured: Ritter 1.16e-3 vs 1.29e-3, Mangeney 9.3e-4 vs 8.6e-4 at 400 cells).
  for (const Case& cs : {ritter_case(), mangeney_case()}) {
    const Limiter l = cs.delta > 0.0 ? Limiter::van_leer : Limiter::minmod;
    const Outcome rk2 = run_dam_break(cs, 400, FluxKind::hll, l);
    const Outcome coarse = run_dam_break(cs, 200, FluxKind::hll, l, TimeIntegrator::muscl_hancock);
    const Outcome fine = run_dam_break(cs, 400, FluxKind::hll, l, TimeIntegrator::muscl_hancock);
    const double order = std::log2(coarse.l1_error / fine.l1_error);
    std::printf("MUSCL-Hancock dam break (delta %.0f deg): L1 n=200 %.3e, n=400 %.3e (SSP-RK2 %.3e), order %.2f\n",
                cs.delta * 180 / M_PI, coarse.l1_error, fine.l1_error, rk2.l1_error, order);
    EXPECT_LT(fine.l1_error, 1.2 * rk2.l1_error);
    EXPECT_GT(order, 0.8);
    EXPECT_GE(fine.h_min, 0.0);
    EXPECT_LE(fine.h_max, cs.h0 + 1e-12);
    EXPECT_LT(fine.mass_drift, 1e-13);
    EXPECT_LT(fine.mass_error, 1e-13);
  }
}

TEST(DamBreak, MusclHancockRedoesAStepThatWouldLeaveANegativeDepth) {
  // The Savage-Hutter cap with the film regularisation off and h_dry = 1e-12 m thins its edges towards
  // zero; at CFL 0.9 about half its steps leave a negative depth and are redone at half the dt (counted,
  // docs/shallow.md). Without the redo the run throws (h < 0); with it the answer is that of CFL 0.45,
  // where no step is redone (measured 1.533e-4 and 1.588e-4 at 500 cells).
  VerificationConfig v;
  v.kind = VerificationCase::parabolic_cap;
  v.theta = 35.0 * M_PI / 180.0;
  v.delta = 25.0 * M_PI / 180.0;
  v.h_thin = 0.0;
  v.h_dry = 1e-12;
  v.numerics.limiter = Limiter::van_leer;
  v.numerics.integrator = TimeIntegrator::muscl_hancock;
  v.cells = {500};
  v.numerics.cfl = 0.9;
  VerificationResult fast;
  ASSERT_NO_THROW(fast = verification_run(v));
  v.numerics.cfl = 0.45;
  const VerificationResult slow = verification_run(v);
  EXPECT_NEAR(fast.levels[0].error / slow.levels[0].error, 1.0, 0.1);
  EXPECT_LT(fast.levels[0].mass_error, 1e-13);
  // and the solver refuses a Courant number above its integrator's bound
  SolverConfig c;
  c.numerics.cfl = 0.9;
  EXPECT_THROW(Solver(c, std::vector<double>(100, 1.0), std::vector<double>(100, 0.0)), std::invalid_argument);
}
