#pragma once
// Fits of the rheology laws of Faug et al. (2009) to calibration data, each with its covariance:
//   Eq. (2)  mu*(I) = mu_min + b I                         parameters (mu_min, b)
//   Eq. (3)  mu*(I) = mu_min + (mu_max - mu_min) I/(I0 + I) parameters (mu_min, mu_max, I0)
//   Eq. (6)  phi(I) = phi_max + (phi_min - phi_max) I      parameters (phi_max, phi_min)
//   h_stop(theta)/d = B (theta_max - theta)/(theta - theta_min)   parameters (theta_min, theta_max, B), rad
// theta_min = atan(mu_min) and theta_max = atan(mu_max) follow from the friction fits.
#include <vector>

#include "calib/least_squares_fit.hpp"

namespace wallforce::calib {

/// Calibration points with standard errors (zero: unknown).
struct RheologyPoints {
  std::vector<double> I, I_se;
  std::vector<double> mu, mu_se;
  std::vector<double> phi, phi_se;
};

FitResult fit_friction_linear_eq2(const RheologyPoints& points);
FitResult fit_friction_saturating_eq3(const RheologyPoints& points);
FitResult fit_volume_fraction_eq6(const RheologyPoints& points);
/// theta in rad, h_stop/d with standard errors (or zeros).
FitResult fit_hstop(const std::vector<double>& theta, const std::vector<double>& hstop_over_d,
                    const std::vector<double>& hstop_se);

double model_friction_eq2(double I, const std::vector<double>& p);
double model_friction_eq3(double I, const std::vector<double>& p);
double model_volume_fraction_eq6(double I, const std::vector<double>& p);
double model_hstop(double theta, const std::vector<double>& p);

}  // namespace wallforce::calib
