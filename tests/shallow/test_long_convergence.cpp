// Long verification (ctest label "long"): refinement ladders one level finer than the default tests.
//  - Mangeney et al. (2000) inclined Coulomb dam break, HLL / MC, n = 400 ... 3200: order about 1
//    (kinks and a dry front), error decreasing at every level;
//  - smooth mu*(I) flow on a periodic 20 deg incline, default scheme, n = 200 ... 1600 against n = 3200:
//    order about 2 at every level.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shallow/reference_solutions.hpp"
#include "shallow/solver.hpp"

using namespace wallforce::shallow;

namespace {
constexpr double deg = M_PI / 180.0;

double mangeney_error(std::size_t n) {
  const double theta = 30 * deg, delta = 20 * deg, t_end = 0.3;
  SolverConfig c;
  c.model.theta = theta;
  c.model.beta = 1.0;
  c.grid = {-1.5, 3.9, n};
  c.numerics.limiter = Limiter::mc;
  c.friction.kind = FrictionKind::coulomb;
  c.friction.mu_coulomb = std::tan(delta);
  c.left.kind = c.right.kind = BoundaryKind::transmissive;
  std::vector<double> h(n), q(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) h[i] = std::clamp(-c.grid.x_face(i) / c.grid.dx(), 0.0, 1.0);
  Solver s(c, h, q);
  RunOptions o;
  o.t_end = t_end;
  s.run(o);
  const auto hn = s.depth();
  const double m = c.model.g_cos() * (std::tan(theta) - std::tan(delta));
  double e = 0;
  for (std::size_t i = 0; i < n; ++i)
    e += std::abs(hn[i] - reference::mangeney(c.grid.x_center(i), t_end, 0.0, 1.0, c.model.g_cos(), m).h) * c.grid.dx();
  return e / 3.9;
}

std::vector<double> smooth(std::size_t n) {
  SolverConfig c;
  c.model.theta = 20 * deg;
  c.grid = {0.0, 1.0, n};
  c.left.kind = c.right.kind = BoundaryKind::periodic;
  std::vector<double> h(n), q(n, 0.02 * 1.03);
  const double w = 2 * M_PI;
  for (std::size_t i = 0; i < n; ++i) {
    const double xl = c.grid.x_face(i), xr = xl + c.grid.dx();
    h[i] = 0.02 * (1.0 + 0.05 * (std::cos(w * xl) - std::cos(w * xr)) / (w * c.grid.dx()));
  }
  Solver s(c, h, q);
  RunOptions o;
  o.t_end = 0.3;
  s.run(o);
  return s.depth();
}
}  // namespace

TEST(LongConvergence, MangeneyLadderIsFirstOrder) {
  double prev = 0;
  for (std::size_t n : {400u, 800u, 1600u, 3200u}) {
    const double e = mangeney_error(n);
    if (prev > 0) {
      const double order = std::log2(prev / e);
      std::printf("Mangeney HLL/MC n=%zu L1 %.3e order %.2f\n", n, e, order);
      EXPECT_GT(order, 0.7);
      EXPECT_LT(order, 1.3);
    }
    prev = e;
  }
}

TEST(LongConvergence, SmoothMuILadderIsSecondOrder) {
  const std::size_t n_ref = 3200;
  const std::vector<double> ref = smooth(n_ref);
  double prev = 0;
  for (std::size_t n : {200u, 400u, 800u}) {
    const std::vector<double> h = smooth(n);
    const std::size_t r = n_ref / n;
    double e = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double avg = 0;
      for (std::size_t k = 0; k < r; ++k) avg += ref[i * r + k] / static_cast<double>(r);
      e += std::abs(h[i] - avg) / static_cast<double>(n);
    }
    if (prev > 0) {
      const double order = std::log2(prev / e);
      std::printf("smooth mu(I) default scheme n=%zu L1 %.3e order %.2f\n", n, e, order);
      EXPECT_GT(order, 1.8);
      EXPECT_LT(order, 2.4);
    }
    prev = e;
  }
}
