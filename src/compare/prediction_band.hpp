#pragma once
// A continuum model's prediction band from the rheology fit covariance (issue 7) and, for the analytic
// model with the influence-zone closure, from its laws' fit covariance (issue 16): Fn is evaluated at
// the 2p points x0 +- sqrt(lambda_k) v_k on the principal axes of the parameter covariance
// (lambda_k, v_k its eigenpairs), and
//   var(Fn) = sum_k ((Fn(x0 + s_k) - Fn(x0 - s_k)) / 2)^2,
// the first-order (delta-method) variance J C J^T evaluated with steps that follow the correlations,
// so no point leaves the ellipsoid of plausible laws (Eq. 3's mu_min, mu_max and I0 are strongly
// correlated). The band is 1.96 sigma, the 95 % interval of a normal error, comparable with the DEM's
// 95 % confidence interval.
#include <functional>
#include <optional>
#include <string>

#include "calib/dead_zone_closure.hpp"
#include "calib/rheology_uncertainty.hpp"
#include "control_volume/wall_force_closure.hpp"

namespace wallforce {

struct PredictionBand {
  std::optional<double> half_width;  // N/m; empty when a sigma point leaves the model's domain
  int evaluations = 0;
  std::string note;
};

/// `fn` maps a rheology to Fn and throws ModelDomainError where the model has no answer.
PredictionBand prediction_band(const calib::RheologyUncertainty& uncertainty, const calib::Rheology& nominal,
                               const std::function<double(const calib::Rheology&)>& fn);

/// The same over the influence-zone closure's two fitted laws, Pi (dense, dilute) and beta(I), from the closure file's
/// covariances (two independent fits, so their variances add); `fn` maps the closure to Fn. The constants
/// of the angle laws are held: Pi was fitted with them and absorbs their errors.
PredictionBand influence_zone_law_band(const calib::DeadZoneClosure& file, const ClosureParameters& nominal,
                                       const std::function<double(const ClosureParameters&)>& fn);

}  // namespace wallforce
