#pragma once
// A continuum model's prediction band from the rheology fit covariance (issue 7): Fn is evaluated at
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

#include "calib/rheology_uncertainty.hpp"

namespace wallforce {

struct PredictionBand {
  std::optional<double> half_width;  // N/m; empty when a sigma point leaves the model's domain
  int evaluations = 0;
  std::string note;
};

/// `fn` maps a rheology to Fn and throws ModelDomainError where the model has no answer.
PredictionBand prediction_band(const calib::RheologyUncertainty& uncertainty, const calib::Rheology& nominal,
                               const std::function<double(const calib::Rheology&)>& fn);

}  // namespace wallforce
