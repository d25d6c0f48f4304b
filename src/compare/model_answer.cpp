#include "src/compare/model_answer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "control_volume/control_volume_geometry.hpp"
#include "control_volume/momentum_balance.hpp"

namespace wallforce {

ModelAnswer answer_from(const WallForcePrediction& p, double wall_seconds) {
  ModelAnswer a;
  a.model = "analytic";
  a.Fn = p.Fn;
  a.Ft = p.Ft;
  a.F_dyn = p.F_dyn;
  a.F_pressure = p.F_pressure;
  a.F_weight_friction = p.F_weight_friction;
  a.L = p.closure.L;
  a.cv_length = p.closure.L;
  a.cv_mass = p.mass;
  a.alpha_zm_deg = p.closure.alpha_zm * 180.0 / M_PI;
  a.F0_hydro = p.F0_hydro;
  a.I = p.I;
  a.wall_seconds = wall_seconds;
  return a;
}

ModelAnswer answer_from(const ShallowCase& c, const ShallowWallRun& run) {
  return answer_from(c, "shallow", run.mean, run.wall_seconds);
}

ModelAnswer answer_from(const ShallowCase& c, const SteadyWallRun& run) {
  ModelAnswer a = answer_from(c, "steady", run.prediction.force, run.wall_seconds);
  const shallow::ControlledProfile& p = run.prediction.profile;
  a.note = std::string("regime ") + shallow::profile_regime_name(p.regime);
  if (std::isfinite(p.x_jump))
    a.note += fmt::format(": standing jump {:.4g} m upstream of the wall, depth {:.3g} -> {:.3g} m", c.obstacle().x_wall - p.x_jump,
                          p.h_jump_upstream, p.h_jump_downstream);
  return a;
}

ModelAnswer answer_from(const ShallowCase& c, const std::string& model, const shallow::WallForce& f, double wall_seconds) {
  ModelAnswer a;
  a.model = model;
  a.Fn = f.total;
  a.F_dyn = f.dynamic;
  a.F_pressure = f.pressure;
  a.F_weight_friction = f.weight_friction;
  a.L = c.influence_length;
  a.cv_length = c.influence_length;
  a.cv_mass = f.rho1 * f.V0;
  a.alpha_zm_deg = (c.wall.theta - c.obstacle().theta_min) * 180.0 / M_PI;
  const double g_cos = c.wall.g * std::cos(c.wall.theta);
  a.F0_hydro = hydrostatic_force(c.inflow.rho1, c.wall.g, c.inflow.h1, c.wall.theta);
  a.I = inertial_number(c.inflow.u1, c.inflow.h1, c.inflow.d, g_cos, c.inflow.inertial_number);
  a.wall_seconds = wall_seconds;
  return a;
}

ModelAnswer answer_from(const DemWallRecord& r, const ClosureParameters& closure, double g, const std::string& source) {
  constexpr double kDeg = M_PI / 180.0;
  ModelAnswer a;
  a.model = "dem";
  a.Fn = r.Fn;
  a.Ft = r.Ft;
  const double theta = r.theta_deg * kDeg, alpha = r.alpha_deg * kDeg;
  if (r.budget_mass > 0.0) {
    a.F_dyn = r.budget_flux_in - r.budget_flux_out - r.budget_momentum_change;
    a.F_pressure = r.budget_stress_in - r.budget_stress_out;
    a.F_weight_friction = r.budget_weight + r.budget_basal_shear;
    a.cv_length = -r.S1_x;
    a.cv_mass = r.budget_mass;
    a.note = fmt::format("contributions: the measured momentum budget from S1 ({:.3g} m upstream of the wall, in "
                         "undisturbed flow) to the wall; it closes on Fn to {:+.1f} %", -r.S1_x,
                         100.0 * r.budget_residual);
  } else {
    a.note = "contributions: the control-volume balance with the DEM's measured L, alpha, h2, mu_zm (the record "
             "has no measured budget)";
    // The DEM's measured geometry in the paper's steady balance. The DEM measures h2 along the wall (normal to
    // the bed); Eqs. 10 and 14 need the width of S2 normal to u2, h2 cos(alpha) (issue 15); mass conservation
    // then gives u2 = u1 h1 / (h2 cos alpha).
    const double q1 = r.u1 * r.h1, h2_normal = r.h2 * std::cos(alpha);
    const double V0 = control_volume_area(r.L, r.h1, r.H, h2_normal, alpha);
    const MomentumBalance balance = control_volume_momentum_balance(
        {r.rho1, g, theta, r.h1, q1, r.u1, q1, q1 / h2_normal, alpha, V0}, {closure.beta, closure.k, r.mu_zm});
    a.F_dyn = balance.F_dyn;
    a.F_pressure = balance.F_pressure;
    a.F_weight_friction = balance.F_weight_friction;
  }
  a.L = r.L;
  a.alpha_zm_deg = r.alpha_zm_deg;
  a.F0_hydro = hydrostatic_force(r.rho1, g, r.h1, theta);
  a.I = r.I;
  a.Fn_band = r.Fn_ci;
  a.band_note = "95 % confidence interval of the block-averaged mean";
  a.wall_seconds = r.wall_seconds;
  a.recorded_cost = true;
  a.source = source;
  return a;
}

}  // namespace wallforce
