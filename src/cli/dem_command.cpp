#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "src/cli/commands.hpp"
#include "src/cli/progress_line.hpp"
#include "src/runners/chute_runner.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"

namespace wallforce::cli {

int run_dem_chute(const SceneInput& input, const std::optional<std::string>& out_dir, bool resume, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const dem::ChuteConfig config = build_chute_config(scene);
  ProgressLine progress("dem chute", "particle-steps/s");
  ChuteRunOptions options;
  options.folder = out_dir ? std::filesystem::path(*out_dir)
                           : (scene.has("scene.output_dir") ? std::filesystem::path(scene.text("scene.output_dir"))
                                                            : std::filesystem::path("out") / "dem_chute");
  options.checkpoint_interval = dem_checkpoint_interval(scene);
  options.resume = resume;
  options.provenance = make_provenance(input.command_line, scene.resolved_toml());
  options.progress = [&](double fraction, double rate) { progress.update(fraction, rate); };
  options.started = [](const dem::ChuteResult& r) {
    std::cerr << fmt::format(
        "dem chute: {} flowing + {} base grains, t_c = {:.4g} s, t_c/dt = {:.3g} (stability limit dt <= {:.3g} s)\n",
        r.flowing_grains, r.base_grains, r.collision_time, r.collision_time_over_dt, r.time_step_limit);
  };
  const ChuteRunOutcome run = run_chute_in_folder(config, options);
  progress.finish();
  const dem::ChuteResult& result = run.result;
  if (json) {
    std::cout << chute_summary_json(config, result, run.steps, run.steps_this_call, run.wall_seconds) << "\n";
  } else {
    std::cout << fmt::format("theta = {:g} deg: h/d = {:.3f}, u = {:.4g} +- {:.2g} m/s, I = {:.4g} +- {:.2g}, "
                             "phi_3D = {:.4f} +- {:.2g}, tau/sigma = {:.4f} +- {:.2g} (tan theta = {:.4f})\n",
                             config.slope_deg, result.flow_depth.mean / config.material.diameter,
                             result.mean_velocity.mean, result.mean_velocity.standard_error,
                             result.inertial_number.mean, result.inertial_number.standard_error,
                             result.phi_3d_bulk.mean, result.phi_3d_bulk.standard_error,
                             result.bulk_stress_ratio.mean, result.bulk_stress_ratio.standard_error,
                             std::tan(config.slope_deg * M_PI / 180.0));
    std::cout << "  " << run.files.results.string() << "\n  " << run.files.xdmf.string() << "\n  "
              << run.checkpoint.string() << "\n";
  }
  return 0;
}

}  // namespace wallforce::cli
