#pragma once
// The DEM wall slope sweep: one wall run per slope, each in its own folder DIR/theta_<deg>/, run by a pool
// of workers (independent slopes in parallel, one thread each). A slope whose wall.h5 exists is reused, one
// with a checkpoint resumed, so a sweep interrupted or spread over sessions picks up where it stopped.
#include <filesystem>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/scene_schema.hpp"
#include "src/report/wall_output.hpp"

namespace wallforce {

struct WallSweepEvent {
  std::size_t index = 0, total = 0;
  double theta_deg = 0.0;
  std::string what;  // "reused", "finished", "failed: ..."
  double wall_seconds = 0.0;
};

struct WallSweep {
  std::vector<WallSummary> runs;  // in slope order, those that produced a result
  std::vector<std::pair<double, std::string>> failures;
  std::size_t reused = 0, ran = 0;
  std::size_t found = 0;  // slopes not asked for whose finished runs were found in the sweep's folder
};

std::filesystem::path wall_sweep_run_folder(const std::filesystem::path& folder, double theta_deg);
/// The run file of the attempt a growth chain stopped at, in a slope's (or seed's) folder: of folder/wall.h5,
/// channel_1/, channel_2/, ... (while those folders exist), the first whose result is clear of the inlet
/// (`reached_inlet(file)` false), else the last that holds one (an attempt is made only when the one before
/// reached the inlet; one that jammed there wrote no wall.h5); empty where none holds a result. The sweep's
/// growth stops at that same attempt, so a longer channel kept beside it is not taken instead.
std::filesystem::path growth_result_file(const std::filesystem::path& folder,
                                         const std::function<bool(const std::filesystem::path&)>& reached_inlet);
/// growth_result_file() with each result's own inlet_reached (/result; a file without it counts as reached).
std::filesystem::path growth_result_file(const std::filesystem::path& folder);

/// The runs of one slope with different seeds as one: every field averaged; Fn_ci (and Ft's, the budgets')
/// the root sum of squares of the runs' intervals over their number, widened to half the seed-to-seed range
/// where that is larger; Fn_seed_spread = that half range; steady only if all are, inlet reached if any is.
WallSummary merge_seed_runs(const std::vector<WallSummary>& runs);

/// `on_event` is called (from worker threads, serialised) as each run is reused, finishes or fails.
/// `load_scene(extra)` resolves the sweep's scene with `extra` overrides applied last (the slope, one thread).
/// Each slope runs with the scene's dem.seed in theta_<deg>/ and with each of `extra_seeds` in
/// theta_<deg>/seed_<s>/; its entry in the result merges those and any other seed_<s>/ that holds a result.
/// The result also holds every other theta_<deg>/ of `folder` with a finished run (seeds merged the same
/// way), so a sweep spread over calls and scenes ends in one file; runs are in slope order.
WallSweep run_wall_sweep(const std::function<Scene(const std::vector<std::string>&)>& load_scene,
                         const std::vector<double>& slopes_deg, const std::vector<std::uint64_t>& extra_seeds,
                         const std::filesystem::path& folder, const std::string& command_line,
                         const std::function<void(const WallSweepEvent&)>& on_event);

}  // namespace wallforce
