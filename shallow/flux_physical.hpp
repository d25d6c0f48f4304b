#pragma once
// Physical flux and characteristic speeds of the depth-averaged system with profile factor beta and
// earth-pressure coefficient k:
//   F(U) = (q, b q^2/h + 1/2 k g' h^2),  g' = g cos(theta),  b = beta_eff(h) (model_params.hpp)
// Jacobian eigenvalues: lambda_+- = b u +- sqrt(b (b - 1) u^2 + h b'(h) u^2 + k g' h); constant
// b = beta gives beta u +- sqrt(beta (beta - 1) u^2 + k g' h), and beta = 1 gives u +- sqrt(k g' h).
// The flow is critical where (b - h b') u^2 = k g' h, the same condition at which the steady profile
// (Eq. 4 of Faug et al. 2009) is singular.
#include <algorithm>
#include <cmath>

#include "shallow/model_params.hpp"
#include "shallow/state.hpp"

namespace wallforce::shallow {

/// Numerical flux at one interface and the wave-speed bounds it used (for the CFL condition).
struct FluxResult {
  double mass = 0.0;      // m^2/s
  double momentum = 0.0;  // m^3/s^2
  double s_left = 0.0;    // m/s, slowest signal
  double s_right = 0.0;   // m/s, fastest signal
};

/// Velocity with dry cells desingularised: zero below h_dry.
inline double velocity(const PointState& U, const FluxParams& p) {
  return U.h > p.h_dry ? U.q / U.h : 0.0;
}

/// F(U) alone, with the velocity and beta_eff it used (the MUSCL-Hancock predictor needs no eigenvalues),
/// from the depth, the mass flux q (0 where dry) and the velocity q/h.
struct PhysicalFlux {
  double mass, momentum, u;
  BetaEffective b;
};

[[gnu::always_inline]] inline PhysicalFlux flux_physical_only(double h, double mass, double u, const FluxParams& p) {
  const BetaEffective b = beta_effective(h, p.beta, p.h_beta);
  return {mass, b.value * mass * u + 0.5 * p.k * p.g_cos * h * h, u, b};
}

[[gnu::always_inline]] inline PhysicalFlux flux_physical_only(const PointState& U, const FluxParams& p) {
  const bool wet = U.h > p.h_dry;
  return flux_physical_only(U.h, wet ? U.q : 0.0, velocity(U, p), p);
}

// always_inline: called several times per interface in the hot loop; an out-of-line call cost 25 %.
[[gnu::always_inline]] inline FluxResult flux_physical(const PointState& U, const FluxParams& p) {
  const PhysicalFlux F = flux_physical_only(U, p);
  const double u = F.u;
  const BetaEffective b = F.b;
  FluxResult f;
  f.mass = F.mass;
  f.momentum = F.momentum;
  const double a = std::sqrt((b.value * (b.value - 1.0) + b.h_derivative) * u * u + p.k * p.g_cos * U.h);
  f.s_left = b.value * u - a;
  f.s_right = b.value * u + a;
  return f;
}

/// Pressure celerity sqrt(k g' h) (m/s).
inline double celerity(double h, const FluxParams& p) { return std::sqrt(p.k * p.g_cos * std::max(h, 0.0)); }

}  // namespace wallforce::shallow
