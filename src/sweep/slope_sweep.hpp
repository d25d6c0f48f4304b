#pragma once
// A slope sweep of the control-volume model: the scene's inflow rule gives the incoming flow at each
// slope; slopes outside the model's domain are kept with the reason instead of a value.
#include <cmath>
#include <string>
#include <vector>

#include "src/scene/control_volume_scene.hpp"

namespace wallforce {

struct SweepPoint {
  ApproachFlow flow;
  WallForcePrediction prediction;
};

struct SkippedSlope {
  double theta;  // rad
  std::string reason;
};

struct SlopeSweep {
  std::vector<SweepPoint> points;
  std::vector<SkippedSlope> skipped;
};

/// An angle in radians back in degrees as a user writes them: deg -> rad -> deg leaves 29.999999999999996
/// for 30 and 16.000000001 for a swept 16, so the result is rounded to 1e-9 deg.
inline double degrees_as_written(double rad) { return std::round(rad * 180.0 / M_PI * 1e9) / 1e9; }

/// "start:stop:step" in degrees, stop included (to round-off); InputError names `flag` (as the user wrote
/// it, e.g. "--theta" or "--sweep theta=") and the range.
std::vector<double> parse_slope_range(const std::string& spec, const std::string& flag = "--theta");

SlopeSweep run_slope_sweep(const ControlVolumeScene& scene, const std::vector<double>& thetas);

}  // namespace wallforce
