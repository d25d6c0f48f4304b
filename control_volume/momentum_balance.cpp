#include "control_volume/momentum_balance.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wallforce {

MomentumBalance control_volume_momentum_balance(const ControlVolumeFlow& f, const MomentumBalanceCoefficients& c) {
  MomentumBalance b;
  const double cos_theta = std::cos(f.theta);
  b.F_dyn = c.beta * f.rho1 * (f.q1 * f.u1 - f.q2 * f.u2 * std::cos(f.alpha));
  b.F_pressure = 0.5 * c.k * f.rho1 * f.g * f.h1 * f.h1 * cos_theta;
  b.F_weight_friction = c.influence_factor * f.rho1 * f.g * f.V0 * (std::sin(f.theta) - c.mu_zm * cos_theta) -
                        c.mu_zm * c.jet_normal_momentum;
  b.Fn = b.F_dyn + b.F_pressure + b.F_weight_friction;
  return b;
}

void require_pushing_wall_force(const MomentumBalance& b, double theta, const std::string& model) {
  if (std::isfinite(b.F_dyn) && std::isfinite(b.F_pressure) && std::isfinite(b.F_weight_friction) && b.Fn >= 0.0 &&
      std::isfinite(b.Fn))
    return;
  throw ModelDomainError(fmt::format(
      "at theta = {:.4g} deg the {} gives Fn = {:.4g} N/m (F_dyn = {:.4g}, F_pressure = {:.4g}, F_weight-friction = "
      "{:.4g} N/m, Eq. 12): {}; the case is outside the model's domain",
      theta * 180.0 / M_PI, model, b.Fn, b.F_dyn, b.F_pressure, b.F_weight_friction,
      b.Fn < 0.0 ? "a wall pulled upstream, which a granular flow cannot exert" : "a force that is not a number"));
}

}  // namespace wallforce
