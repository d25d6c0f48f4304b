#pragma once
// Results of a DEM wall slope sweep: wall_sweep.h5 (schema "wallforce.dem_wall_sweep" version 1:
// /sweep/<field>, one value per slope, for every field of the wall JSON, each with its unit; /sweep/domain as
// strings; derived /sweep/F0_hydro and /sweep/Fn_over_F0_hydro) and the PNG figures of Figs. 4c, 6 and 7b.
#include <filesystem>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "src/report/wall_output.hpp"

namespace wallforce {

/// F0_hydro = (1/2) rho1 g cos(theta) h1^2 (Fig. 4c inset), N/m.
double hydrostatic_force(const WallSummary& s, double gravity);

std::filesystem::path write_wall_sweep(const std::vector<WallSummary>& runs, double gravity, double theta_min_deg,
                                       const std::filesystem::path& folder, const Provenance& provenance);

/// Draws the figures beside the file; returns the PNGs drawn (none, with `warning` set, without gnuplot).
std::vector<std::filesystem::path> write_wall_sweep_plots(const std::vector<WallSummary>& runs, double gravity,
                                                          double theta_min_deg, const std::filesystem::path& folder,
                                                          std::string& warning);

}  // namespace wallforce
