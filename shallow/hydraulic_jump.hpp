#pragma once
// Conjugate depths of a standing granular jump. A jump of negligible length compared with the profile
// conserves mass and momentum across it (Savage & Hutter 1989; Gray, Tai & Noelle, J. Fluid Mech. 491,
// 161-181, 2003, Sec. 2; Faug, Childs, Wyburn & Einav, Phys. Fluids 27, 073304, 2015, Eqs. 2-4, whose
// zero-length form this is): with the discharge q = h u the same on both sides, the momentum function
//   M(h) = beta_eff(h) q^2 / h + 1/2 k g cos(theta) h^2
// (the momentum flux of the depth-averaged equations, the one the FV fluxes carry) takes the same value
// at the supercritical depth h_1 and the subcritical depth h_2:  M(h_1) = M(h_2).
// For constant beta this is the Belanger relation h_2/h_1 = (sqrt(1 + 8 F^2) - 1)/2, F^2 = beta u_1^2 /
// (k g' h_1). M has its minimum at the critical depth (critical_depth in steady_profile_cvode.hpp), so
// each depth other than critical has exactly one conjugate, on the other side of h_c.
// Friction, gravity and the bed slope act over the jump's length (Faug et al. 2015 measure a few tens
// of flow depths); the zero-length jump neglects that, as the shock of the finite-volume solver does.
#include <optional>

#include "shallow/model_params.hpp"

namespace wallforce::shallow {

/// M(h) = beta_eff(h) q^2 / h + 1/2 k g' h^2 (m^3/s^2).
inline double jump_momentum_function(double h, double q, const ModelParams& m) {
  const BetaEffective b = beta_effective(h, m.beta, m.h_beta);
  return b.value * q * q / h + 0.5 * m.k * m.g_cos() * h * h;
}

/// The depth on the other side of the critical depth with the same M (GSL Brent, core/); empty for
/// h at the critical depth (within 1e-9) or no bracket.
std::optional<double> jump_conjugate_depth(double h, double q, const ModelParams& m);

}  // namespace wallforce::shallow
