#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/folder_lock.hpp"
#include "src/cli/commands.hpp"
#include "src/report/sweep_output.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce::cli {

int run_sweep(const SceneInput& input, const std::string& theta_range, const std::optional<std::string>& out_dir,
              bool json) {
  const auto start = std::chrono::steady_clock::now();
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const ControlVolumeScene wall = build_control_volume_scene(scene);
  const std::vector<double> thetas = parse_slope_range(theta_range);
  const std::filesystem::path folder = out_dir ? std::filesystem::path(*out_dir) : wall.output_dir;
  const FolderLock lock(folder);  // one run per output folder, refused before anything is computed
  const SlopeSweep sweep = run_slope_sweep(wall, thetas);
  if (sweep.points.empty())
    throw ModelDomainError("no slope of " + theta_range + " is inside the model's domain; first reason: " +
                           sweep.skipped.front().reason);
  const SweepFiles files =
      write_sweep_outputs(sweep, wall, folder, make_provenance(input.command_line, scene.resolved_toml()));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  for (const SkippedSlope& s : sweep.skipped)
    std::cerr << fmt::format("warning: theta = {:.4g} deg skipped: {}\n", s.theta * 180.0 / M_PI, s.reason);
  std::size_t extrapolated = 0;
  for (const SweepPoint& p : sweep.points) extrapolated += p.prediction.closure.extrapolated;
  if (extrapolated > 0)
    std::cerr << fmt::format("warning: {} slope(s) outside the closure file's calibrated slopes [{:.4g}, {:.4g}] deg "
                             "were extrapolated (closure.outside_range = \"extrapolate\")\n",
                             extrapolated, wall.closure.theta_valid_min * 180.0 / M_PI,
                             wall.closure.theta_valid_max * 180.0 / M_PI);
  if (!files.plot_warning.empty()) std::cerr << "warning: " << files.plot_warning << "\n";
  if (json) {
    nlohmann::ordered_json j;
    j["model"] = "control_volume";
    j["slopes"] = sweep.points.size();
    j["skipped"] = sweep.skipped.size();
    j["csv"] = files.csv.string();
    j["hdf5"] = files.hdf5.string();
    j["png"] = nlohmann::json::array();
    for (const auto& p : files.pngs) j["png"].push_back(p.string());
    j["wall_seconds"] = seconds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << fmt::format("swept {} slopes ({} skipped) in {:.3f} s\n  {}\n  {}\n", sweep.points.size(),
                             sweep.skipped.size(), seconds, files.csv.string(), files.hdf5.string());
    for (const auto& p : files.pngs) std::cout << "  " << p.string() << "\n";
  }
  return 0;
}

}  // namespace wallforce::cli
