#pragma once
// The influence-zone factor Pi of the influence-zone closure (wall_force_closure.hpp), one constant in the
// dense regime (theta <= theta_max) and one above it, fitted to a DEM wall reference whose measured momentum budget starts in
// undisturbed flow (issue 15): at each slope the DEM's weight less basal shear of the whole influence zone,
// F_wf = weight + basal shear, against the model's
//   F_wf = Pi rho1 g V0 (sin(theta) - mu_zm cos(theta)) - mu_zm N_jet          (Eq. 16 generalised)
// with V0, mu_zm and N_jet from the closure's own constants and the DEM's incoming flow. Linear in
// (Pi_dense, Pi_dilute), fitted by weighted least squares with GSL (calib/least_squares_fit.hpp), each residual
// weighted by 1/Fn^2 so that the fit minimises the relative error of the wall force it feeds, not the
// absolute error of the slopes with the largest forces; the covariance is scaled by the scatter (the
// relative weights are not measurement errors). Above theta_max the closure also needs S1's distance from the
// wall, where its accelerating incoming flow is taken (wall_free_inflow.hpp): the measured |S1_x| over the
// closure's L, averaged over the slopes of that regime.
#include <vector>

#include "calib/least_squares_fit.hpp"
#include "control_volume/wall_force_model.hpp"

namespace wallforce {

struct InfluenceZoneSlope {
  ApproachFlow flow;           // the DEM's control flow and wall
  double F_weight_friction = 0;  // N/m, measured: weight along the slope plus basal shear over S1..wall
  double Fn = 0;                 // N/m, the DEM's measured wall force: the scale each residual is judged by
  double S1_distance = 0;        // m, measured: the budget's S1 upstream of the wall (|S1_x|)
};

struct InfluenceZoneFit {
  calib::FitResult fit;           // parameters (Pi_dense, Pi_dilute); one where a regime has no slope
  double factor = 1.0, factor_se = 0.0;    // Pi_dense, theta <= theta_max
  double dilute = 1.0, dilute_se = 0.0;    // Pi_dilute, theta > theta_max (Pi_dense where no slope is there)
  double covariance[3] = {0, 0, 0};        // (00, 01, 11) of (Pi_dense, Pi_dilute), scaled by the scatter
  std::vector<double> Pi_measured;     // per slope: (F_wf + mu_zm N_jet) / (rho1 g V0 (sin - mu_zm cos))
  // S1's distance from the wall in units of the closure's L above theta_max: the mean of the slopes there
  // (all slopes where none is), with its standard error; per slope as measured
  double length_factor = 0.0, length_factor_se = 0.0;
  std::vector<double> length_measured;
};

/// `closure` gives the angles, L, V0, mu_zm and theta_max (its kind is taken as the influence-zone closure's);
/// InputError with fewer than 2 slopes or a slope the closure refuses.
InfluenceZoneFit fit_influence_zone(const std::vector<InfluenceZoneSlope>& slopes, ClosureParameters closure);

}  // namespace wallforce
