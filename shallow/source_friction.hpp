#pragma once
// Friction split step: with h frozen, solve over dt
//   d_t u = -g' mu(I(|u|, h)) sign(u),   g' = g cos(theta),
// which can stop the flow but never reverse it. Trapezoidal (Crank-Nicolson) in u:
//   v = |u*| - dt g' (mu(I(|u*|)) + mu(I(v))) / 2,   v >= 0,
// f(v) = v - |u*| + dt g' (mu* + mu(I(v)))/2 is increasing when mu'(I) >= 0, so: if f(0) >= 0 the
// cell stops (v = 0), else the unique root in (0, |u*|) is found by safeguarded Newton. For Coulomb
// (mu constant) this is the exact solution v = max(|u*| - dt g' mu, 0). Second order in dt, so Strang
// splitting keeps the scheme second order. Cells with h <= h_dry are set to rest.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "shallow/friction_law.hpp"
#include "shallow/model_params.hpp"

namespace wallforce::shallow {

/// Fixed-for-run constants of the friction step.
struct FrictionStepParams {
  double g_cos = 9.81;
  double h_dry = 1e-10;
  double inertial_factor = 0.0;  // c d / sqrt(g'): I = inertial_factor * |u| / h^{3/2}
};

inline FrictionStepParams friction_step_params(const ModelParams& mp, const FrictionModel& fm) {
  FrictionStepParams p;
  p.g_cos = mp.g_cos();
  p.h_dry = mp.h_dry;
  p.inertial_factor = calib::inertial_number_factor(fm.inertial) * fm.grain_diameter / std::sqrt(p.g_cos);
  return p;
}

/// New speed |u| after friction over dt for one cell (h > 0, speed = |u*| >= 0).
template <FrictionKind K>
inline double source_friction_speed(double speed, double h, double dt, const FrictionModel& m,
                                    const FrictionStepParams& p) {
  if constexpr (K == FrictionKind::none) {
    return speed;
  } else if constexpr (K == FrictionKind::coulomb) {
    return std::max(speed - dt * p.g_cos * m.mu_coulomb, 0.0);
  } else {
    const double to_I = p.inertial_factor / (h * std::sqrt(h));
    const double half = 0.5 * dt * p.g_cos;
    const double mu_star = friction_mu_of<K>(to_I * speed, m);
    const double f0 = -speed + half * (mu_star + friction_mu_of<K>(0.0, m));
    if (f0 >= 0.0) return 0.0;
    double lo = 0.0, hi = speed;  // f(lo) < 0 < f(hi)
    double v = std::max(speed - 2.0 * half * mu_star, 0.0);
    for (int it = 0; it < 50; ++it) {
      const double I = to_I * v;
      const double f = v - speed + half * (mu_star + friction_mu_of<K>(I, m));
      if (f < 0.0) lo = v; else hi = v;
      const double df = 1.0 + half * friction_mu_derivative_of<K>(I, m) * to_I;
      const double next = v - f / df;
      // quadratic convergence: after an update below 1e-8 |u*| the remaining error is at round-off
      if (std::abs(next - v) <= 1e-8 * speed) { v = std::clamp(next, lo, hi); break; }
      // Newton left the bracket: bisect instead (f is monotone, the root stays bracketed)
      v = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
      if (hi - lo <= 4e-16 * speed) break;
    }
    return v;
  }
}

/// Apply the friction step to n contiguous cells.
template <FrictionKind K>
inline void source_friction(double* h, double* q, std::size_t n, double dt, const FrictionModel& m,
                            const FrictionStepParams& p) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!(h[i] > p.h_dry)) { q[i] = 0.0; continue; }
    if constexpr (K == FrictionKind::none) continue;
    const double u = q[i] / h[i];
    const double v = source_friction_speed<K>(std::abs(u), h[i], dt, m, p);
    q[i] = std::copysign(v, u) * h[i];
  }
}

inline void source_friction(double* h, double* q, std::size_t n, double dt, const FrictionModel& m,
                            const FrictionStepParams& p) {
  switch (m.kind) {
    case FrictionKind::none: source_friction<FrictionKind::none>(h, q, n, dt, m, p); break;
    case FrictionKind::coulomb: source_friction<FrictionKind::coulomb>(h, q, n, dt, m, p); break;
    case FrictionKind::mu_i_law: source_friction<FrictionKind::mu_i_law>(h, q, n, dt, m, p); break;
    case FrictionKind::mu_i_table: source_friction<FrictionKind::mu_i_table>(h, q, n, dt, m, p); break;
  }
}

}  // namespace wallforce::shallow
