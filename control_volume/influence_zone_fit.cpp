#include "control_volume/influence_zone_fit.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace wallforce {

InfluenceZoneFit fit_influence_zone(const std::vector<InfluenceZoneSlope>& slopes, ClosureParameters closure) {
  if (slopes.size() < 2) throw InputError("influence-zone fit: needs at least 2 slopes with a measured budget");
  closure.extrapolate = true;  // the slopes are the calibration's own
  // The final closure has the same geometry: its F_weight-friction is Eq. (16)'s term W over V0; the
  // influence-zone closure with Pi = 1 gives W less the jet's friction mu_zm N_jet (with its own beta).
  ClosureParameters final_closure = closure;
  final_closure.kind = ClosureKind::final_sec4;
  closure.kind = ClosureKind::influence_zone;
  closure.influence_factor = 1.0;
  closure.influence_factor_per_I = 0.0;
  std::vector<double> index, y, W, inertial, weight_scale;
  InfluenceZoneFit out;
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    const InfluenceZoneSlope& s = slopes[i];
    WallForcePrediction p, unit;
    try {
      p = predict_wall_force(s.flow, final_closure);
      unit = predict_wall_force(s.flow, closure);
    } catch (const ModelDomainError& e) {
      throw InputError(fmt::format("influence-zone fit: the closure refuses theta = {:.4g} deg: {}",
                                   s.flow.theta * 180.0 / M_PI, e.what()));
    }
    const double w = p.F_weight_friction;                          // rho1 g V0 (sin - mu_zm cos)
    const double jet_friction = w - unit.F_weight_friction;         // mu_zm N_jet
    if (!(std::abs(w) > 0.0) || !std::isfinite(s.F_weight_friction) || !(s.Fn > 0.0))
      throw InputError(fmt::format("influence-zone fit: no usable budget at theta = {:.4g} deg", s.flow.theta * 180.0 / M_PI));
    index.push_back(static_cast<double>(i));
    y.push_back(s.F_weight_friction + jet_friction);
    W.push_back(w);
    inertial.push_back(p.I);
    weight_scale.push_back(s.Fn);
    out.Pi_measured.push_back(y.back() / w);
  }
  const auto model = [&](double x, const std::vector<double>& a) {
    const std::size_t i = static_cast<std::size_t>(x);
    return (a[0] + a[1] * inertial[i]) * W[i];
  };
  out.fit = calib::fit_least_squares(model, index, y, weight_scale, {1.0, 0.0},
                                     "influence-zone factor Pi = Pi_0 + Pi_1 I");
  // Relative weights: the covariance is rescaled by chi^2/dof (not only where it exceeds 1).
  const double scale = out.fit.dof > 0 ? std::sqrt(out.fit.chi2 / out.fit.dof) : 0.0;
  out.factor = out.fit.parameters[0];
  out.slope = out.fit.parameters[1];
  for (int k = 0; k < 3; ++k) out.covariance[k] = scale * scale * out.fit.covariance[k == 2 ? 3 : k];
  out.factor_se = scale * out.fit.standard_error(0);
  out.slope_se = scale * out.fit.standard_error(1);
  return out;
}

}  // namespace wallforce
