#pragma once
// Figures and summaries of a closure calibration (`wallforce calibrate-closure`): like Fig. 6 (a)-(d)
// and Fig. 7(b) of Faug et al. (2009) — our DEM points, our fits and the paper's laws — and the
// analytic model's Fn with either closure against the DEM's (like Fig. 8a).
#include <filesystem>
#include <string>
#include <vector>

#include "calib/closure_fits.hpp"
#include "src/compare/closure_force_comparison.hpp"

namespace wallforce {

/// PNGs `<stem>_<figure>.png` in `folder`; returns their paths (empty, with `warning` set, without gnuplot).
std::vector<std::filesystem::path> write_closure_plots(const calib::ClosureCalibration& calibration,
                                                       const calib::WallSweep& sweep,
                                                       const ClosureForceComparison& forces,
                                                       const std::filesystem::path& folder, const std::string& stem,
                                                       std::string& warning);

/// The constants with their uncertainties beside the paper's, the checks of the paper's laws and
/// the force comparison.
std::string closure_summary_table(const calib::ClosureCalibration& calibration, const ClosureForceComparison& forces);
std::string closure_summary_json(const calib::ClosureCalibration& calibration, const ClosureForceComparison& forces,
                                 const std::filesystem::path& file, const std::vector<std::filesystem::path>& pngs);

}  // namespace wallforce
