#pragma once
// The h_stop file (schema wallforce.dem_hstop v1): one row per slope with the bisection bracket, and the
// fits when there are enough slopes. `wallforce dem hstop` writes one for its slopes; a calibration writes
// one per slope in its runs folder (hstop_theta_<deg>/hstop.h5), so an interrupted sweep reuses them.
#include <filesystem>
#include <vector>

#include "calib/rheology_calibration.hpp"
#include "dem/hstop_scene.hpp"
#include "core/provenance.hpp"

namespace wallforce {

calib::HstopPointInput hstop_point(double theta_deg, const dem::HstopResult& result, double wall_seconds);

void write_hstop_file(const std::filesystem::path& path, const calib::HstopCalibration& hstop,
                      const Provenance& provenance);
std::vector<calib::HstopPointInput> read_hstop_file(const std::filesystem::path& path);

}  // namespace wallforce
