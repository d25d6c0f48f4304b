#include "src/scene/dem_scene.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace wallforce {

void declare_dem_scene_keys(SceneSchema& s) {
  // The DEM stage declares the keys of its own structs (dem::*_parameters()); what is declared here
  // configures the application around a run: checkpoints, workers, outputs, the calibration sweep.
  dem::grain_material_parameters().declare(s);
  dem::base_roughness_parameters().declare(s);
  dem::contact_target_parameters().declare(s);
  dem::chute_parameters().declare(s);
  s.real("dem.checkpoint_interval_s", "s", 60.0, Range::positive(), "wall-clock seconds between checkpoints");
  dem::wall_parameters().declare(s);
  s.integer("wall_dem.workers", 0, Range::closed(0, 256), "slopes run at once by wall-sweep; 0: one per core")
      .boolean("wall_dem.particles", true, "write the final particle snapshot (particles.h5 + .xdmf)")
      .real("wall_dem.upstream_growth", "1", 0.0, Range::closed(0.0, 4.0),
            "wall-sweep: a slope whose influence zone reached the inlet runs again in a channel this many times "
            "longer (folder theta_<deg>/channel_<k>), until it does not or the channel is upstream_max_over_d; "
            "0: no growth (values in (0, 1.2) are refused)");
  dem::reservoir_feed_parameters().declare(s);
  s.optional_real_list("calibrate.slopes_deg", "deg", Range::open(0.0, 90.0),
                       "slopes of the calibration's chute flows (wallforce calibrate)")
      .optional_real_list("calibrate.depths_over_d", "1", Range::positive(),
                          "target depths h/d of the calibration's chute flows; default [chute.depth_over_d]")
      .text("calibrate.engine", "ours", {"ours", "lammps"},
            "DEM of the chute runs: ours, or LAMMPS (decks exported per run folder, their dump.txt imported; "
            "docs/calibration.md)")
      .integer("calibrate.workers", 0, Range::closed(0, 256), "chute runs at once; 0: one per core")
      .boolean("calibrate.hstop", false,
               "also measure h_stop at hstop.slopes_deg and fit h_stop/d = B (theta_max - theta)/(theta - theta_min)");
  s.optional_real_list("hstop.slopes_deg", "deg", Range::open(0.0, 90.0),
                       "slopes of the h_stop measurement (wallforce dem hstop); default [slope.theta_deg]");
  dem::hstop_parameters().declare(s);
  s.optional_real("hstop.length_over_d", "1", Range::at_least(10.0),
                  "periodic length of each trial, in d; default chute.length_over_d")
      .optional_real("hstop.max_trial_s", "s", Range::positive(),
                     "simulated time after which a trial that has not stopped counts as flowing; default "
                     "chute.max_transient_s");
}

dem::HstopConfig build_hstop_config(const Scene& scene, double theta_deg) {
  dem::HstopConfig h;
  h.chute = build_chute_config(scene);
  h = dem::hstop_parameters().read(scene, h);
  h.chute.slope_deg = theta_deg;
  try {
    dem::hstop_validate(h);
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.source() + ": " + e.what());
  }
  if (scene.has("hstop.length_over_d")) h.chute.length_over_d = scene.real("hstop.length_over_d");
  if (scene.has("hstop.max_trial_s")) h.chute.max_transient = scene.real("hstop.max_trial_s");
  return h;
}

std::vector<double> hstop_slopes(const Scene& scene) {
  if (!scene.has("hstop.slopes_deg")) return {scene.real("slope.theta_deg")};
  const std::vector<double> slopes = scene.real_list("hstop.slopes_deg");
  if (slopes.empty()) scene.fail("hstop.slopes_deg", "is empty: give at least one slope in (0, 90) deg");
  return slopes;
}

dem::ChuteConfig build_chute_config(const Scene& scene) {
  const dem::ChuteConfig c = dem::chute_parameters().read(scene);
  // Block averaging needs at least one sample per block, or the means and errors are empty.
  const double samples = c.averaging_time / c.sample_interval;
  if (samples < static_cast<double>(c.blocks))
    scene.fail("chute.averaging_time_s", fmt::format("holds {:.0f} samples of chute.sample_interval_s = {:g} s, fewer "
                                                     "than chute.blocks = {}; allowed: averaging_time_s >= {:g} s",
                                                     std::floor(samples), c.sample_interval, c.blocks,
                                                     static_cast<double>(c.blocks) * c.sample_interval));
  try {
    dem::chute_validate(c);  // cross-key checks: e with the damping law, the sampling windows
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.source() + ": " + e.what());  // the library names the scene key
  }
  return c;
}

dem::WallConfig build_wall_dem_config(const Scene& scene) {
  dem::WallConfig w;
  w.control = build_chute_config(scene);
  w = dem::wall_parameters().read(scene, w);
  // One wall-height key for every model: the DEM's H/d is derived from wall.height_m (not given: H = h1).
  if (scene.has("wall.height_m")) w.wall_height_over_d = scene.real("wall.height_m") / w.control.material.diameter;
  if (!(w.theta_min_deg < w.control.slope_deg))
    scene.fail("wall_dem.theta_min_deg", fmt::format("= {:g} deg must be below slope.theta_deg = {:g} deg: the "
                                                     "estimate L = H / tan(theta - theta_min) needs theta > theta_min",
                                                     w.theta_min_deg, w.control.slope_deg));
  try {
    dem::wall_validate(w);
  } catch (const std::invalid_argument& e) {
    throw InputError(scene.source() + ": " + e.what());
  }
  return w;
}

double dem_checkpoint_interval(const Scene& scene) { return scene.real("dem.checkpoint_interval_s"); }

}  // namespace wallforce
