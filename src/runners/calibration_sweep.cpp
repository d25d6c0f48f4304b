#include "src/runners/calibration_sweep.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <mutex>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"
#include "dem/lammps_deck.hpp"
#include "src/report/hstop_output.hpp"
#include "src/runners/chute_runner.hpp"
#include "src/runners/job_pool.hpp"
#include "src/runners/text_file.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"

namespace wallforce {
namespace {

struct PlannedRun {
  double theta_deg, depth_over_d;  // depth 0: an h_stop measurement at this slope
  std::filesystem::path folder;
};

// A finished run is reused only if it was made with this calibration's material, contact law and
// numerics: its folder's name says only the slope and depth, and a rerun with another friction
// coefficient used to reuse every run and label the old data with the new material (issue 18). The
// keys compared are the table's (`keys`) but those the plan sets per run; a key the run's version
// did not declare yet is skipped.
template <class Config>
void require_made_with_this_scene(const std::filesystem::path& result, const ParameterTable<Config>& keys,
                                  const Scene& scene) {
  const Hdf5Reader h5(result);
  const std::optional<std::string> stored = h5.read_string_attribute("/", "scene_toml");
  if (!stored)
    throw InputError("run '" + result.string() + "' records no scene, so it cannot be checked for reuse: remove "
                     "its folder to run it again");
  const std::map<std::string, SceneValue> then = scene_values_in(scene_keys(), *stored, result.string());
  for (const auto& e : keys.entries()) {
    const std::string& key = e.spec.path;
    if (key == "slope.theta_deg" || key == "chute.depth_over_d" || key == "chute.grain_count" || key == "dem.threads")
      continue;
    const std::optional<SceneValue> now = scene.value_of(key);
    const auto it = then.find(key);
    if (!now || it == then.end() || it->second == *now) continue;
    throw InputError(fmt::format("run folder '{}' was made with {} = {}, this calibration has {} = {}: give "
                                 "another --runs folder, or remove that run to redo it",
                                 result.parent_path().string(), key, format_scene_value(it->second), key,
                                 format_scene_value(*now)));
  }
}

calib::ChutePointInput point_from(const ChuteSummary& s, double depth_over_d) {
  calib::ChutePointInput p;
  p.theta_deg = s.theta_deg;
  p.depth_over_d = depth_over_d;
  p.steady_reached = s.steady_reached;
  p.arrested = s.arrested;
  p.I = s.I;
  p.I_se = s.I_se;
  p.phi = s.phi;
  p.phi_se = s.phi_se;
  p.basal_friction = s.basal_friction;
  p.basal_friction_se = s.basal_friction_se;
  p.wall_seconds = s.wall_seconds;
  return p;
}

/// The LAMMPS dump of a run folder imported into its chute.h5 (the same file our engine writes).
std::filesystem::path import_lammps_run(const dem::ChuteConfig& config, const std::filesystem::path& folder,
                                        const Provenance& provenance) {
  const std::filesystem::path dump_file = folder / "dump.txt";
  const dem::ChuteCheckpoint built = dem::chute_build(config);
  std::ifstream in(dump_file);
  if (!in) throw InputError("cannot read '" + dump_file.string() + "'");
  try {
    const std::vector<dem::LammpsDumpFrame> frames = dem::lammps_dump_read(in, dump_file.string(), config.material.shape);
    const dem::ChuteResult result = dem::chute_result_from_frames(built, frames);
    if (!result.finished)
      throw InputError(fmt::format("LAMMPS dump '{}' ends at t = {:g} s, before the averaging window ends "
                                   "(steady at {:g} s + {:g} s): was lmp interrupted?",
                                   dump_file.string(), result.series.time.empty() ? 0.0 : result.series.time.back(),
                                   result.steady_time, config.averaging_time));
    return write_chute_outputs(config, result, frames.back().grains,
                               static_cast<double>(frames.back().timestep) * config.time_step, 0.0, folder, provenance)
        .results;
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string(e.what()).find(dump_file.string()) == std::string::npos
                         ? "LAMMPS dump '" + dump_file.string() + "': " + e.what()
                         : std::string(e.what()));
  }
}

}  // namespace

CalibrationSweep run_calibration_sweep(const Scene& scene, const std::filesystem::path& runs_folder,
                                       const std::string& command_line,
                                       const std::function<void(const CalibrationSweepEvent&)>& on_event) {
  if (!scene.has("calibrate.slopes_deg")) scene.fail("calibrate.slopes_deg", "wallforce calibrate needs the slopes to run");
  const std::vector<double> depths = scene.has("calibrate.depths_over_d") ? scene.real_list("calibrate.depths_over_d")
                                                                          : std::vector<double>{scene.real("chute.depth_over_d")};
  std::vector<PlannedRun> plan;
  for (double depth : depths)
    for (double theta : scene.real_list("calibrate.slopes_deg"))
      plan.push_back({theta, depth, runs_folder / fmt::format("theta_{:g}_h_{:g}", theta, depth)});
  if (scene.boolean("calibrate.hstop"))
    for (double theta : hstop_slopes(scene)) {
      build_hstop_config(scene, theta);  // checks the bracket keys up front
      plan.push_back({theta, 0.0, runs_folder / fmt::format("hstop_theta_{:g}", theta)});
    }
  const dem::ChuteConfig base = build_chute_config(scene);  // checks every shared key once, up front
  const bool lammps = scene.text("calibrate.engine") == "lammps";

  CalibrationSweep out;
  std::vector<std::optional<calib::ChutePointInput>> results(plan.size());
  std::vector<std::optional<calib::HstopPointInput>> hstop_results(plan.size());
  std::mutex lock;
  const auto job = [&](std::size_t k) {
    {
      const PlannedRun& r = plan[k];
      CalibrationSweepEvent event{k, plan.size(), r.theta_deg, r.depth_over_d, "", 0.0};
      try {
        const std::filesystem::path hstop_file = r.folder / "hstop.h5";
        const std::filesystem::path result_file = r.folder / "chute.h5";
        if (r.depth_over_d == 0.0 && std::filesystem::exists(hstop_file)) {
          require_made_with_this_scene(hstop_file, dem::hstop_parameters(), scene);
          hstop_results[k] = read_hstop_file(hstop_file).at(0);
          event.what = "reused";
          event.wall_seconds = hstop_results[k]->wall_seconds;
        } else if (r.depth_over_d == 0.0) {
          dem::HstopConfig config = build_hstop_config(scene, r.theta_deg);
          config.chute.threads = 1;  // parallelism is across runs
          const auto start = std::chrono::steady_clock::now();
          const dem::HstopResult measured = dem::hstop_measure(config);
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          hstop_results[k] = hstop_point(r.theta_deg, measured, seconds);
          calib::HstopCalibration one;
          one.slopes = {*hstop_results[k]};
          std::filesystem::create_directories(r.folder);
          write_hstop_file(hstop_file, one,
                           make_provenance(command_line, scene.resolved_toml() +
                                                             fmt::format("\n# calibration h_stop: theta_deg = {:g}\n", r.theta_deg)));
          event.what = "finished";
          event.wall_seconds = seconds;
        } else if (std::filesystem::exists(result_file)) {
          require_made_with_this_scene(result_file, dem::chute_parameters(), scene);
          results[k] = point_from(read_chute_summary(result_file), r.depth_over_d);
          event.what = "reused";
          event.wall_seconds = results[k]->wall_seconds;
        } else {
          dem::ChuteConfig config = base;
          config.slope_deg = r.theta_deg;
          config.depth_over_d = r.depth_over_d;
          config.grain_count = 0;
          config.threads = 1;  // parallelism is across runs
          const Provenance provenance = make_provenance(
              command_line, scene.resolved_toml() + fmt::format("\n# calibration run: theta_deg = {:g}, depth_over_d = {:g}\n",
                                                                r.theta_deg, r.depth_over_d));
          if (!lammps) {
            ChuteRunOptions options;
            options.folder = r.folder;
            options.checkpoint_interval = dem_checkpoint_interval(scene);
            options.resume = true;
            options.provenance = provenance;
            const ChuteRunOutcome run = run_chute_in_folder(config, options);
            results[k] = point_from(read_chute_summary(run.files.results), r.depth_over_d);
            event.what = "finished";
            event.wall_seconds = run.wall_seconds;
          } else if (std::filesystem::exists(r.folder / "dump.txt")) {
            results[k] = point_from(read_chute_summary(import_lammps_run(config, r.folder, provenance)), r.depth_over_d);
            event.what = "imported";
          } else {
            std::filesystem::create_directories(r.folder);
            if (!std::filesystem::exists(r.folder / "in.chute")) {
              const dem::LammpsDeck deck = dem::lammps_chute_deck(dem::chute_build(config));
              write_text_file(r.folder / "chute.data", deck.data);
              write_text_file(r.folder / "in.chute", deck.input);
            }
            event.what = "awaiting LAMMPS: cd '" + r.folder.string() + "' && lmp -in in.chute";
          }
        }
      } catch (const std::exception& e) {
        event.what = std::string("failed: ") + e.what();
        std::lock_guard<std::mutex> guard(lock);
        out.failures.push_back({r.theta_deg, r.depth_over_d, e.what()});
      }
      std::lock_guard<std::mutex> guard(lock);
      if (event.what == "reused") ++out.reused;
      if (event.what == "finished") ++out.ran;
      if (event.what == "imported") ++out.imported;
      if (event.what.rfind("awaiting LAMMPS", 0) == 0) out.awaiting_lammps.push_back(r.folder);
      if (on_event) on_event(event);
    }
  };
  run_job_pool(plan.size(), static_cast<std::size_t>(scene.integer("calibrate.workers")), job);
  for (const auto& r : results)
    if (r) out.runs.push_back(*r);
  for (const auto& h : hstop_results)
    if (h) out.hstop.push_back(*h);
  return out;
}

}  // namespace wallforce
