#include "src/runners/wall_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <optional>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"
#include "src/runners/job_pool.hpp"
#include "src/runners/wall_runner.hpp"
#include "src/scene/dem_scene.hpp"

namespace wallforce {

namespace {

std::optional<WallSummary> last_finished_attempt(const std::filesystem::path& folder) {
  const std::filesystem::path file = growth_result_file(folder);
  if (file.empty()) return std::nullopt;
  return read_wall_summary(file);
}

// Adds to `seeds` the last finished attempt of every seed_<s>/ folder of a slope not already `counted`.
void add_other_seeds(const std::filesystem::path& slope_folder, const std::map<std::string, bool>& counted,
                     std::vector<WallSummary>& seeds) {
  for (const auto& entry : std::filesystem::directory_iterator(slope_folder)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("seed_", 0) != 0 || counted.count(name)) continue;
    if (std::optional<WallSummary> r = last_finished_attempt(entry.path())) seeds.push_back(*r);
  }
}

}  // namespace

std::filesystem::path growth_result_file(const std::filesystem::path& folder,
                                         const std::function<bool(const std::filesystem::path&)>& reached_inlet) {
  // Every channel_<k>/ in turn: an attempt that jammed at the inlet wrote no wall.h5, its grown channel did.
  std::filesystem::path last;
  for (int k = 0;; ++k) {
    const std::filesystem::path attempt = k == 0 ? folder : folder / fmt::format("channel_{}", k);
    if (k > 0 && !std::filesystem::is_directory(attempt)) break;
    if (!std::filesystem::exists(attempt / "wall.h5")) continue;
    last = attempt / "wall.h5";
    if (!reached_inlet(last)) break;
  }
  return last;
}

std::filesystem::path growth_result_file(const std::filesystem::path& folder) {
  // A file without the flag (fields only) counts as reached: the chain goes on to its next attempt.
  return growth_result_file(folder, [](const std::filesystem::path& file) {
    return Hdf5Reader(file).read_double_attribute("/result", "inlet_reached").value_or(1.0) != 0.0;
  });
}

std::filesystem::path wall_sweep_run_folder(const std::filesystem::path& folder, double theta_deg) {
  return folder / fmt::format("theta_{:g}", theta_deg);
}

WallSummary merge_seed_runs(const std::vector<WallSummary>& runs) {
  if (runs.empty()) throw std::invalid_argument("merge_seed_runs: no run");
  if (runs.size() == 1) return runs.front();
  WallSummary m = runs.front();
  const double n = static_cast<double>(runs.size());
  for (const WallSummaryField& f : wall_summary_fields()) {
    double sum = 0.0;
    for (const WallSummary& r : runs) sum += r.*f.member;
    m.*f.member = sum / n;
  }
  // Independent runs: the mean's block interval is the root sum of squares over n; widened to half the
  // seed-to-seed range where that is larger, so that every seed's value lies inside it.
  const auto interval = [&](double WallSummary::*value, double WallSummary::*ci) {
    double squares = 0.0, lo = runs.front().*value, hi = lo;
    for (const WallSummary& r : runs) {
      squares += (r.*ci) * (r.*ci);
      lo = std::min(lo, r.*value), hi = std::max(hi, r.*value);
    }
    return std::max(std::sqrt(squares) / n, 0.5 * (hi - lo));
  };
  m.Fn_ci = interval(&WallSummary::Fn, &WallSummary::Fn_ci);
  m.Ft_ci = interval(&WallSummary::Ft, &WallSummary::Ft_ci);
  m.Fn_budget_ci = interval(&WallSummary::Fn_budget, &WallSummary::Fn_budget_ci);
  m.Fn_budget_paper_ci = interval(&WallSummary::Fn_budget_paper, &WallSummary::Fn_budget_paper_ci);
  double lo = runs.front().Fn, hi = lo, wall_seconds = 0.0;
  m.steady_reached = true;
  m.inlet_reached = 0.0;
  for (const WallSummary& r : runs) {
    lo = std::min(lo, r.Fn), hi = std::max(hi, r.Fn);
    m.steady_reached = m.steady_reached && r.steady_reached;
    m.inlet_reached = std::max(m.inlet_reached, r.inlet_reached);
    wall_seconds += r.wall_seconds;
  }
  m.Fn_seed_spread = 0.5 * (hi - lo);
  m.budget_residual = m.Fn != 0.0 ? (m.Fn - m.Fn_budget) / m.Fn : 0.0;
  m.budget_residual_paper = m.Fn != 0.0 ? (m.Fn - m.Fn_budget_paper) / m.Fn : 0.0;
  m.seeds = n;
  m.wall_seconds = wall_seconds;
  return m;
}

WallSweep run_wall_sweep(const std::function<Scene(const std::vector<std::string>&)>& load_scene,
                         const std::vector<double>& slopes, const std::vector<std::uint64_t>& extra_seeds,
                         const std::filesystem::path& folder, const std::string& command_line,
                         const std::function<void(const WallSweepEvent&)>& on_event) {
  WallSweep out;
  const std::size_t per_slope = 1 + extra_seeds.size();
  std::vector<std::optional<WallSummary>> results(slopes.size() * per_slope);
  std::mutex lock;
  const Scene scene = load_scene({});
  const double growth = scene.real("wall_dem.upstream_growth");
  if (growth > 0.0 && growth < 1.2)
    throw InputError(fmt::format("wall_dem.upstream_growth = {} must be 0 or in [1.2, 4]", growth));
  // Job k: slope k / per_slope with the scene's seed (folder theta_<deg>) or extra seed k % per_slope - 1
  // (folder theta_<deg>/seed_<s>).
  const auto job = [&](std::size_t k) {
    const double theta = slopes[k / per_slope];
    const std::size_t seed = k % per_slope;
    WallSweepEvent event{k / per_slope, slopes.size(), theta, "", 0.0};
    const std::filesystem::path run_folder =
        seed == 0 ? wall_sweep_run_folder(folder, theta)
                  : wall_sweep_run_folder(folder, theta) / fmt::format("seed_{}", extra_seeds[seed - 1]);
    try {
      // Attempt k runs in a channel `growth` times longer than attempt k - 1's (its upstream_min raised),
      // while the influence zone reached the inlet and the cap upstream_max_over_d allows.
      std::vector<std::string> extra{fmt::format("slope.theta_deg={:.17g}", theta), "dem.threads=1"};
      if (seed > 0) extra.push_back(fmt::format("dem.seed={}", extra_seeds[seed - 1]));
      std::filesystem::path attempt_folder = run_folder;
      bool any_ran = false;
      for (int attempt = 0;; ++attempt) {
        const Scene one = load_scene(extra);
        const dem::WallConfig config = build_wall_dem_config(one);
        const std::filesystem::path result_file = attempt_folder / "wall.h5";
        // The channel (d) of an attempt that found the inlet reached: by its surface test, or by a jam of the
        // channel's flow against the feed's ghosts at the inlet, which leaves no result to keep.
        std::optional<double> reached;
        std::exception_ptr jam;
        if (std::filesystem::exists(result_file)) {
          results[k] = read_wall_summary(result_file);
        } else {
          WallRunOptions options;
          options.folder = attempt_folder;
          options.checkpoint_interval = dem_checkpoint_interval(one);
          options.resume = true;
          options.particles = one.boolean("wall_dem.particles");
          options.provenance = make_provenance(command_line, one.resolved_toml());
          any_ran = true;
          try {
            results[k] = run_wall_in_folder(config, options).summary;
          } catch (const InletJamFailure& e) {
            reached = std::round(e.channel_over_d);
            jam = std::current_exception();
          }
        }
        if (!jam && results[k]->inlet_reached != 0.0)
          reached = std::round(results[k]->L_channel / config.control.material.diameter);
        if (!reached || growth == 0.0 || *reached >= config.upstream_max_over_d) {
          if (jam) std::rethrow_exception(jam);
          break;
        }
        extra.push_back(fmt::format("wall_dem.upstream_min_over_d={:.17g}",
                                    std::min(std::ceil(growth * *reached), config.upstream_max_over_d)));
        attempt_folder = run_folder / fmt::format("channel_{}", attempt + 1);
      }
      event.what = any_ran ? "finished" : "reused";
      if (seed > 0) event.what += fmt::format(" (seed {})", extra_seeds[seed - 1]);
      event.wall_seconds = results[k]->wall_seconds;
    } catch (const std::exception& e) {
      event.what = std::string("failed: ") + e.what();
      std::lock_guard<std::mutex> guard(lock);
      out.failures.emplace_back(theta, e.what());
    }
    std::lock_guard<std::mutex> guard(lock);
    if (event.what.rfind("reused", 0) == 0) ++out.reused;
    if (event.what.rfind("finished", 0) == 0) ++out.ran;
    if (on_event) on_event(event);
  };
  for (double theta : slopes)  // every slope's scene is checked before any run starts
    build_wall_dem_config(load_scene({fmt::format("slope.theta_deg={:.17g}", theta)}));
  run_job_pool(slopes.size() * per_slope, static_cast<std::size_t>(scene.integer("wall_dem.workers")), job);
  // Each slope of this call: its seeds' results, those of this call and any other seed_<s> folder that holds one.
  std::vector<double> listed;
  for (std::size_t s = 0; s < slopes.size(); ++s) {
    if (!results[s * per_slope]) continue;
    std::vector<WallSummary> seeds{*results[s * per_slope]};
    std::map<std::string, bool> counted;
    for (std::size_t e = 0; e < extra_seeds.size(); ++e) {
      counted[fmt::format("seed_{}", extra_seeds[e])] = true;
      if (results[s * per_slope + 1 + e]) seeds.push_back(*results[s * per_slope + 1 + e]);
    }
    add_other_seeds(wall_sweep_run_folder(folder, slopes[s]), counted, seeds);
    out.runs.push_back(merge_seed_runs(seeds));
    listed.push_back(slopes[s]);
  }
  // And every other slope folder of the sweep that holds a finished run, whichever call and scene made it
  // (each wall.h5 carries its own resolved scene): one sweep file over, e.g., the minimal domain's slopes and
  // the reservoir feed's.
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("theta_", 0) != 0) continue;
    const std::optional<WallSummary> first = last_finished_attempt(entry.path());
    if (!first) continue;
    if (std::find(listed.begin(), listed.end(), first->theta_deg) != listed.end()) continue;
    if (wall_sweep_run_folder(folder, first->theta_deg) != entry.path()) continue;  // not a sweep's run folder
    std::vector<WallSummary> seeds{*first};
    add_other_seeds(entry.path(), {}, seeds);
    out.runs.push_back(merge_seed_runs(seeds));
    ++out.found;
  }
  std::sort(out.runs.begin(), out.runs.end(),
            [](const WallSummary& a, const WallSummary& b) { return a.theta_deg < b.theta_deg; });
  return out;
}

}  // namespace wallforce
