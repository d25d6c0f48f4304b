#pragma once
// The closure constants of the control-volume model (Faug et al. 2009, Sec. III B-D, IV A) as one
// plain struct: what a closure file (closure_file.hpp) holds and what the analytic model and the
// shallow solver's dead zone read in place of the paper's constants.
//   Eqs. (17)-(18): alpha_sl piecewise linear through (theta_min, 0), (theta_max, alpha_sl_c), (theta_c, pi/2)
//   Fig. 6(b):      theta - alpha_zm = dead_zone_angle (paper: theta_min), so L = H / tan(theta - dead_zone_angle)
//   Eqs. (21)-(22): delta_u = 1/delta_h = 1 - kappa alpha (paper: kappa_e = (1 - e)/(pi/2), e = 0.5)
//   Fig. 7(b):      mu_zm, the basal friction in the dead zone (paper: tan(theta_min))
//   influence zone: Pi = influence_factor (theta <= theta_max), influence_factor_dilute (above), the weight less
//                   friction of the whole influence zone in units of Eq. (16)'s over V0 (issue 16; not
//                   in the paper: a calibrated file has it, control_volume/influence_zone_fit.hpp), and
//                   beta(I) measured at S1 (closure_fits.hpp), and above theta_max S1's distance from
//                   the wall in units of L (influence_length_factor)
// Angles in rad. Standard errors are 0 for constants that were not measured (the paper's, or fixed).
#include <cmath>
#include <string>

namespace wallforce::calib {

struct DeadZoneClosure {
  std::string source = "paper";  // "paper" or "dem" (calibrated from a DEM wall sweep)
  double theta_min = 14.0 * (M_PI / 180.0);   // rad, slope where alpha_sl -> 0 (Eq. 17)
  double theta_max = 24.0 * (M_PI / 180.0);   // rad, boundary of the dense and the dilute regime
  double alpha_sl_c = 14.0 * (M_PI / 180.0);  // rad, alpha_sl at theta_max (Eq. 23: theta_min)
  double theta_c = 90.0 * (M_PI / 180.0);     // rad, slope where alpha_sl reaches pi/2 (Eq. 24: pi/2)
  double dead_zone_angle = 14.0 * (M_PI / 180.0);  // rad, theta - alpha_zm (Fig. 6b: theta_min)
  double kappa = (1.0 - 0.5) / (M_PI / 2.0);       // Eq. (21), kappa_e with e = 0.5
  double mu_zm = std::tan(14.0 * (M_PI / 180.0));  // basal friction in the dead zone (Fig. 7b)
  // Slopes the constants were calibrated on; the paper's laws are stated for all slopes.
  double theta_valid_min = 0.0;         // rad
  double theta_valid_max = M_PI / 2.0;  // rad
  bool theta_c_determined = true;       // false: no dilute points, theta_c kept at Eq. (24)'s pi/2
  double alpha_sl_c_se = 0.0, theta_c_se = 0.0, dead_zone_angle_se = 0.0, kappa_se = 0.0, mu_zm_se = 0.0;
  bool influence_zone_determined = false;  // false: no influence-zone law (the paper's file, older files)
  double influence_factor = 1.0, influence_factor_se = 0.0;
  double influence_factor_dilute = 1.0, influence_factor_dilute_se = 0.0;  // above theta_max (below: influence_factor)
  // S1's distance from the wall in units of L above theta_max (the accelerating regime), the DEM's |S1_x| / L
  double influence_length_factor = 0.0, influence_length_factor_se = 0.0;
  // beta(I) = 1 + (beta_0 - 1)/(1 + I/beta_I) of the influence-zone closure (closure_fits.hpp); beta_I = 0: none
  double beta_0 = 1.25, beta_0_se = 0.0, beta_I = 0.0, beta_I_se = 0.0;
  // Covariances (00, 01, 11) of (Pi_dense, Pi_dilute) and (beta_0, beta_I) as the fits estimate them: the analytic
  // model's prediction band over the influence-zone laws (src/compare/prediction_band.hpp)
  double influence_cov_00 = 0.0, influence_cov_01 = 0.0, influence_cov_11 = 0.0;
  double beta_cov_00 = 0.0, beta_cov_01 = 0.0, beta_cov_11 = 0.0;

  bool covers(double theta) const { return theta >= theta_valid_min && theta <= theta_valid_max; }
};

/// Eqs. (17)-(18), rad: the one implementation, used by the analytic model, the fits' plots and checks.
inline double free_surface_angle_law(double theta, double theta_min, double theta_max, double alpha_sl_c,
                                     double theta_c) {
  if (theta <= theta_max) return alpha_sl_c / (theta_max - theta_min) * (theta - theta_min);  // Eq. (17)
  return (alpha_sl_c - M_PI / 2.0) / (theta_max - theta_c) * (theta - theta_c) + M_PI / 2.0;  // Eq. (18)
}

inline double free_surface_angle_law(double theta, const DeadZoneClosure& c) {
  return free_surface_angle_law(theta, c.theta_min, c.theta_max, c.alpha_sl_c, c.theta_c);
}

/// The paper's constants (Sec. IV A): theta_min = 14, theta_max = 24 deg, alpha_sl_c = theta_min,
/// theta_c = pi/2, theta - alpha_zm = theta_min, kappa_e for e = 0.5, mu_zm = tan(theta_min). The
/// numbers are computed as the scene computes its built-in closure, so both agree bit for bit.
inline DeadZoneClosure paper_dead_zone_closure() { return DeadZoneClosure{}; }

}  // namespace wallforce::calib
