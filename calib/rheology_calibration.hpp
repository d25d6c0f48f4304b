#pragma once
// A rheology calibration from steady uniform chute flows (Faug et al. 2009, Sec. II B 1): the accepted
// points (I, mu* = tan(theta), phi) with their standard errors, the runs rejected and why, the fits of
// Eqs. 2, 3 and 6 with covariances, the law and dense table they give the continuum models, and which
// law describes the points best.
#include <optional>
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

/// One slope of an h_stop measurement (dem/hstop_scene.hpp): the bisection's bracket.
struct HstopPointInput {
  double theta_deg = 0.0;
  double hstop_over_d = 0.0, bracket_low_over_d = 0.0, bracket_high_over_d = 0.0;
  bool bracketed = false;
  double wall_seconds = 0.0;
};

/// h_stop(theta) in the calibration (Fig. 1a): the bracketed slopes, the free fit of
/// h_stop/d = B (theta_max - theta)/(theta - theta_min) (theta_min, theta_max, B), and B with the friction
/// law's theta_min and theta_max held (the B a continuum model uses with that law).
struct HstopCalibration {
  std::vector<HstopPointInput> slopes;   // every slope measured
  std::optional<FitResult> free_fit;     // >= 4 bracketed slopes that determine it (angles around them, SE < value)
  double B = 0.0, B_se = 0.0;            // with the law's angles; 0 when no slope is usable
  std::size_t B_points = 0;              // bracketed slopes inside (theta_min, theta_max) of the law
};

/// The h_stop fits of the measured slopes; `law` gives the angles B is fitted with.
HstopCalibration calibrate_hstop(const std::vector<HstopPointInput>& slopes, const RheologyLaw& law);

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
  HstopCalibration hstop;
};

/// Sorts runs into points and rejections and fits the laws; InputError when too few points remain.
/// With h_stop slopes, also fits the h_stop law (HstopCalibration).
RheologyCalibration calibrate_rheology(const std::vector<ChutePointInput>& runs,
                                       const std::vector<HstopPointInput>& hstop = {});

/// The law the fits give (theta_min = atan(mu_min) of Eq. 3, or of Eq. 2 when Eq. 3 could not be
/// fitted) and a dense monotone table of the best friction law over the calibrated range.
Rheology rheology_from_calibration(const RheologyCalibration& calibration);

}  // namespace wallforce::calib
