#pragma once
// Per slope, each model's flow along the bed against the DEM's (issue 16, item 1): the free surface and the
// dead zone's top (surface_theta_<deg>.png), and the basal friction (basal_friction_theta_<deg>.png), over
// the stretch upstream of the wall that the widest control volume spans (1.5 times it). Drawn for the slopes
// where the DEM's fields could be read (compare/bed_profile.hpp).
#include <filesystem>
#include <vector>

#include "src/compare/comparison_sweep.hpp"
#include "src/report/gnuplot_figure.hpp"

namespace wallforce {

// The figures' file names: prefix, slope as "{:g}", ".png" (the report pairs them by these).
inline constexpr const char* kSurfaceFigurePrefix = "surface_theta_";
inline constexpr const char* kFrictionFigurePrefix = "basal_friction_theta_";

/// Moving mean over `half_width` neighbours on each side (fewer at the ends), for the DEM's noisy
/// per-bin basal friction.
std::vector<double> running_mean(const std::vector<double>& v, std::size_t half_width);

std::vector<Figure> bed_profile_figures(const ComparisonSweep& sweep, const std::filesystem::path& folder);

}  // namespace wallforce
