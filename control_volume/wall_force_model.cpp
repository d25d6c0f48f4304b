#include "control_volume/wall_force_model.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "control_volume/control_volume_geometry.hpp"
#include "control_volume/momentum_balance.hpp"

namespace wallforce {
namespace {

void check_inputs(const ApproachFlow& f) {
  const double theta_deg = f.theta * 180.0 / M_PI;
  if (!(f.theta > 0.0 && f.theta < M_PI / 2.0))
    throw InputError(fmt::format("slope theta = {:.6g} deg: allowed (0, 90) deg", theta_deg));
  if (!(f.h1 > 0.0 && std::isfinite(f.h1)))
    throw InputError(fmt::format("incoming depth h1 = {:.6g} m: allowed h1 > 0 m", f.h1));
  if (!(f.wall_height > 0.0 && std::isfinite(f.wall_height)))
    throw InputError(fmt::format("wall height H = {:.6g} m: allowed H > 0 m", f.wall_height));
  if (!(f.u1 > 0.0 && std::isfinite(f.u1)))
    throw InputError(fmt::format(
        "incoming velocity u1 = {:.6g} m/s: allowed u1 > 0 m/s (down-slope; a steady overflow needs a "
        "flowing supply)", f.u1));
  if (!(f.rho1 > 0.0 && std::isfinite(f.rho1)))
    throw InputError(fmt::format("incoming density rho1 = {:.6g} kg/m^3: allowed rho1 > 0", f.rho1));
  if (!(f.d > 0.0 && f.g > 0.0)) throw InputError("grain diameter d and gravity g must be > 0");
}

void check_finite(const WallForcePrediction& p) {
  const double values[] = {p.S1.h, p.S1.u, p.V0, p.F_dyn, p.F_pressure, p.F_weight_friction, p.Fn, p.Ft, p.R_y,
                           p.P_y, p.momentum_y, p.F0_hydro, p.F0_dyn, p.I, p.Fr, p.closure.L, p.closure.alpha,
                           p.closure.delta_u, p.closure.delta_h, p.Fn / p.F0_hydro, p.Fn / p.F0_dyn};
  for (double v : values)
    if (!std::isfinite(v))
      throw ModelDomainError(
          "the control-volume model produced a non-finite value for this input (a reference force "
          "rho u1^2 h1 / 2 or rho g h1^2 cos(theta) / 2 that underflows to 0 needs u1 and h1 of a real flow)");
}

// The balance describes a dense flow pushing on a wall through a control volume of positive area; a
// closure evaluated far from the slopes it was made for (e.g. theta = 80 deg, where alpha makes S2
// overhang V0) gives V0 <= 0 or a wall pulled upstream, which no granular flow (no tension) can do.
void check_physical(const ApproachFlow& f, const WallForcePrediction& p) {
  const double theta_deg = f.theta * 180.0 / M_PI;
  if (!(p.V0 > 0.0))
    throw ModelDomainError(fmt::format(
        "at theta = {:.4g} deg the closure gives a control volume of no positive area (V0 = {:.4g} m^2: L = {:.4g} m, "
        "alpha = {:.4g} deg); the model holds only where V0 > 0 (Eq. 10)", theta_deg, p.V0, p.closure.L,
        p.closure.alpha * 180.0 / M_PI));
  require_pushing_wall_force({p.F_dyn, p.F_pressure, p.F_weight_friction, p.Fn}, f.theta, "control-volume model");
}

// The flow through S1: the one given, or above theta_max in the influence-zone closure, where the incoming
// flow accelerates towards the wall, the same flow influence_length_factor L upstream (Eq. 14's momentum flux
// and Eq. 15's depth are S1's; the jet leaves at delta_u times the flow at the wall's place).
FlowSection flow_at_S1(const ApproachFlow& f, double beta, double L, const ClosureParameters& closure) {
  const FlowSection given{f.h1, f.u1};
  if (closure.kind != ClosureKind::influence_zone || in_dense_regime(f.theta, closure) ||
      !(closure.influence_length_factor > 0.0))
    return given;
  if (!std::isfinite(f.mu1))
    throw InputError(fmt::format(
        "at theta = {:.4g} deg (above theta_max) the influence-zone closure needs the rheology's mu*(I) of the "
        "incoming flow to bring it upstream to S1", f.theta * 180.0 / M_PI));
  return wall_free_flow_upstream(given, f.theta, f.g, beta, f.mu1, closure.influence_length_factor * L);
}

}  // namespace

void require_dense_approach_flow(const ApproachFlow& f) {
  const double I = inertial_number(f.u1, f.h1, f.d, f.g * std::cos(f.theta), f.inertial_number);
  if (!(I <= kDenseFlowMaxInertialNumber))
    throw ModelDomainError(fmt::format(
        "the incoming flow at theta = {:.4g} deg (h1 = {:.4g} m, u1 = {:.4g} m/s) has I = {:.4g}: the wall-force "
        "models describe dense flows, I <= {:g} (their rheology and closure were measured at 16-32 deg, I <= 2.28 "
        "in our DEM reference; far above, the flow turns collisional)", f.theta * 180.0 / M_PI, f.h1, f.u1, I, kDenseFlowMaxInertialNumber));
}

WallForcePrediction predict_wall_force(const ApproachFlow& f, const ClosureParameters& closure) {
  check_inputs(f);
  require_dense_approach_flow(f);
  WallForcePrediction p;
  p.closure = solve_closure(f.theta, f.h1, f.wall_height, closure);
  const ClosureState& c = p.closure;
  const double h2 = c.delta_h * f.h1;
  const double cos_theta = std::cos(f.theta);
  p.I = inertial_number(f.u1, f.h1, f.d, f.g * cos_theta, f.inertial_number);
  const double beta = momentum_flux_factor(p.I, closure);
  const double momentum = beta * f.rho1 * f.u1 * f.u1 * f.h1;  // beta Q_m u1

  p.V0 = control_volume_area(c.L, f.h1, f.wall_height, h2, c.alpha);
  const double q1 = f.u1 * f.h1;  // steady: the same flux leaves through S2 at u2 = delta_u u1
  p.momentum_y = -momentum * c.delta_u * std::sin(c.alpha);
  MomentumBalanceCoefficients coefficients{beta, closure.k, closure.mu_zm};
  if (closure.kind == ClosureKind::influence_zone) {
    coefficients.influence_factor = influence_zone_factor(f.theta, closure);
    coefficients.jet_normal_momentum = -p.momentum_y;  // the jet's share of R_y (Eq. 13)
  }
  p.S1 = flow_at_S1(f, beta, c.L, closure);
  const MomentumBalance balance = control_volume_momentum_balance(
      {f.rho1, f.g, f.theta, p.S1.h, q1, p.S1.u, q1, c.delta_u * f.u1, c.alpha, p.V0}, coefficients);
  p.F_dyn = balance.F_dyn;
  p.F_pressure = balance.F_pressure;
  p.F_weight_friction = balance.F_weight_friction;
  p.Fn = balance.Fn;
  p.Ft = 0.0;
  p.mass = f.rho1 * p.V0;
  p.P_y = -f.rho1 * f.g * p.V0 * cos_theta;
  p.R_y = p.Ft - p.momentum_y - p.P_y;
  p.F0_hydro = hydrostatic_force(f.rho1, f.g, f.h1, f.theta);
  p.F0_dyn = 0.5 * f.rho1 * f.u1 * f.u1 * f.h1;
  p.Fr = f.u1 / std::sqrt(f.g * f.h1 * cos_theta);
  check_finite(p);
  check_physical(f, p);
  return p;
}

}  // namespace wallforce
