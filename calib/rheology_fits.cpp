#include "calib/rheology_fits.hpp"

#include <algorithm>
#include <cmath>

namespace wallforce::calib {

double model_friction_eq2(double I, const std::vector<double>& p) { return p[0] + p[1] * I; }
double model_friction_eq3(double I, const std::vector<double>& p) { return p[0] + (p[1] - p[0]) * I / (p[2] + I); }
double model_volume_fraction_eq6(double I, const std::vector<double>& p) { return p[0] + (p[1] - p[0]) * I; }
double model_hstop(double theta, const std::vector<double>& p) { return p[2] * (p[1] - theta) / (theta - p[0]); }

// The errors on I are not propagated: in uniform flow mu* = tan(theta) is set by the slope, and the
// measured scatter sits in I; the fits weigh the dependent variable's error only (documented in docs).
FitResult fit_friction_linear_eq2(const RheologyPoints& d) {
  return fit_least_squares(model_friction_eq2, d.I, d.mu, d.mu_se, {0.25, 0.5}, "Eq. 2 fit of mu*(I)");
}

FitResult fit_friction_saturating_eq3(const RheologyPoints& d) {
  const double mu_lo = *std::min_element(d.mu.begin(), d.mu.end());
  const double mu_hi = *std::max_element(d.mu.begin(), d.mu.end());
  return fit_least_squares(model_friction_eq3, d.I, d.mu, d.mu_se, {mu_lo, mu_hi + 0.1 * (mu_hi - mu_lo) + 1e-3, 0.3},
                           "Eq. 3 fit of mu*(I)");
}

FitResult fit_volume_fraction_eq6(const RheologyPoints& d) {
  return fit_least_squares(model_volume_fraction_eq6, d.I, d.phi, d.phi_se, {0.55, 0.4}, "Eq. 6 fit of phi(I)");
}

FitResult fit_hstop(const std::vector<double>& theta, const std::vector<double>& h, const std::vector<double>& se) {
  const double lo = *std::min_element(theta.begin(), theta.end());
  const double hi = *std::max_element(theta.begin(), theta.end());
  return fit_least_squares(model_hstop, theta, h, se, {lo - 0.02, hi + 0.02, 2.0}, "h_stop(theta) fit");
}

}  // namespace wallforce::calib
