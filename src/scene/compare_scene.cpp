#include "src/scene/compare_scene.hpp"

namespace wallforce {

void declare_compare_scene_keys(SceneSchema& s) {
  s.optional_text("compare.dem_data",
                  "DEM wall data set (wall_sweep.h5 or its folder, `wallforce dem wall-sweep`), relative to the scene "
                  "file; the comparator reads the DEM answer there instead of re-running the DEM")
      .optional_text("compare.dem_heldout",
                     "DEM wall data set of slopes no fit has seen (same form as compare.dem_data), relative to the "
                     "scene file; `cross-validate` reports every model's error at each of its slopes apart")
      .optional_text("compare.validation_set",
                     "validation set (`wallforce cross-validate --record`), relative to the scene file; "
                     "`compare --tolerance` chooses a model from it")
      .text("compare.inflow", "dem", {"dem", "scene"},
            "incoming flow of the continuum models: the DEM control flow measured at S1 (h1, u1, phi1, H) where "
            "the DEM data set has the slope, as the paper feeds its model (Sec. IV), or the scene's inflow rule")
      .text("compare.bands", "cheap", {"none", "cheap", "all"},
            "prediction bands from the rheology fit covariance: none, only for models whose 2p extra runs cost "
            "less than compare.band_cost_limit_s, or all")
      .real("compare.band_cost_limit_s", "s", 2.0, Range::positive(), "cost limit of a 'cheap' band")
      .real("compare.dem_theta_tolerance_deg", "deg", 0.01, Range::positive(),
            "a DEM record answers a scene whose slope is this close to its own")
      .boolean("compare.run_dem", false,
               "where no DEM record answers, run the DEM wall scene ([wall_dem], minutes to hours) in "
               "<scene.output_dir>/dem_wall/theta_<deg>/ (resumable) instead of reporting no answer");
}

CompareSettings build_compare_settings(const Scene& scene) {
  CompareSettings c;
  const auto path = [&](const char* key) -> std::optional<std::filesystem::path> {
    if (!scene.has(key)) return std::nullopt;
    std::filesystem::path p = scene.text(key);
    return p.is_relative() ? scene.folder() / p : p;
  };
  c.dem_data = path("compare.dem_data");
  c.dem_heldout = path("compare.dem_heldout");
  c.validation_set = path("compare.validation_set");
  c.inflow = scene.text("compare.inflow") == "dem" ? InflowSource::dem : InflowSource::scene;
  const std::string bands = scene.text("compare.bands");
  c.bands = bands == "none" ? BandPolicy::none : bands == "all" ? BandPolicy::all : BandPolicy::cheap;
  c.band_cost_limit = scene.real("compare.band_cost_limit_s");
  c.dem_theta_tolerance_deg = scene.real("compare.dem_theta_tolerance_deg");
  c.run_dem = scene.boolean("compare.run_dem");
  return c;
}

}  // namespace wallforce
