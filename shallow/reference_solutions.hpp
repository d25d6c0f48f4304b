#pragma once
// Exact reference solutions for verification (tests, work-precision benchmark); sources per function.
#include <algorithm>
#include <cmath>
#include <utility>

namespace wallforce::shallow::reference {

struct HU {
  double h;
  double u;
};

/// Ritter (1892) dam break over a dry, flat, frictionless bed (Stoker 1957, Sec. 10.7; Delestre et al.,
/// Int. J. Numer. Meth. Fluids 72 (2013), SWASHES Sec. 4.1.2), with the pressure celerity
/// c0 = sqrt(k g cos(theta) h0) of the depth-averaged model (beta = 1): for xi = (x - x0)/t
///   h = h0                          xi <= -c0
///   h = (2 c0 - xi)^2 / (9 k g')    -c0 < xi < 2 c0,   u = 2 (xi + c0) / 3
///   h = 0                           xi >= 2 c0
inline HU ritter(double x, double t, double x0, double h0, double kg) {
  const double c0 = std::sqrt(kg * h0);
  const double xi = (x - x0) / t;
  if (xi <= -c0) return {h0, 0.0};
  if (xi >= 2.0 * c0) return {0.0, 0.0};
  return {(2.0 * c0 - xi) * (2.0 * c0 - xi) / (9.0 * kg), 2.0 * (xi + c0) / 3.0};
}

/// Mangeney, Heinrich & Roche, Pure Appl. Geophys. 157, 1081 (2000): dam break of an infinite
/// reservoir on a plane inclined at theta with Coulomb friction tan(delta) < tan(theta). In the frame
/// moving with the constant acceleration m = g cos(theta) (tan(theta) - tan(delta)) the flow is
/// Ritter's:  h = (2 c0 t - (x - x0) + m t^2 / 2)^2 / (9 g' t^2),
///            u = 2/3 ((x - x0 - m t^2/2)/t + c0) + m t   (Ritter velocity in the moving frame plus m t)
inline HU mangeney(double x, double t, double x0, double h0, double kg, double m) {
  const double shift = 0.5 * m * t * t;
  HU r = ritter(x - shift, t, x0, h0, kg);
  r.u += m * t;
  if (r.h == 0.0) r.u = 0.0;
  return r;
}

/// Savage & Hutter (1989, J. Fluid Mech. 199, Sec. 5) parabolic cap, beta = 1, constant k: in the frame
/// sliding with m = g'(tan(theta) - tan(delta)) the cap stays a parabola h = H (1 - (xi/L)^2) with
/// H L = H0 L0 and L'' = 2 k g' H0 L0 / L^2, L(0) = L0, L'(0) = 0 (valid while u > 0 everywhere, which
/// holds for m > 2 k g' H0 / L0). Returns {L(t), L'(t)} by RK4 (2000 steps: exact to 1e-12 here).
inline std::pair<double, double> parabolic_cap_half_length(double L0, double H0, double kg, double t) {
  double L = L0, V = 0.0;
  const int steps = 2000;
  const double dt = t / steps;
  auto acc = [&](double l) { return 2.0 * kg * H0 * L0 / (l * l); };
  for (int i = 0; i < steps; ++i) {
    const double k1l = V, k1v = acc(L);
    const double k2l = V + 0.5 * dt * k1v, k2v = acc(L + 0.5 * dt * k1l);
    const double k3l = V + 0.5 * dt * k2v, k3v = acc(L + 0.5 * dt * k2l);
    const double k4l = V + dt * k3v, k4v = acc(L + dt * k3l);
    L += dt / 6 * (k1l + 2 * k2l + 2 * k3l + k4l);
    V += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return {L, V};
}

/// Depth h1 behind a bore reflected by a wall (u1 = 0) from inflow (h0, u0), constant beta: mass
/// s (h1 - h0) = -q0 and momentum -s q0 = k g' h1^2/2 - beta q0 u0 - k g' h0^2/2 (Stoker 1957, Sec. 10.6,
/// for beta = k = 1) give k g' (h1^2 - h0^2)/2 - beta q0 u0 - q0^2/(h1 - h0) = 0, solved by bisection;
/// the bore moves at s = -q0 / (h1 - h0).
inline double reflected_bore_depth(double h0, double u0, double beta, double kg) {
  const double q0 = h0 * u0;
  auto f = [&](double h1) { return 0.5 * kg * (h1 * h1 - h0 * h0) - beta * q0 * u0 - q0 * q0 / (h1 - h0); };
  double lo = h0 * (1 + 1e-12), hi = 100 * h0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace wallforce::shallow::reference
