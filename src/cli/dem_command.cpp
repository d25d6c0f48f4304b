#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <sstream>

#include "src/base/error.hpp"
#include "src/checkpoint/chute_checkpoint_file.hpp"
#include "src/cli/commands.hpp"
#include "src/cli/progress_line.hpp"
#include "src/report/chute_output.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"

namespace wallforce::cli {
namespace {

// Keys that may differ between a run and its resumption: they change neither the physics nor the
// result (threads: results are identical for any thread count).
std::string scene_for_resume(const std::string& toml) {
  std::string out, line;
  std::istringstream in(toml);
  while (std::getline(in, line))
    if (line.rfind("checkpoint_interval_s", 0) != 0 && line.rfind("threads", 0) != 0 && line.rfind("output_dir", 0) != 0)
      out += line + "\n";
  return out;
}

}  // namespace

int run_dem_chute(const SceneInput& input, const std::optional<std::string>& out_dir, bool resume, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const dem::ChuteConfig config = build_chute_config(scene);
  const std::filesystem::path folder =
      out_dir ? std::filesystem::path(*out_dir)
              : (scene.has("scene.output_dir") ? std::filesystem::path(scene.text("scene.output_dir"))
                                               : std::filesystem::path("out") / "dem_chute");
  const std::filesystem::path checkpoint_path = folder / "chute.checkpoint.h5";
  const Provenance provenance = make_provenance(input.command_line, scene.resolved_toml());

  dem::ChuteCheckpoint start;
  if (resume && std::filesystem::exists(checkpoint_path)) {
    std::string stored_scene;
    start = read_chute_checkpoint(checkpoint_path, stored_scene);
    if (scene_for_resume(stored_scene) != scene_for_resume(scene.resolved_toml()))
      throw InputError("--resume: checkpoint '" + checkpoint_path.string() +
                       "' was made with another scene; resume with the same keys or start afresh without --resume");
    start.config = config;
  } else {
    start = dem::chute_build(config);
  }

  std::optional<dem::ChuteRunner> runner;
  try {
    runner.emplace(std::move(start));
  } catch (const std::invalid_argument& e) {  // the time-step stability check names its limit
    throw InputError(scene.source() + ": key 'dem.time_step_s': " + e.what());
  }
  const dem::ChuteResult initial = runner->result();
  std::cerr << fmt::format("dem chute: {} flowing + {} base grains, t_c = {:.4g} s, t_c/dt = {:.3g} (stability limit dt <= {:.3g} s)\n",
                           initial.flowing_grains, initial.base_grains, initial.collision_time,
                           initial.collision_time_over_dt, initial.time_step_limit);

  const auto wall_start = std::chrono::steady_clock::now();
  auto last_checkpoint = wall_start;
  const std::uint64_t first_step = runner->engine().state().step;
  const auto chunk = static_cast<std::uint64_t>(std::max(1.0, std::round(10.0 * config.sample_interval / config.time_step)));
  ProgressLine progress("dem chute", "particle-steps/s");
  try {
    while (!runner->finished()) {
      runner->run(chunk, [&](double fraction, double rate) { progress.update(fraction, rate); });
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_checkpoint).count() > dem_checkpoint_interval(scene)) {
        write_chute_checkpoint(checkpoint_path, runner->checkpoint(), provenance);
        last_checkpoint = now;
      }
    }
  } catch (const std::runtime_error& e) {
    progress.finish();
    throw RunFailure(std::string(e.what()) + (std::filesystem::exists(checkpoint_path)
                                                  ? "; the last checkpoint is kept in '" + checkpoint_path.string() + "'"
                                                  : "; no checkpoint had been written yet"));
  }
  progress.finish();
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  write_chute_checkpoint(checkpoint_path, runner->checkpoint(), provenance);
  const dem::ChuteResult result = runner->result();
  const ChuteFiles files = write_chute_outputs(config, result, runner->engine().state().grains, runner->engine().time(),
                                               folder, provenance);
  const std::uint64_t steps = runner->engine().state().step - first_step;
  if (json) {
    std::cout << chute_summary_json(config, result, steps, wall_seconds) << "\n";
  } else {
    std::cout << fmt::format("theta = {:g} deg: h/d = {:.3f}, u = {:.4g} +- {:.2g} m/s, I = {:.4g} +- {:.2g}, "
                             "phi_3D = {:.4f} +- {:.2g}, tau/sigma = {:.4f} +- {:.2g} (tan theta = {:.4f})\n",
                             config.slope_deg, result.flow_depth.mean / config.material.diameter,
                             result.mean_velocity.mean, result.mean_velocity.standard_error,
                             result.inertial_number.mean, result.inertial_number.standard_error,
                             result.phi_3d_bulk.mean, result.phi_3d_bulk.standard_error,
                             result.bulk_stress_ratio.mean, result.bulk_stress_ratio.standard_error,
                             std::tan(config.slope_deg * M_PI / 180.0));
    std::cout << "  " << files.results.string() << "\n  " << files.xdmf.string() << "\n  " << checkpoint_path.string() << "\n";
  }
  return 0;
}

}  // namespace wallforce::cli
