// IMEX (ARKODE ARK3(2)4L[2]SA) friction alternative against the split solver on a smooth flowing
// problem: perturbed steady-uniform mu*(I) flow on a periodic 20 deg incline (no material at rest, where
// the regularised IMEX friction does not apply). Both converge to the same solution; the periodic scene
// conserves mass to round-off in both.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "shallow/imex_arkode.hpp"

using namespace wallforce::shallow;

namespace {
SolverConfig periodic_granular(std::size_t n, std::vector<double>& h, std::vector<double>& q) {
  SolverConfig c;
  c.model.theta = 20 * M_PI / 180;
  c.grid = {0.0, 1.0, n};
  c.numerics.limiter = Limiter::van_leer;
  c.left.kind = c.right.kind = BoundaryKind::periodic;
  h.resize(n);
  q.assign(n, 0.02 * 1.03);
  const double w = 2 * M_PI;
  for (std::size_t i = 0; i < n; ++i) {
    const double xl = c.grid.x_face(i), xr = xl + c.grid.dx();
    h[i] = 0.02 * (1.0 + 0.05 * (std::cos(w * xl) - std::cos(w * xr)) / (w * c.grid.dx()));
  }
  return c;
}

std::vector<double> coarsen(const std::vector<double>& fine, std::size_t n) {
  const std::size_t r = fine.size() / n;
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < fine.size(); ++i) out[i / r] += fine[i] / static_cast<double>(r);
  return out;
}

double l1(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e += std::abs(a[i] - b[i]);
  return e / static_cast<double>(a.size());
}
}  // namespace

TEST(ImexArkode, AgreesWithSplitSolverOnSmoothFlowingProblem) {
  const double t_end = 0.3;
  std::vector<double> h, q;
  const SolverConfig ref_cfg = periodic_granular(400, h, q);
  Solver ref(ref_cfg, h, q);
  RunOptions o;
  o.t_end = t_end;
  ref.run(o);
  const std::vector<double> h_ref = coarsen(ref.depth(), 100);

  const SolverConfig c = periodic_granular(100, h, q);
  Solver split(c, h, q);
  split.run(o);
  const ImexResult imex = imex_arkode_run(c, h, q, t_end);
  const double e_split = l1(split.depth(), h_ref), e_imex = l1(imex.h, h_ref);
  std::printf("smooth granular n=100: L1 error split %.3e, IMEX %.3e (vs n=400 split reference); IMEX %zu steps, "
              "%ld Newton iterations\n", e_split, e_imex, imex.steps, imex.newton_iterations);
  EXPECT_LT(e_imex, 3.0 * e_split);
  EXPECT_GT(imex.newton_iterations, 0);
  EXPECT_LT(std::abs(imex.mass_final - imex.mass_initial) / imex.mass_initial, 1e-13);
  // the comparison discriminates: the initial state is far from both
  EXPECT_GT(l1(h, h_ref), 10.0 * e_imex);
}
