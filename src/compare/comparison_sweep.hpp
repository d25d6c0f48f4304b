#pragma once
// A comparison slope by slope (`wallforce compare --sweep theta=16:32:2`): the scene re-read at each
// slope, every model run (or the DEM record read from disk), slopes where no model answers kept with
// the reason.
#include <functional>
#include <string>
#include <vector>

#include "src/compare/model_comparison.hpp"

namespace wallforce {

struct ComparisonSweep {
  std::vector<ModelComparison> slopes;
  std::vector<std::pair<double, std::string>> skipped;  // deg, reason
};

/// "theta=start:stop:step" (deg) -> slopes in degrees; InputError names the flag.
std::vector<double> parse_sweep_spec(const std::string& spec);

/// `compare` is compare_models or compare_within_tolerance with their other arguments bound.
ComparisonSweep compare_sweep(const std::function<Scene(double theta_deg)>& scene_at,
                              const std::vector<double>& thetas_deg,
                              const std::function<ModelComparison(const Scene&)>& compare,
                              const std::function<void(double fraction_done)>& progress = {});

/// The answers of one model along the sweep, with the comparison each came from.
struct ModelSeries {
  std::string model;
  std::vector<const ModelAnswer*> answers;
  std::vector<const ModelComparison*> slopes;
};
std::vector<ModelSeries> series_by_model(const ComparisonSweep& sweep);

}  // namespace wallforce
