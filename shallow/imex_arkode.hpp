#pragma once
// IMEX alternative to the friction split step, through SUNDIALS ARKODE (ARKStep): the method of lines
//   dU/dt = f_E(U) + f_I(U),
//   f_E = hyperbolic semi-discretisation (solver.hpp) + g h sin(theta)      explicit
//   f_I = (0, -g' mu(I(|u|, h)) sgn_eps(u) h)                              implicit
// with the additive Runge-Kutta pair ARK3(2)4L[2]SA of Kennedy & Carpenter (Appl. Numer. Math. 44,
// 2003), fixed steps from the same CFL rule as the split solver, Newton + matrix-free GMRES on the
// implicit stages. The sign is regularised, sgn_eps(u) = u / sqrt(u^2 + eps^2), because Newton needs a
// differentiable f_I; so this path cannot represent material at rest (no Coulomb threshold) and is not
// positivity-preserving (ARK3(2)4L[2]SA is not SSP). It exists to measure, in the work-precision report,
// what the split step gains or loses on flowing problems. After every step h >= 0, finite fields and
// (for closed or periodic scenes) the mass are checked; a violation throws InvariantViolation.
// Only this file and its .cpp see ARKODE.
#include <cstddef>
#include <vector>

#include "shallow/solver.hpp"

namespace wallforce::shallow {

struct ImexConfig {
  double velocity_regularisation = 1e-3;  // m/s, eps of sgn_eps, > 0
  double rtol = 1e-8;                     // Newton tolerance scale of the implicit stages
  double atol = 1e-12;
};

struct ImexResult {
  std::vector<double> h;  // interior cells at t_end
  std::vector<double> q;
  std::size_t steps = 0;
  double max_cfl = 0.0;
  double mass_initial = 0.0, mass_final = 0.0;  // m^2 (interior cells; closed or periodic scenes)
  long explicit_evaluations = 0, implicit_evaluations = 0, newton_iterations = 0;
  double cpu_seconds = 0.0;
};

/// Runs the scene of `config` (its numerics' flux, limiter and CFL; its splitting and integrator are
/// not used) from (h0, q0) to t_end with the IMEX ARK method.
ImexResult imex_arkode_run(const SolverConfig& config, const std::vector<double>& h0, const std::vector<double>& q0,
                           double t_end, const ImexConfig& imex = {});

}  // namespace wallforce::shallow
