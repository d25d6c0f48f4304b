#pragma once
// The analytic model's Fn at each slope of a DEM wall sweep, with the paper's closure and with a
// calibrated one, against the DEM's Fn: the incoming flow (theta, h1, u1, rho1, H) is the DEM's own,
// beta = 5/4 and k = 1 as in the paper (Sec. IV B), closure kind final (Sec. IV A).
#include <string>
#include <vector>

#include "calib/closure_fits.hpp"
#include "calib/dead_zone_closure.hpp"
#include "calib/wall_sweep_file.hpp"

namespace wallforce {

struct ClosureForceComparison {
  std::vector<double> theta;                // rad, the sweep rows compared
  std::vector<double> Fn_dem, Fn_dem_se;    // N/m
  std::vector<double> Fn_paper, Fn_closure; // N/m; NaN where the model refused the slope
  std::vector<std::string> refused;         // why, per slope ("" where both answered)
  std::size_t compared = 0;                 // slopes where both models answered and the DEM has Fn
  double rms_relative_paper = NAN;          // rms of (Fn_model - Fn_DEM)/Fn_DEM over the compared slopes
  double rms_relative_closure = NAN;
  double mean_relative_change = NAN;        // mean of (Fn_closure - Fn_paper)/Fn_paper
  double max_abs_relative_change = NAN;     // max |Fn_closure - Fn_paper|/Fn_paper
};

ClosureForceComparison compare_closure_forces(const calib::WallSweep& sweep, const std::vector<std::size_t>& rows,
                                              const calib::DeadZoneClosure& paper,
                                              const calib::DeadZoneClosure& calibrated);

}  // namespace wallforce
