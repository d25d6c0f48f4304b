#include "control_volume/momentum_balance.hpp"

#include <cmath>

namespace wallforce {

MomentumBalance control_volume_momentum_balance(const ControlVolumeFlow& f, const MomentumBalanceCoefficients& c) {
  MomentumBalance b;
  const double cos_theta = std::cos(f.theta);
  b.F_dyn = c.beta * f.rho1 * (f.q1 * f.u1 - f.q2 * f.u2 * std::cos(f.alpha));
  b.F_pressure = 0.5 * c.k * f.rho1 * f.g * f.h1 * f.h1 * cos_theta;
  b.F_weight_friction = f.rho1 * f.g * f.V0 * (std::sin(f.theta) - c.mu_zm * cos_theta);
  b.Fn = b.F_dyn + b.F_pressure + b.F_weight_friction;
  return b;
}

}  // namespace wallforce
