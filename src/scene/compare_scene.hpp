#pragma once
// The [compare] table: where the comparator finds recorded DEM wall results and the validation set,
// which incoming flow the continuum models get, and which prediction bands it computes.
#include <filesystem>
#include <optional>

#include "core/scene_schema.hpp"

namespace wallforce {

enum class InflowSource { dem, scene };
enum class BandPolicy { none, cheap, all };

struct CompareSettings {
  std::optional<std::filesystem::path> dem_data;        // wall_sweep.h5 or its folder
  std::optional<std::filesystem::path> dem_heldout;     // slopes no fit has seen (cross-validate)
  std::optional<std::filesystem::path> validation_set;  // validation_set.h5 (cross-validate --record)
  InflowSource inflow = InflowSource::dem;
  BandPolicy bands = BandPolicy::cheap;
  double band_cost_limit = 2.0;  // s: a "cheap" band is one whose model runs cost less than this in all
  double dem_theta_tolerance_deg = 0.01;
  bool run_dem = false;  // run the DEM wall scene where the data set has no record
};

void declare_compare_scene_keys(SceneSchema& schema);

/// Paths are resolved against the scene file's folder. InputError names the key at fault.
CompareSettings build_compare_settings(const Scene& scene);

}  // namespace wallforce
