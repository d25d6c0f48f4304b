#pragma once
// Fits of the control-volume closure (Faug et al. 2009, Sec. III B-D and IV A, Figs. 6-7) to a slope
// sweep of DEM wall runs, each with its covariance (least_squares_fit: GSL multifit_nlinear). Angles in
// rad. A standard error of 0 means "unknown": a fit whose points all carry errors weighs them and
// scales its covariance by the Birge ratio when the scatter exceeds them; otherwise the covariance
// comes from the scatter about the fit (residual-based).
//   alpha_sl, Eqs. (17)-(18) with theta_min, theta_max fixed: parameters (alpha_sl_c, a2), where
//     a2 = (alpha_sl_c - pi/2)/(theta_max - theta_c) is the dilute slope; theta_c = theta_max + (pi/2 - alpha_sl_c)/a2.
//     Beside it the paper's free lines alpha_sl = b_i + a_i theta per regime (Sec. IV A, Fig. 6a), whose
//     zero, value at theta_max and crossing of pi/2 test Eqs. (23)-(24).
//   alpha_zm = theta - dead_zone_angle (Fig. 6b; paper: dead_zone_angle = theta_min), and a free line
//     alpha_zm = c0 + c1 theta whose slope the law says is 1.
//   Eq. (22): 1 - h1/h2 = kappa alpha, with alpha = (alpha_sl + alpha_zm)/2 (Eq. 19); kappa_e = (1 - e)/(pi/2).
//   mu_zm against I (Fig. 7b): weighted mean, spread, and a line mu_zm = m0 + m1 I.
//   L/H against L = H / tan(theta - dead_zone_angle) (Fig. 6c), and the angle that fits L/H best.
#include <optional>
#include <string>
#include <vector>

#include "calib/dead_zone_closure.hpp"
#include "calib/least_squares_fit.hpp"
#include "calib/wall_sweep_file.hpp"

namespace wallforce::calib {

/// A value with its reported standard error (Birge-scaled); `determined` is false where the data
/// did not fix it (then value and se are NaN).
struct Estimate {
  double value = NAN;
  double se = NAN;
  bool determined = false;
};

/// Estimate of g(p) from a fit by the delta method: se^2 = grad^T C grad, times the Birge ratio.
Estimate derived_estimate(const FitResult& fit, double value, const std::vector<double>& gradient);
/// Parameter k of a fit with its reported standard error.
Estimate parameter_estimate(const FitResult& fit, std::size_t k);

struct FreeSurfaceFit {
  std::size_t dense_points = 0, dilute_points = 0;  // theta <= theta_max, theta > theta_max
  FitResult closure;                    // Eqs. 17-18: (alpha_sl_c) or (alpha_sl_c, a2)
  Estimate alpha_sl_c, theta_c;         // theta_c undetermined without >= 1 dilute point or with a2 <= 0
  std::optional<FitResult> dense_line, dilute_line;  // alpha_sl = b + a theta: parameters (b, a)
  Estimate dense_zero;                  // theta where the dense line is 0 (Eq. 17: theta_min)
  Estimate dense_at_theta_max, dilute_at_theta_max;  // each line's alpha_sl_c
  Estimate dilute_theta_c;              // theta where the dilute line reaches pi/2
};

struct DeadZoneAngleFit {
  FitResult constant;          // alpha_zm = theta - dead_zone_angle
  Estimate dead_zone_angle;    // rad
  double z_vs_theta_min = NAN; // (dead_zone_angle - theta_min) / se
  std::optional<FitResult> line;  // alpha_zm = c0 + c1 theta
  Estimate line_slope;            // c1; the law: 1
};

struct KappaFit {
  FitResult fit;               // 1 - h1/h2 = kappa alpha
  Estimate kappa;
  double kappa_e = NAN;        // (1 - e)/(pi/2)
  double z_vs_kappa_e = NAN;
  std::size_t points = 0;
};

struct DeadZoneFrictionFit {
  FitResult mean_fit;          // mu_zm = constant (the weighted mean)
  Estimate mean;
  double spread = NAN;         // sample standard deviation of the points
  double tan_theta_min = NAN;  // the paper's value
  double z_vs_tan_theta_min = NAN;
  std::optional<FitResult> line;  // mu_zm = m0 + m1 I, with >= 3 points
  std::size_t points = 0;
};

struct InfluenceLengthCheck {
  std::vector<double> theta, I, L_over_H, L_over_H_se;  // the points used
  std::vector<double> closure_L_over_H, paper_L_over_H;  // 1/tan(theta - angle): our angle, theta_min
  double rms_relative_closure = NAN, rms_relative_paper = NAN;  // rms of (closure - DEM)/DEM
  std::optional<FitResult> fit;  // L/H = 1/tan(theta - angle)
  Estimate angle_from_L;         // rad
};

// The momentum-flux shape factor beta = <u^2>/u^2 of the undisturbed flow at S1, as the DEM budget
// measures it (beta_in), against the incoming I: beta = 1 + (beta_0 - 1) / (1 + I / I_beta). It falls from
// about Bagnold's 5/4 of a dense sheared flow towards the plug flow's 1 as the flow turns rapid; the
// influence-zone closure uses it in Eqs. (13)-(14) (the paper's closures keep beta = 5/4).
struct MomentumFluxFactorFit {
  FitResult fit;  // parameters (beta_0, I_beta)
  Estimate beta_0, I_beta;
  std::size_t points = 0;
};

inline double momentum_flux_factor_law(double I, double beta_0, double I_beta) {
  return 1.0 + (beta_0 - 1.0) / (1.0 + I / I_beta);
}

struct ClosureFitSettings {
  double theta_min = 14.0 * (M_PI / 180.0);  // rad: Eq. 17's zero, the paper's dead-zone angle and tan(theta_min) = mu_zm
  double theta_max = 24.0 * (M_PI / 180.0);  // rad: dense (<=) / dilute (>) boundary
  double restitution = 0.5;                  // e of kappa_e
  std::string theta_bounds_source = "paper (Sec. II B: theta_min = 14, theta_max = 24 deg)";
};

struct RejectedSlope {
  double theta = 0.0;  // rad
  std::string reason;
};

struct ClosureCalibration {
  ClosureFitSettings settings;
  std::vector<std::size_t> rows;  // sweep rows used (steady)
  std::vector<RejectedSlope> rejected;
  FreeSurfaceFit free_surface;
  DeadZoneAngleFit dead_zone;
  KappaFit kappa;
  std::optional<KappaFit> kappa_measured_alpha;  // the same with the DEM's own alpha (alpha_deg), a cross-check
  DeadZoneFrictionFit friction;
  InfluenceLengthCheck influence;
  DeadZoneClosure closure;  // what the closure file carries
  // The influence-zone factor's fit (control_volume/influence_zone_fit.hpp), set by the caller where the
  // sweep has a measured budget; Pi per calibration row as measured.
  std::optional<MomentumFluxFactorFit> momentum_flux;  // where the sweep has beta_in at every row
  std::optional<FitResult> influence_fit;
  std::vector<double> influence_factor_measured;
  std::vector<double> influence_length_measured;  // |S1_x| / L per calibration row
};

FreeSurfaceFit fit_free_surface_angle(const std::vector<double>& theta, const std::vector<double>& alpha_sl,
                                      const std::vector<double>& alpha_sl_se, double theta_min, double theta_max);
DeadZoneAngleFit fit_dead_zone_angle(const std::vector<double>& theta, const std::vector<double>& alpha_zm,
                                     const std::vector<double>& alpha_zm_se, double theta_min);
/// alpha = (alpha_sl + alpha_zm)/2 (Eq. 19); the errors of h1 and h2 are carried to 1 - h1/h2.
KappaFit fit_kappa(const std::vector<double>& alpha, const std::vector<double>& h1, const std::vector<double>& h1_se,
                   const std::vector<double>& h2, const std::vector<double>& h2_se, double restitution);
DeadZoneFrictionFit fit_dead_zone_friction(const std::vector<double>& I, const std::vector<double>& mu_zm,
                                           const std::vector<double>& mu_zm_se, double theta_min);
/// Throws InputError with fewer than 3 points.
MomentumFluxFactorFit fit_momentum_flux_factor(const std::vector<double>& I, const std::vector<double>& beta);
InfluenceLengthCheck check_influence_length(const std::vector<double>& theta, const std::vector<double>& I,
                                            const std::vector<double>& L_over_H, const std::vector<double>& L_over_H_se,
                                            double dead_zone_angle, double theta_min);

/// Every fit on the steady rows of the sweep, and the closure they give. InputError when too few
/// steady points remain for a fit the closure needs (alpha_sl, alpha_zm, kappa, mu_zm).
ClosureCalibration calibrate_closure(const WallSweep& sweep, const ClosureFitSettings& settings);

}  // namespace wallforce::calib
