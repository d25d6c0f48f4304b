#pragma once
// Strong-stability-preserving Runge-Kutta schemes in Shu-Osher form (Shu & Osher 1988; Gottlieb,
// Shu & Tadmor, SIAM Rev. 43, 2001):
//   U^(s) = a_s U^n + b_s (U^(s-1) + dt L(U^(s-1))),  s = 1..S,  U^(0) = U^n,  U^{n+1} = U^(S)
//   SSP-RK2 (Heun):  (a, b) = (0, 1), (1/2, 1/2)
//   SSP-RK3:         (a, b) = (0, 1), (3/4, 1/4), (1/3, 2/3)
// Each stage is a convex combination of forward-Euler steps, so the positivity of the Euler step
// (CFL <= 1/2 for MUSCL + HLL) carries over. `weight` is the net weight of L(U^(s-1)) in U^{n+1}; it
// is what the boundary-flux ledger of the mass balance uses. MUSCL-Hancock's update is the single
// forward-Euler stage (0, 1) with its predicted face states (time_integrator.hpp).
#include <array>
#include <cstddef>

#include "shallow/time_integrator.hpp"

namespace wallforce::shallow {

struct SspStage {
  double a;
  double b;
  double weight;
};

struct SspTableau {
  std::size_t stages;
  std::array<SspStage, 3> stage;
};

inline SspTableau ssp_tableau(TimeIntegrator ti) {
  if (ti == TimeIntegrator::muscl_hancock) return {1, {{{0.0, 1.0, 1.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}}};
  if (ti == TimeIntegrator::ssp_rk2) return {2, {{{0.0, 1.0, 0.5}, {0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}}}};
  return {3, {{{0.0, 1.0, 1.0 / 6.0}, {0.75, 0.25, 1.0 / 6.0}, {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}}}};
}

/// out = a u0 + b (u + dt L) over n contiguous values.
inline void ssp_combine(double a, const double* u0, double b, const double* u, double dt, const double* L,
                        double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = a * u0[i] + b * (u[i] + dt * L[i]);
}

}  // namespace wallforce::shallow
