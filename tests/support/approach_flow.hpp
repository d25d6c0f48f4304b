#pragma once
// A flow approaching the wall for the control-volume tests: slope in degrees, H = h1.
#include <cmath>

#include "control_volume/wall_force_model.hpp"

namespace wallforce::test {

inline ApproachFlow flow_at(double theta_deg, double h1 = 0.02, double u1 = 0.3, double phi = 0.55) {
  ApproachFlow f;
  f.theta = theta_deg * M_PI / 180.0;
  f.h1 = h1;
  f.u1 = u1;
  f.rho1 = phi * 2450.0;
  f.wall_height = h1;
  return f;
}

}  // namespace wallforce::test
