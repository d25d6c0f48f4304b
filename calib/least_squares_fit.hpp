#pragma once
// Weighted nonlinear least squares through GSL's trust-region solver (gsl_multifit_nlinear,
// Levenberg-Marquardt with geodesic acceleration off, finite-difference Jacobian): the only place GSL
// fitting is called. With standard errors sigma_i the weights are 1/sigma_i^2 and the covariance is
// (J^T W J)^{-1}; without them (all sigma_i = 0) unit weights are used and the covariance is scaled
// by chi^2/dof, the usual estimate of the unknown noise.
#include <functional>
#include <string>
#include <vector>

namespace wallforce::calib {

struct FitResult {
  std::vector<double> parameters;
  std::vector<double> covariance;  // row-major p x p
  double chi2 = 0.0;               // weighted sum of squared residuals
  int dof = 0;                     // points - parameters
  double p_value = 0.0;            // P(chi2_dof >= chi2); meaningful only with given errors
  bool errors_given = false;
  int iterations = 0;
  double standard_error(std::size_t k) const;
  /// sqrt(chi^2/dof) when the errors were given and the scatter exceeds them (> 1), else 1: scatter
  /// beyond the statistical errors is model error (Birge, Phys. Rev. 40, 207 (1932)). Without given
  /// errors the covariance is already scaled by chi^2/dof.
  double birge_ratio() const;
  /// standard_error(k) times birge_ratio(): the uncertainty the tool reports.
  double standard_error_scaled(std::size_t k) const { return birge_ratio() * standard_error(k); }
};

/// model(x, parameters) -> y; fits y_i (with standard errors sigma_i, or all zero) from `start`.
/// Throws InputError when there are fewer points than parameters or the solver fails.
FitResult fit_least_squares(const std::function<double(double, const std::vector<double>&)>& model,
                            const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& sigma, std::vector<double> start, const std::string& what);

}  // namespace wallforce::calib
