#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <mutex>

#include "core/error.hpp"
#include "src/cli/commands.hpp"
#include "src/cli/progress_line.hpp"
#include "dem/wall/lammps_wall_deck.hpp"
#include "src/runners/text_file.hpp"
#include "src/report/wall_sweep_output.hpp"
#include "src/runners/wall_runner.hpp"
#include "src/runners/wall_sweep.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/sweep/slope_sweep.hpp"

namespace wallforce::cli {

int run_dem_wall(const SceneInput& input, const std::optional<std::string>& out_dir, bool resume, bool json,
                 const std::optional<std::string>& from_lammps) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const dem::WallConfig config = build_wall_dem_config(scene);
  ProgressLine progress("dem wall", "particle-steps/s");
  WallRunOptions options;
  options.folder = out_dir ? std::filesystem::path(*out_dir)
                           : (scene.has("scene.output_dir") ? std::filesystem::path(scene.text("scene.output_dir"))
                                                            : std::filesystem::path("out") / "dem_wall");
  options.checkpoint_interval = dem_checkpoint_interval(scene);
  options.resume = resume;
  options.particles = scene.boolean("wall_dem.particles");
  options.provenance = make_provenance(input.command_line, scene.resolved_toml());
  options.progress = [&](double fraction, double rate) { progress.update(fraction, rate); };
  options.notice = [&](const std::string& message) {
    progress.finish();
    std::cerr << "dem wall: " << message << "\n";
  };
  const WallRunOutcome run = from_lammps ? import_lammps_wall_in_folder(config, *from_lammps, options)
                                         : run_wall_in_folder(config, options);
  progress.finish();
  const WallSummary& s = run.summary;
  if (json) {
    std::cout << wall_run_json(s, run.result) << "\n";
  } else {
    std::cout << fmt::format(
        "theta = {:g} deg, H = {:.2f} d: Fn = {:.4g} +- {:.2g} N/m, Ft = {:.3g} +- {:.2g} N/m (95 % CI); "
        "L = {:.1f} d, alpha_zm = {:.1f}, alpha_sl = {:.1f}, alpha = {:.1f} deg, h2 = {:.2f} d, mu_zm = {:.3f}; "
        "incoming h1 = {:.2f} d, u1 = {:.3g} m/s, I = {:.3g}, Fr = {:.3g}; steady: {}\n",
        s.theta_deg, s.H / config.control.material.diameter, s.Fn, s.Fn_ci, s.Ft, s.Ft_ci,
        s.L / config.control.material.diameter, s.alpha_zm_deg, s.alpha_sl_deg, s.alpha_deg,
        s.h2 / config.control.material.diameter, s.mu_zm, s.h1 / config.control.material.diameter, s.u1, s.I, s.Fr,
        s.steady_reached ? "yes" : "no");
    std::cout << "  " << run.files.results.string() << "\n";
    if (!from_lammps) std::cout << "  " << run.checkpoint.string() << "\n";
  }
  return 0;
}

int run_dem_wall_lammps_deck(const SceneInput& input, const std::string& deck_dir) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const dem::WallConfig config = build_wall_dem_config(scene);
  dem::LammpsWallDeck deck;
  try {
    dem::lammps_wall_deck_check(config);  // before the build, which takes a while for a large reservoir
    deck = dem::lammps_wall_deck(config, dem::WallRunner(config).checkpoint());
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--lammps-deck: ") + e.what());
  }
  const std::filesystem::path dir(deck_dir);
  std::filesystem::create_directories(dir);
  write_text_file(dir / "wall.data", deck.deck.data);
  write_text_file(dir / "in.wall", deck.deck.input);
  const double dt = config.control.time_step;
  std::cout << fmt::format(
      "LAMMPS deck of the wall scene: {} and {} (wall inserted at step {} = {:g} s, end at step {} = {:g} s)\n"
      "run it with\n  cd {} && mpirun -np N lmp -in in.wall\nor on one rank\n  cd {} && lmp -in in.wall\n",
      (dir / "wall.data").string(), (dir / "in.wall").string(), deck.insertion_step,
      static_cast<double>(deck.insertion_step) * dt, deck.final_step, static_cast<double>(deck.final_step) * dt,
      dir.string(), dir.string());
  return 0;
}

int run_dem_wall_sweep(const SceneInput& input, const std::string& theta_range, const std::vector<std::uint64_t>& seeds,
                       const std::optional<std::string>& out_dir, bool json) {
  const auto load = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> overrides = input.overrides;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    return Scene::load(scene_keys(), input.file, overrides);
  };
  const Scene scene = load({});
  const std::filesystem::path folder = out_dir ? std::filesystem::path(*out_dir) : std::filesystem::path("out") / "dem_wall_sweep";
  std::vector<double> slopes;  // parse_slope_range gives radians; the scene and the run folders use degrees
  for (double theta : parse_slope_range(theta_range)) slopes.push_back(degrees_as_written(theta));
  std::mutex lock;
  const WallSweep sweep = run_wall_sweep(load, slopes, seeds, folder, input.command_line, [&](const WallSweepEvent& e) {
    std::lock_guard<std::mutex> guard(lock);
    std::cerr << fmt::format("dem wall-sweep: [{}/{}] theta = {:g} deg {} ({:.0f} s)\n", e.index + 1, e.total,
                             e.theta_deg, e.what, e.wall_seconds);
  });
  const double gravity = scene.real("slope.gravity_m_s2");
  const double theta_min = scene.real("wall_dem.theta_min_deg");
  const Provenance provenance = make_provenance(input.command_line, scene.resolved_toml());
  if (sweep.found > 0)
    std::cerr << fmt::format("dem wall-sweep: the sweep file also holds {} finished slope(s) found in {}\n", sweep.found,
                             folder.string());
  const std::filesystem::path file = write_wall_sweep(sweep.runs, gravity, theta_min, folder, provenance);
  std::string warning;
  const std::vector<std::filesystem::path> pngs = write_wall_sweep_plots(sweep.runs, gravity, theta_min, folder, warning);
  if (pngs.empty()) std::cerr << "dem wall-sweep: no figures: " << warning << "\n";
  if (json) {
    std::cout << "{\"file\": \"" << file.string() << "\", \"slopes\": " << sweep.runs.size()
              << ", \"ran\": " << sweep.ran << ", \"reused\": " << sweep.reused << ", \"found\": " << sweep.found
              << ", \"failed\": " << sweep.failures.size() << "}\n";
  } else {
    std::cout << file.string() << "\n";
    for (const auto& p : pngs) std::cout << "  " << p.string() << "\n";
  }
  for (const auto& [theta, why] : sweep.failures) std::cerr << fmt::format("  theta = {:g} deg failed: {}\n", theta, why);
  return sweep.failures.empty() ? 0 : 4;
}

}  // namespace wallforce::cli
