#pragma once
// Source split step: gravity along the slope and basal friction, with h frozen, over dt:
//   d_t u = g' (tan(theta) - mu(I(|u|, h)) sign(u)),   g' = g cos(theta),
// with the Coulomb set-valued sign at u = 0 (material at rest stays while |tan(theta)| <= mu(0)).
// Trapezoidal (Crank-Nicolson) in u:
//   v = w - dt g' mu(I(|v|)) sign(v) / 2,   w = u + dt g' (tan(theta) - mu(I(|u|)) sign(u) / 2).
// If |w| <= dt g' mu(0) / 2 the cell stops (v = 0); otherwise v has the sign of w and |v| is the unique
// root of |v| + dt g' mu(I(|v|)) / 2 = |w| (monotone when mu'(I) >= 0), found by safeguarded Newton.
// Friction therefore stops a flow but never reverses it. For Coulomb friction (mu constant) this is
// the exact solution, including the stopping time, except in a step where gravity reverses a flow
// moving up-slope. The trapezoidal rule is second order, so Strang splitting keeps the scheme second
// order, and a steady uniform flow (tan(theta) = mu*(I)) is a fixed point to round-off.
// Cells with h <= h_dry are set to rest.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "shallow/friction_law.hpp"
#include "shallow/model_params.hpp"

namespace wallforce::shallow {

/// Fixed-for-run constants of the source step; build them from the FrictionModel they are used with.
struct FrictionStepParams {
  double g_cos = 9.81;
  double tan_theta = 0.0;
  double h_dry = 1e-6;
  double h_thin = 0.0;
  double inertial_factor = 0.0;  // c d / sqrt(g'): I = inertial_factor * |u| / h^{3/2}
  double mu_static = 0.0;        // mu(I = 0)
  // mu_i_table: where the table (or the cap) ends, mu held beyond, and the segment holding that end
  double table_I_end = 0.0;
  double table_mu_end = 0.0;
  std::size_t table_last = 0;
};

inline FrictionStepParams friction_step_params(const ModelParams& mp, const FrictionModel& fm) {
  FrictionStepParams p;
  p.g_cos = mp.g_cos();
  p.tan_theta = std::tan(mp.theta);
  p.h_dry = mp.h_dry;
  p.h_thin = mp.h_thin;
  p.inertial_factor = inertial_number_factor(fm.inertial) * fm.grain_diameter / std::sqrt(p.g_cos);
  p.mu_static = friction_mu_static(fm);
  if (fm.kind == FrictionKind::mu_i_table && fm.table.mu.size() >= 2) {
    p.table_I_end = std::min(fm.I_cap, fm.table.I_max());
    p.table_mu_end = fm.table.value(p.table_I_end);
    p.table_last = std::min(static_cast<std::size_t>(p.table_I_end * fm.table.inv_dI), fm.table.mu.size() - 2);
  }
  return p;
}

/// Speed s = |v| solving s + half mu(I(s)) = w_abs (w_abs > half mu(0)); mu_guess: mu near the root.
template <FrictionKind K>
inline double source_friction_solve(double w_abs, double half, double to_I, double mu_guess, const FrictionModel& m,
                                    const FrictionStepParams& p) {
  if constexpr (K == FrictionKind::coulomb) {
    return w_abs - half * m.mu_coulomb;
  } else if constexpr (K == FrictionKind::mu_i_table) {
    // mu is piecewise linear in I and I linear in v: solve exactly on the segment that holds the root,
    // found by walking from the explicit guess (f is monotone, so the walk goes one way).
    const FrictionTable& t = m.table;
    const double I_end = p.table_I_end;
    const std::size_t last = p.table_last;
    const double v_sat = w_abs - half * p.table_mu_end;  // root if it lies where mu is held constant
    if (to_I * v_sat >= I_end) return v_sat;
    const double guess = to_I * std::max(w_abs - half * mu_guess, 0.0);
    std::size_t k = std::min(static_cast<std::size_t>(guess * t.inv_dI), last);
    for (std::size_t it = 0; it <= t.mu.size(); ++it) {
      const double slope = (t.mu[k + 1] - t.mu[k]) * t.inv_dI;
      const double I_k = static_cast<double>(k) * t.dI;
      const double v = (w_abs - half * (t.mu[k] - I_k * slope)) / (1.0 + half * to_I * slope);
      const double I = to_I * v;
      if (I < I_k && k > 0) { --k; continue; }
      if (I > I_k + t.dI && k < last) { ++k; continue; }
      return std::clamp(v, 0.0, w_abs);
    }
    return std::max(v_sat, 0.0);  // not reached: the walk visits each segment at most once
  } else {
    double lo = 0.0, hi = w_abs;  // f(lo) < 0 < f(hi)
    double v = std::max(w_abs - half * mu_guess, 0.0);
    for (int it = 0; it < 60; ++it) {
      const double I = to_I * v;
      const double f = v + half * friction_mu_of<K>(I, m) - w_abs;
      if (f < 0.0) lo = v; else hi = v;
      const double df = 1.0 + half * friction_mu_derivative_of<K>(I, m) * to_I;
      const double next = v - f / df;
      // quadratic convergence: after an update below 1e-8 |w| the remaining error is at round-off
      if (std::abs(next - v) <= 1e-8 * w_abs) return std::clamp(next, lo, hi);
      // Newton left the bracket: bisect instead (f is monotone, the root stays bracketed)
      v = (next > lo && next < hi) ? next : 0.5 * (lo + hi);
      if (hi - lo <= 4e-16 * w_abs) break;
    }
    return v;
  }
}

/// New velocity after the source step over dt for one wet cell.
template <FrictionKind K>
inline double source_friction_velocity(double u, double h, double dt, const FrictionModel& m,
                                       const FrictionStepParams& p) {
  const double half = 0.5 * dt * p.g_cos;
  if constexpr (K == FrictionKind::none) {
    return u + 2.0 * half * p.tan_theta;
  } else {
    const double to_I = p.inertial_factor / (h * std::sqrt(h));
    const double mu0 = p.mu_static;
    double w, mu_u = mu0;
    if (u == 0.0) {
      // At rest the friction is set-valued: it holds while |tan(theta)| <= mu(0); otherwise it acts
      // against the gravity that starts the motion (which makes the Coulomb start exact).
      if (std::abs(p.tan_theta) <= mu0) return 0.0;
      w = 2.0 * half * p.tan_theta - half * std::copysign(mu0, p.tan_theta);
    } else {
      mu_u = friction_mu_of<K>(to_I * std::abs(u), m);
      w = u + 2.0 * half * p.tan_theta - half * std::copysign(mu_u, u);
    }
    if (std::abs(w) <= half * mu0) return 0.0;
    return std::copysign(source_friction_solve<K>(std::abs(w), half, to_I, mu_u, m, p), w);
  }
}

/// Apply the source step to n contiguous cells.
template <FrictionKind K>
inline void source_friction(double* h, double* q, std::size_t n, double dt, const FrictionModel& m,
                            const FrictionStepParams& p) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!(h[i] > p.h_dry)) { q[i] = 0.0; continue; }
    double u = q[i] / h[i];
    if (h[i] < p.h_thin) {
      // Desingularised film velocity (Kurganov & Petrova 2007): u 2h^2/(h^2 + h_thin^2) <= u
      const double r = h[i] / p.h_thin;
      u *= 2.0 * r * r / (r * r + 1.0);
    }
    q[i] = source_friction_velocity<K>(u, h[i], dt, m, p) * h[i];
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
