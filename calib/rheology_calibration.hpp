#pragma once
// A rheology calibration from steady uniform chute flows (Faug et al. 2009, Sec. II B 1): the accepted
// points (I, mu* = tan(theta), phi) with their standard errors, the runs rejected and why, the fits of
// Eqs. 2, 3 and 6 with covariances, the law and dense table they give the continuum models, and which
// law describes the points best.
#include <string>
#include <vector>

#include "calib/rheology.hpp"
#include "calib/rheology_fits.hpp"

namespace wallforce::calib {

/// One steady run of the sweep as measured (theta in degrees): a steady uniform flow (mu* = tan theta),
/// or a point of a gradually varied flow whose mu* comes from Eq. 5 (calib/nonuniform_friction.hpp).
struct ChutePointInput {
  double theta_deg = 0.0;
  bool nonuniform = false;                 // mu* from Eq. 5 instead of tan(theta)
  double mu_star = 0.0, mu_star_se = 0.0;  // Eq. 5 (nonuniform points only)
  double depth_over_d = 0.0;  // target depth of the run
  bool steady_reached = false, arrested = false;
  double I = 0.0, I_se = 0.0;
  double phi = 0.0, phi_se = 0.0;
  double basal_friction = 0.0, basal_friction_se = 0.0;  // measured tau_b / sigma_b, cross-check of tan(theta)
  double wall_seconds = 0.0;
};

struct RejectedRun {
  double theta_deg = 0.0, depth_over_d = 0.0;
  std::string reason;
};

struct RheologyCalibration {
  RheologyPoints points;
  std::vector<double> theta_deg, depth_over_d, basal_friction, basal_friction_se;  // per accepted point
  std::vector<std::string> kind;  // per accepted point: "uniform" (mu* = tan theta) or "eq5"
  std::vector<RejectedRun> rejected;
  FitResult eq2, eq3, eq6;
  bool eq3_fitted = false;
  double I_min = 0.0, I_max = 0.0;  // calibrated range
  std::string best_friction_law;    // "eq2" or "eq3", by the smaller reduced chi^2
  std::string verdict;              // one line: which law fits best over which range
  double total_wall_seconds = 0.0;
};

/// Sorts runs into points and rejections and fits the laws; InputError when too few points remain.
RheologyCalibration calibrate_rheology(const std::vector<ChutePointInput>& runs);

/// The law the fits give (theta_min = atan(mu_min) of Eq. 3, or of Eq. 2 when Eq. 3 could not be
/// fitted) and a dense monotone table of the best friction law over the calibrated range.
Rheology rheology_from_calibration(const RheologyCalibration& calibration);

}  // namespace wallforce::calib
