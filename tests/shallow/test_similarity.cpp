// Savage & Hutter (1989, J. Fluid Mech. 199, Sec. 5) parabolic-cap similarity solution of a finite mass
// sliding down a plane with Coulomb friction, for the model with a constant earth-pressure coefficient k
// and beta = 1. While the whole cap moves down-slope (u > 0 everywhere) the friction force is constant
// and, in the frame moving with the acceleration m = g cos(theta)(tan(theta) - tan(delta)), the flow is
// the frictionless parabolic solution
//   h = H(t) (1 - (xi / L(t))^2),  u = m t + xi L'/L,  xi = x - x0 - m t^2/2,
//   H L = H0 L0 (mass),  L'' = 2 k g' H0 L0 / L^2,  L(0) = L0, L'(0) = 0.
// The condition u > 0 holds for all t when m > 2 k g' H0 / L0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shallow/reference_solutions.hpp"
#include "shallow/solver.hpp"

using namespace wallforce::shallow;
namespace ref = wallforce::shallow::reference;

namespace {
constexpr double deg = M_PI / 180.0;

struct Cap {
  double theta = 35 * deg, delta = 25 * deg, k = 1.0, H0 = 0.05, L0 = 1.0, x0 = 0.0, t_end = 0.5;
};

/// L1 depth error against the similarity solution (spreading = false: against a rigidly sliding cap).
double cap_error(const Cap& cap, std::size_t n, Limiter lim, bool spreading = true) {
  SolverConfig c;
  c.model.theta = cap.theta;
  c.model.beta = 1.0;
  c.model.k = cap.k;
  c.grid = {-1.5, 3.5, n};
  c.numerics.limiter = lim;
  c.friction.kind = FrictionKind::coulomb;
  c.friction.mu_coulomb = std::tan(cap.delta);
  c.left.kind = c.right.kind = BoundaryKind::transmissive;
  std::vector<double> h(n), q(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {  // exact cell averages of the parabola
    auto prim = [&](double x) {
      const double s = std::clamp((x - cap.x0) / cap.L0, -1.0, 1.0);
      return cap.H0 * cap.L0 * (s - s * s * s / 3.0);
    };
    h[i] = (prim(c.grid.x_face(i) + c.grid.dx()) - prim(c.grid.x_face(i))) / c.grid.dx();
  }
  Solver s(c, h, q);
  RunOptions o;
  o.t_end = cap.t_end;
  const RunResult r = s.run(o);
  EXPECT_LT(std::abs(r.mass_final - r.mass_initial) / r.mass_initial, 1e-13);
  const double kg = cap.k * c.model.g_cos();
  const double m = c.model.g_cos() * (std::tan(cap.theta) - std::tan(cap.delta));
  const double L = spreading ? ref::parabolic_cap_half_length(cap.L0, cap.H0, kg, cap.t_end).first : cap.L0;
  const double H = cap.H0 * cap.L0 / L, xc = cap.x0 + 0.5 * m * cap.t_end * cap.t_end;
  const auto hn = s.depth();
  double e = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = (c.grid.x_center(i) - xc) / L;
    const double exact = std::abs(xi) < 1.0 ? H * (1.0 - xi * xi) : 0.0;
    e += std::abs(hn[i] - exact) * c.grid.dx();
  }
  return e / (cap.H0 * cap.L0);
}
}  // namespace

TEST(SimilaritySavageHutter, ParabolicCapSlidesAndSpreadsAsPredicted) {
  const Cap cap;
  // the similarity solution applies (whole cap moving down-slope)
  ASSERT_GT(9.81 * std::cos(cap.theta) * (std::tan(cap.theta) - std::tan(cap.delta)),
            2 * cap.k * 9.81 * std::cos(cap.theta) * cap.H0 / cap.L0);
  const double e1 = cap_error(cap, 250, Limiter::van_leer);
  const double e2 = cap_error(cap, 500, Limiter::van_leer);
  std::printf("Savage-Hutter cap: L1 n=250 %.3e, n=500 %.3e, order %.2f\n", e1, e2, std::log2(e1 / e2));
  EXPECT_LT(e2, 5e-3);
  EXPECT_GT(std::log2(e1 / e2), 1.0);  // smooth inside, kinks at both edges
}

TEST(SimilaritySavageHutter, ErrorNormSeesTheSpreading) {
  // Guard: the same run measured against a rigidly sliding cap (no spreading) is far off.
  const Cap cap;
  const double e = cap_error(cap, 500, Limiter::van_leer);
  const double e_rigid = cap_error(cap, 500, Limiter::van_leer, false);
  EXPECT_GT(e_rigid, 4.0 * e);
}
