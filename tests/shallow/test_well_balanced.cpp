// Lake at rest over a bed step (Audusse et al. 2004): u = 0, h + b = const must be preserved to
// round-off by every flux and limiter; and a pile on an incline below/above its friction angle.
#include <gtest/gtest.h>

#include <cmath>

#include "shallow/solver.hpp"

using namespace wallforce::shallow;

namespace {
SolverConfig lake_config(FluxKind flux, Limiter lim) {
  SolverConfig c;
  c.model.theta = 0.0;
  c.model.k = 1.0;
  c.model.beta = 1.25;
  c.grid = {0.0, 1.0, 100};
  c.numerics.flux = flux;
  c.numerics.limiter = lim;
  c.friction.kind = FrictionKind::none;
  c.left.kind = c.right.kind = BoundaryKind::wall;
  c.bed.resize(100);
  for (std::size_t i = 0; i < 100; ++i) {
    const double x = c.grid.x_center(i);
    c.bed[i] = (x > 0.4 && x < 0.6) ? 0.3 : 0.1 * std::sin(6 * x) * std::sin(6 * x);  // step + smooth bump
  }
  // a dry island: bed above the surface
  c.bed[80] = c.bed[81] = 1.2;
  return c;
}
}  // namespace

TEST(WellBalanced, LakeAtRestOverBedStepAllSchemes) {
  // every flux x limiter with SSP-RK2 at CFL 0.4 and with MUSCL-Hancock at 0.9 (its predictor included)
  for (auto [ti, cfl] : {std::pair{TimeIntegrator::ssp_rk2, 0.4}, std::pair{TimeIntegrator::muscl_hancock, 0.9}})
  for (FluxKind f : {FluxKind::hll, FluxKind::hll_einfeldt, FluxKind::hllc, FluxKind::rusanov}) {
    for (Limiter l : {Limiter::first_order, Limiter::minmod, Limiter::van_leer, Limiter::mc}) {
      SolverConfig c = lake_config(f, l);
      c.numerics.integrator = ti;
      c.numerics.cfl = cfl;
      std::vector<double> h(100), q(100, 0.0);
      for (std::size_t i = 0; i < 100; ++i) h[i] = std::max(0.0, 1.0 - c.bed[i]);
      Solver s(c, h, q);
      RunOptions o;
      o.t_end = 0.5;
      const RunResult r = s.run(o);
      EXPECT_GT(r.steps, 50u);
      const auto hn = s.depth(), qn = s.discharge();
      double dh = 0, dq = 0;
      for (std::size_t i = 0; i < 100; ++i) {
        dh = std::max(dh, std::abs(hn[i] - h[i]));
        dq = std::max(dq, std::abs(qn[i]));
      }
      EXPECT_LT(dh, 1e-13) << int(ti) << " " << int(f) << " " << int(l);
      EXPECT_LT(dq, 1e-13) << int(ti) << " " << int(f) << " " << int(l);
      EXPECT_LT(r.mass_error_max, 1e-14);
    }
  }
}

TEST(WellBalanced, PerturbedLakeMoves) {
  // Guard that the measurement above can see motion: a free surface that is not flat must move.
  SolverConfig c = lake_config(FluxKind::hll, Limiter::minmod);
  std::vector<double> h(100), q(100, 0.0);
  for (std::size_t i = 0; i < 100; ++i) h[i] = std::max(0.0, 1.0 + 1e-6 * (i < 50) - c.bed[i]);
  Solver s(c, h, q);
  RunOptions o;
  o.t_end = 0.1;
  s.run(o);
  double dq = 0;
  for (double v : s.discharge()) dq = std::max(dq, std::abs(v));
  EXPECT_GT(dq, 1e-9);
}
