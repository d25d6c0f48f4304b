#include "src/runners/wall_sweep.hpp"

#include <fmt/format.h>

#include <mutex>
#include <optional>

#include "core/error.hpp"
#include "src/runners/job_pool.hpp"
#include "src/runners/wall_runner.hpp"
#include "src/scene/dem_scene.hpp"

namespace wallforce {

std::filesystem::path wall_sweep_run_folder(const std::filesystem::path& folder, double theta_deg) {
  return folder / fmt::format("theta_{:g}", theta_deg);
}

WallSweep run_wall_sweep(const std::function<Scene(const std::vector<std::string>&)>& load_scene,
                         const std::vector<double>& slopes, const std::filesystem::path& folder,
                         const std::string& command_line, const std::function<void(const WallSweepEvent&)>& on_event) {
  WallSweep out;
  std::vector<std::optional<WallSummary>> results(slopes.size());
  std::mutex lock;
  const Scene scene = load_scene({});
  const double growth = scene.real("wall_dem.upstream_growth");
  if (growth > 0.0 && growth < 1.2)
    throw InputError(fmt::format("wall_dem.upstream_growth = {} must be 0 or in [1.2, 4]", growth));
  const auto job = [&](std::size_t k) {
    const double theta = slopes[k];
    WallSweepEvent event{k, slopes.size(), theta, "", 0.0};
    const std::filesystem::path run_folder = wall_sweep_run_folder(folder, theta);
    try {
      // Attempt k runs in a channel `growth` times longer than attempt k - 1's (its upstream_min raised),
      // while the influence zone reached the inlet and the cap upstream_max_over_d allows.
      std::vector<std::string> extra{fmt::format("slope.theta_deg={:.17g}", theta), "dem.threads=1"};
      std::filesystem::path attempt_folder = run_folder;
      bool any_ran = false;
      for (int attempt = 0;; ++attempt) {
        const Scene one = load_scene(extra);
        const dem::WallConfig config = build_wall_dem_config(one);
        const std::filesystem::path result_file = attempt_folder / "wall.h5";
        if (std::filesystem::exists(result_file)) {
          results[k] = read_wall_summary(result_file);
        } else {
          WallRunOptions options;
          options.folder = attempt_folder;
          options.checkpoint_interval = dem_checkpoint_interval(one);
          options.resume = true;
          options.particles = one.boolean("wall_dem.particles");
          options.provenance = make_provenance(command_line, one.resolved_toml());
          results[k] = run_wall_in_folder(config, options).summary;
          any_ran = true;
        }
        const double d = config.control.material.diameter;
        const double channel = std::round(results[k]->L_channel / d);
        const double longer = std::ceil(growth * channel);
        if (growth == 0.0 || results[k]->inlet_reached == 0.0 || channel >= config.upstream_max_over_d) break;
        extra.push_back(fmt::format("wall_dem.upstream_min_over_d={:.17g}", std::min(longer, config.upstream_max_over_d)));
        attempt_folder = run_folder / fmt::format("channel_{}", attempt + 1);
      }
      event.what = any_ran ? "finished" : "reused";
      event.wall_seconds = results[k]->wall_seconds;
    } catch (const std::exception& e) {
      event.what = std::string("failed: ") + e.what();
      std::lock_guard<std::mutex> guard(lock);
      out.failures.emplace_back(theta, e.what());
    }
    std::lock_guard<std::mutex> guard(lock);
    if (event.what == "reused") ++out.reused;
    if (event.what == "finished") ++out.ran;
    if (on_event) on_event(event);
  };
  for (double theta : slopes)  // every slope's scene is checked before any run starts
    build_wall_dem_config(load_scene({fmt::format("slope.theta_deg={:.17g}", theta)}));
  run_job_pool(slopes.size(), static_cast<std::size_t>(scene.integer("wall_dem.workers")), job);
  for (const auto& r : results)
    if (r) out.runs.push_back(*r);
  return out;
}

}  // namespace wallforce
