// The exact solutions every verification case measures against (shallow/reference_solutions.hpp) get
// tests of their own (issue 21, item 7): each must satisfy the equations it claims to solve, checked
// here by means independent of how it is written — finite-difference residuals of the conservation laws,
// mass balances integrated numerically, a first integral, and a known limit.
#include <gtest/gtest.h>

#include <cmath>

#include "shallow/reference_solutions.hpp"

namespace wallforce::shallow::reference {
namespace {

constexpr double kg = 9.81 * 0.9;  // k g cos(theta) of some slope; any positive value

// Residuals of h_t + (h u)_x = 0 and (h u)_t + (h u^2 + kg h^2 / 2)_x = source h, by centred differences at
// (x, t) inside the smooth part of a solution `f(x, t)`.
template <class F>
std::pair<double, double> residuals(F f, double x, double t, double source) {
  const double e = 1e-6;
  const auto q = [&](double xx, double tt) { const HU s = f(xx, tt); return s.h * s.u; };
  const auto flux = [&](double xx, double tt) { const HU s = f(xx, tt); return s.h * s.u * s.u + 0.5 * kg * s.h * s.h; };
  const double mass = (f(x, t + e).h - f(x, t - e).h) / (2 * e) + (q(x + e, t) - q(x - e, t)) / (2 * e);
  const double momentum = (q(x, t + e) - q(x, t - e)) / (2 * e) + (flux(x + e, t) - flux(x - e, t)) / (2 * e) -
                          source * f(x, t).h;
  return {mass, momentum};
}

TEST(ReferenceSolutions, RitterSolvesTheShallowEquationsAndConservesMass) {
  const double h0 = 0.5, x0 = 1.0, t = 0.3, c0 = std::sqrt(kg * h0);
  const auto f = [&](double x, double tt) { return ritter(x, tt, x0, h0, kg); };
  for (double xi : {-0.8 * c0, -0.2 * c0, 0.5 * c0, 1.7 * c0}) {  // inside the fan
    const auto [mass, momentum] = residuals(f, x0 + xi * t, t, 0.0);
    EXPECT_NEAR(mass, 0.0, 1e-6) << xi;
    EXPECT_NEAR(momentum, 0.0, 1e-5) << xi;
  }
  // At the dam site the depth is 4 h0 / 9 and the velocity 2 c0 / 3 (Stoker 1957, Sec. 10.7).
  EXPECT_NEAR(ritter(x0, t, x0, h0, kg).h, 4.0 * h0 / 9.0, 1e-12);
  EXPECT_NEAR(ritter(x0, t, x0, h0, kg).u, 2.0 * c0 / 3.0, 1e-12);
  // What left the reservoir is in the fan: integral of (h - h0) over [x0 - c0 t, x0] + integral of h
  // over [x0, x0 + 2 c0 t] = 0 (midpoint rule, 2e5 cells).
  double balance = 0.0;
  const int n = 200000;
  const double a = x0 - 1.5 * c0 * t, b = x0 + 2.5 * c0 * t, dx = (b - a) / n;
  for (int i = 0; i < n; ++i) {
    const double x = a + (i + 0.5) * dx;
    balance += (ritter(x, t, x0, h0, kg).h - (x < x0 ? h0 : 0.0)) * dx;
  }
  EXPECT_NEAR(balance / (h0 * c0 * t), 0.0, 1e-8);
}

TEST(ReferenceSolutions, MangeneySolvesTheEquationsWithItsConstantAcceleration) {
  const double h0 = 0.5, x0 = 0.0, t = 0.25, m = 1.3, c0 = std::sqrt(kg * h0);
  const auto f = [&](double x, double tt) { return mangeney(x, tt, x0, h0, kg, m); };
  for (double xi : {-0.7 * c0, 0.1 * c0, 1.5 * c0}) {  // inside the moving fan
    const auto [mass, momentum] = residuals(f, x0 + 0.5 * m * t * t + xi * t, t, m);
    EXPECT_NEAR(mass, 0.0, 1e-6) << xi;
    EXPECT_NEAR(momentum, 0.0, 1e-5) << xi;
  }
  // With no acceleration it is Ritter's fan.
  EXPECT_EQ(mangeney(0.3, t, x0, h0, kg, 0.0).h, ritter(0.3, t, x0, h0, kg).h);
}

TEST(ReferenceSolutions, ParabolicCapKeepsTheFirstIntegralOfItsSpreading) {
  // L'' = 2 kg H0 L0 / L^2 has the first integral L'^2 = 4 kg H0 L0 (1/L0 - 1/L).
  const double L0 = 0.4, H0 = 0.1;
  for (double t : {0.1, 0.5, 2.0}) {
    const auto [L, V] = parabolic_cap_half_length(L0, H0, kg, t);
    EXPECT_GT(L, L0);
    EXPECT_NEAR(V * V / (4.0 * kg * H0 * L0 * (1.0 / L0 - 1.0 / L)), 1.0, 1e-9) << t;
  }
  // Early on L = L0 + a t^2 / 2 with a = 2 kg H0 / L0; the next order, from L0/L < 1, is a relative
  // -a t^2 / (6 L0) = -1.8e-6 at t = 1 ms.
  const double t = 1e-3;
  EXPECT_NEAR(parabolic_cap_half_length(L0, H0, kg, t).first - L0, kg * H0 * t * t / L0, 1e-5 * kg * H0 * t * t / L0);
}

TEST(ReferenceSolutions, AWeakReflectedBoreIsTheAcousticReflection) {
  // A weak bore moves at about -c0 and raises the depth by h0 u0 / c0 (linear reflection of the stream by
  // the wall); the relative correction is of order u0 / c0.
  const double h0 = 0.2, c0 = std::sqrt(kg * h0);
  for (double u0 : {1e-3 * c0, 1e-2 * c0}) {
    const double h1 = reflected_bore_depth(h0, u0, 1.0, kg);
    EXPECT_NEAR((h1 - h0) / (h0 * u0 / c0), 1.0, 2.0 * u0 / c0) << u0;
    const double s = -h0 * u0 / (h1 - h0);
    EXPECT_NEAR(s / -c0, 1.0, 2.0 * u0 / c0) << u0;
  }
  // A strong bore satisfies both jump conditions (mass, momentum with beta) to round-off.
  const double u0 = 2.0 * c0, beta = 1.25, h1 = reflected_bore_depth(h0, u0, beta, kg), q0 = h0 * u0;
  const double s = -q0 / (h1 - h0);
  EXPECT_NEAR(s * (0.0 - q0), 0.5 * kg * h1 * h1 - (beta * q0 * u0 + 0.5 * kg * h0 * h0), 1e-9 * kg * h1 * h1);
}

}  // namespace
}  // namespace wallforce::shallow::reference
