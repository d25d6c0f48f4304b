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

TEST(ReferenceSolutions, StokerMiddleStateIsSwashesAndMeetsBothJumpConditions) {
  // The case: h_l = 3 m, h_r = 1 m, g = 9.81, flat. SWASHES (Delestre et al. 2013, Sec. 4.1.1)
  // writes the middle celerity as the root of a polynomial instead of our pair of wave relations:
  //   -8 g h_r c_m^2 (sqrt(g h_l) - c_m)^2 + (c_m^2 - g h_r)^2 (c_m^2 + g h_r) = 0
  // so h_m must be a root of it too (to the root finder's 1e-15 h_l; the polynomial's scale is g^3 h^3).
  const double g = 9.81, hl = 3.0, hr = 1.0;
  const StokerDamBreak d = stoker_dam_break(hl, hr, g);
  const double cm = std::sqrt(g * d.h_mid);
  const double poly = -8.0 * g * hr * cm * cm * std::pow(std::sqrt(g * hl) - cm, 2) +
                      std::pow(cm * cm - g * hr, 2) * (cm * cm + g * hr);
  EXPECT_NEAR(poly / std::pow(g * hl, 3), 0.0, 1e-12);
  EXPECT_NEAR(d.h_mid, 1.84858, 1e-5);  // the polynomial's root by bisection, independently (by hand)
  // Rankine-Hugoniot at the shock (u_r = 0): mass s (h_m - h_r) = h_m u_m, momentum
  // s h_m u_m = h_m u_m^2 + g (h_m^2 - h_r^2) / 2.
  const double s = d.shock_speed, hm = d.h_mid, um = d.u_mid;
  EXPECT_NEAR(s * (hm - hr), hm * um, 1e-12 * hm * um);
  EXPECT_NEAR(s * hm * um, hm * um * um + 0.5 * g * (hm * hm - hr * hr), 1e-11 * g * hm * hm);
  // The fan is continuous at its tail (it ends on the middle state) and solves the equations inside.
  const double t = 0.5, x0 = 0.0;
  const double tail = (um - cm) * t;
  EXPECT_NEAR(stoker(d, tail - 1e-12, t, x0).h, hm, 1e-9);
  EXPECT_NEAR(stoker(d, tail - 1e-12, t, x0).u, um, 1e-9);
  // (residuals() takes the file's k g' = kg)
  const StokerDamBreak e = stoker_dam_break(hl, hr, kg);
  const auto f = [&](double x, double tt) { return stoker(e, x, tt, x0); };
  for (double xi : {-0.9 * e.c_left, -0.5 * e.c_left, 0.5 * (e.fan_tail_speed() - e.c_left)}) {
    const auto [mass, momentum] = residuals(f, x0 + xi * t, t, 0.0);
    EXPECT_NEAR(mass, 0.0, 1e-5) << xi;
    EXPECT_NEAR(momentum, 0.0, 1e-4) << xi;
  }
}

TEST(ReferenceSolutions, StokerProfileConservesMassAndItsCellAveragesIntegrateIt) {
  // With all waves inside [-5, 5] m the exact profile holds the initial mass 3 * 5 + 1 * 5 = 20 m^2; the
  // cell averages (analytic on the fan) against a 2000-point midpoint rule of the pointwise solution in
  // each cell, whose error is below 1e-9 on the fan (h'' dx^2 / 24 / 2000^2 with h'' = 2/(9 g t^2)) and at
  // most the jump times one sub-cell, 0.85 m / 2000, in the cell that holds the shock.
  const double g = 9.81, t = 0.5, x0 = 0.0;
  const StokerDamBreak d = stoker_dam_break(3.0, 1.0, g);
  const int n = 50;
  const double a = -5.0, dx = 10.0 / n;
  double mass = 0.0, worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double xa = a + i * dx, avg = stoker_cell_average(d, xa, xa + dx, t, x0);
    mass += avg * dx;
    double mid = 0.0;
    for (int k = 0; k < 2000; ++k) mid += stoker(d, xa + (k + 0.5) / 2000.0 * dx, t, x0).h / 2000.0;
    worst = std::max(worst, std::abs(avg - mid));
  }
  EXPECT_NEAR(mass, 20.0, 1e-12);
  EXPECT_LT(worst, (d.h_mid - 1.0) / 2000.0 + 1e-9);
  // A wrong middle state (here: h_m 1 % high) breaks the mass balance by far more than round-off.
  StokerDamBreak wrong = d;
  wrong.h_mid *= 1.01;
  double wrong_mass = 0.0;
  for (int i = 0; i < n; ++i) wrong_mass += stoker_cell_average(wrong, a + i * dx, a + (i + 1) * dx, t, x0) * dx;
  EXPECT_GT(std::abs(wrong_mass - 20.0), 1e-3);
}

}  // namespace
}  // namespace wallforce::shallow::reference
