#pragma once
// Figures and summary of a calibration: mu*(I) and phi(I) with error bars and the fitted laws (like
// Fig. 2 of Faug et al. 2009), and the JSON of `wallforce calibrate --json`.
#include <filesystem>
#include <string>
#include <vector>

#include "calib/rheology_calibration.hpp"

namespace wallforce {

/// PNGs beside the rheology file; returns their paths (empty, with `warning` set, without gnuplot).
std::vector<std::filesystem::path> write_calibration_plots(const calib::RheologyCalibration& calibration,
                                                           const std::filesystem::path& folder, std::string& warning);

std::string calibration_summary_json(const calib::RheologyCalibration& calibration, const std::filesystem::path& file,
                                     std::size_t ran, std::size_t reused);

}  // namespace wallforce
