#include "control_volume/influence_zone_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <gsl/gsl_statistics_double.h>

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
  closure.influence_factor_dilute = 1.0;
  closure.influence_length_factor = 0.0;  // F_weight-friction does not depend on where S1's flow is taken
  std::vector<double> index, y, W, weight_scale;
  std::vector<bool> dense;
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
    dense.push_back(in_dense_regime(s.flow.theta, closure));
    weight_scale.push_back(s.Fn);
    out.Pi_measured.push_back(y.back() / w);
    if (!(s.S1_distance > 0.0) || !std::isfinite(s.S1_distance))
      throw InputError(fmt::format("influence-zone fit: no measured S1 upstream of the wall at theta = {:.4g} deg",
                                   s.flow.theta * 180.0 / M_PI));
    out.length_measured.push_back(s.S1_distance / p.closure.L);
  }
  // One constant per regime (the measured Pi clusters by regime, not by I: docs/control_volume_model.md);
  // a regime without a slope takes the other's.
  const auto dense_count = static_cast<std::size_t>(std::count(dense.begin(), dense.end(), true));
  const bool both = dense_count > 0 && dense_count < dense.size();
  const auto model = [&](double x, const std::vector<double>& a) {
    const std::size_t i = static_cast<std::size_t>(x);
    return (both && !dense[i] ? a[1] : a[0]) * W[i];
  };
  out.fit = calib::fit_least_squares(model, index, y, weight_scale, both ? std::vector<double>{1.0, 1.0} : std::vector<double>{1.0},
                                     both ? "influence-zone factor Pi per regime (theta <= theta_max, above)"
                                          : "influence-zone factor Pi (one regime)");
  // Relative weights: the covariance is rescaled by chi^2/dof (not only where it exceeds 1).
  const double scale = out.fit.dof > 0 ? std::sqrt(out.fit.chi2 / out.fit.dof) : 0.0;
  const double Pi_first = out.fit.parameters[0], se_first = scale * out.fit.standard_error(0);
  if (both) {
    out.factor = Pi_first, out.factor_se = se_first;
    out.dilute = out.fit.parameters[1], out.dilute_se = scale * out.fit.standard_error(1);
    for (int k = 0; k < 3; ++k) out.covariance[k] = scale * scale * out.fit.covariance[k == 2 ? 3 : k];
  } else {
    // The one regime's constant for both; its variance on both, fully correlated.
    out.factor = out.dilute = Pi_first;
    out.factor_se = out.dilute_se = se_first;
    for (double& c : out.covariance) c = se_first * se_first;
  }
  std::vector<double> lengths;
  for (std::size_t i = 0; i < dense.size(); ++i)
    if (!dense[i] || dense_count == dense.size()) lengths.push_back(out.length_measured[i]);
  out.length_factor = gsl_stats_mean(lengths.data(), 1, lengths.size());
  out.length_factor_se =
      lengths.size() > 1 ? gsl_stats_sd(lengths.data(), 1, lengths.size()) / std::sqrt(static_cast<double>(lengths.size())) : 0.0;
  return out;
}

}  // namespace wallforce
