#pragma once
// Exact reference solutions for verification (tests, work-precision benchmark); sources per function.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/root_bracketed.hpp"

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

/// Stoker (1957, Water Waves, Sec. 10.8) dam break over a wet, flat, frictionless bed: depth h_l on
/// x < x0 and h_r < h_l on x > x0 at rest (Toro 2001, Shock-Capturing Methods for Free-Surface Shallow
/// Flows, Sec. 10.3; Delestre et al. 2013, SWASHES Sec. 4.1.1), beta = 1, celerity c = sqrt(k g' h).
/// A left rarefaction joins (h_l, 0) to the middle state (h_m, u_m), a right shock joins that to (h_r, 0):
///   u_m = 2 (c_l - c_m)                                          (left Riemann invariant)
///   u_m = (h_m - h_r) sqrt(k g' (h_m + h_r) / (2 h_m h_r))       (Rankine-Hugoniot with u_r = 0)
/// h_m is the root of the difference on (h_r, h_l) (GSL Brent); the shock moves at s = h_m u_m / (h_m - h_r)
/// (mass jump). For xi = (x - x0)/t:
///   h = h_l                        xi <= -c_l
///   h = (2 c_l - xi)^2 / (9 k g')  -c_l < xi < u_m - c_m,   u = 2 (xi + c_l) / 3
///   h = h_m, u = u_m               u_m - c_m <= xi < s
///   h = h_r, u = 0                 xi >= s
struct StokerDamBreak {
  double h_left = 0.0, h_right = 0.0, kg = 0.0;
  double h_mid = 0.0, u_mid = 0.0;  // m, m/s: the state between the fan and the shock
  double c_left = 0.0, c_mid = 0.0;  // m/s
  double shock_speed = 0.0;          // m/s
  double fan_tail_speed() const { return u_mid - c_mid; }
};

inline StokerDamBreak stoker_dam_break(double h_left, double h_right, double kg) {
  if (!(h_right > 0.0 && h_left > h_right && kg > 0.0))
    throw std::invalid_argument("stoker: needs 0 < h_right < h_left and k g' > 0 (h_right = 0 is Ritter's dam break)");
  StokerDamBreak d;
  d.h_left = h_left;
  d.h_right = h_right;
  d.kg = kg;
  d.c_left = std::sqrt(kg * h_left);
  const auto jump = [&](double h) {
    return 2.0 * (d.c_left - std::sqrt(kg * h)) - (h - h_right) * std::sqrt(kg * (h + h_right) / (2.0 * h * h_right));
  };
  // jump(h_r) = 2 (c_l - c_r) > 0 and jump(h_l) < 0: one root between (the rarefaction side falls, the
  // shock side grows with h)
  const auto root = find_root_bracketed(jump, h_right, h_left, 1e-15 * h_left);
  if (!root) throw std::runtime_error("stoker: no middle depth found");
  d.h_mid = root->x;
  d.c_mid = std::sqrt(kg * d.h_mid);
  d.u_mid = 2.0 * (d.c_left - d.c_mid);
  d.shock_speed = d.h_mid * d.u_mid / (d.h_mid - h_right);
  return d;
}

inline HU stoker(const StokerDamBreak& d, double x, double t, double x0) {
  const double xi = (x - x0) / t;
  if (xi <= -d.c_left) return {d.h_left, 0.0};
  if (xi < d.fan_tail_speed()) return {(2.0 * d.c_left - xi) * (2.0 * d.c_left - xi) / (9.0 * d.kg), 2.0 * (xi + d.c_left) / 3.0};
  if (xi < d.shock_speed) return {d.h_mid, d.u_mid};
  return {d.h_right, 0.0};
}

/// Mean of the exact depth over [xa, xb] at time t, integrated piece by piece: exact on the constant
/// states and on the fan, whose antiderivative in xi is -(2 c_l - xi)^3 / (27 k g').
inline double stoker_cell_average(const StokerDamBreak& d, double xa, double xb, double t, double x0) {
  const double a = (xa - x0) / t, b = (xb - x0) / t;
  const double tail = d.fan_tail_speed();
  const auto overlap = [&](double lo, double hi) { return std::max(0.0, std::min(b, hi) - std::max(a, lo)); };
  const auto fan = [&](double xi) { return -std::pow(2.0 * d.c_left - xi, 3) / (27.0 * d.kg); };
  double integral = d.h_left * overlap(-INFINITY, -d.c_left) + d.h_mid * overlap(tail, d.shock_speed) +
                    d.h_right * overlap(d.shock_speed, INFINITY);
  const double fa = std::clamp(a, -d.c_left, tail), fb = std::clamp(b, -d.c_left, tail);
  integral += fan(fb) - fan(fa);
  return integral / (b - a);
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
