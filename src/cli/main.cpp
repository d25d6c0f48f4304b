// wallforce: mean force of a dense granular flow on a wall it overflows (docs/ and README.md).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/provenance.hpp"
#include "shallow/solver.hpp"
#include "src/cli/commands.hpp"

namespace {

std::string number(double x) { return fmt::format("{:.17g}", x); }

std::string joined_command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wallforce;
  CLI::App app{"wallforce: mean force of a dense granular flow on a wall it overflows"};
  app.set_version_flag("--version", std::string(build_version()) + " (" + build_git_commit() + ")");
  app.require_subcommand(1);

  cli::SceneInput input;
  input.command_line = joined_command_line(argc, argv);
  std::string scene_file;  // one subcommand runs, so they share the scene, --set and --json
  std::vector<std::string> set_overrides;
  bool json = false;
  std::optional<std::string> out_dir;
  const auto scene_command = [&](CLI::App& parent, const char* name, const char* doc, const char* scene_doc,
                                 bool scene_required) {
    CLI::App* command = parent.add_subcommand(name, doc);
    CLI::Option* scene = command->add_option("scene", scene_file, scene_doc);
    if (scene_required) scene->required();
    command->add_option("--set", set_overrides, "override any scene key: --set table.key=value (repeatable)");
    command->add_flag("--json", json, "print one JSON object");
    return command;
  };

  CLI::App* predict = scene_command(app, "predict", "control-volume prediction for one scene (Eqs. 9-24)",
                                    "scene file (TOML); without it, flags and defaults only", false);
  std::optional<double> theta, h1, u1, wall_height, phi, rho_p, mass_flux, inertial;
  std::optional<std::string> closure;
  predict->add_option("--theta", theta, "slope theta (deg) [slope.theta_deg]");
  predict->add_option("--h1", h1, "incoming depth h1 (m) [inflow.h1_m]");
  predict->add_option("--u1", u1, "incoming velocity u1 (m/s) [inflow.u1_m_s, rule velocity]");
  predict->add_option("--mass-flux", mass_flux, "incoming mass flux (kg/(m s)) [inflow.mass_flux_kg_m_s, rule mass_flux]");
  predict->add_option("--inertial-number", inertial, "incoming I [inflow.inertial_number, rule inertial_number]");
  predict->add_option("--wall-height", wall_height, "wall height H (m) [wall.height_m]");
  predict->add_option("--phi", phi, "incoming volume fraction [inflow.phi]");
  predict->add_option("--rho-p", rho_p, "grain density (kg/m^3) [material.rho_p_kg_m3]");
  predict->add_option("--closure", closure, "final | implicit [closure.kind]");

  CLI::App* sweep = scene_command(app, "sweep", "slope sweep of the control-volume model: CSV, HDF5 and PNG plots",
                                  "scene file (TOML)", true);
  std::string theta_range = "16:32:0.5";
  sweep->add_option("--theta", theta_range, "slopes start:stop:step in degrees")->capture_default_str();
  sweep->add_option("--out", out_dir, "output folder (default: scene.output_dir)");

  CLI::App* shallow = scene_command(
      app, "shallow", "finite-volume shallow-flow solver on the scene, wall force by the control-volume balance",
      "scene file (TOML)", true);
  shallow->add_option("--out", out_dir, "output folder (default: scene.output_dir)");

  CLI::App* compare = scene_command(app, "compare", "the scene through several models, side by side",
                                    "scene file (TOML)", true);
  cli::CompareOptions compare_options;
  compare->add_option("--models", compare_options.models,
                      "comma-separated: analytic, steady, shallow, dem (default: the first three, and dem when "
                      "compare.dem_data is set)");
  compare->add_option("--reference", compare_options.reference,
                      "model whose Fn the others are compared with (default: dem when it answers)");
  compare->add_option("--tolerance", compare_options.tolerance,
                      "relative error allowed: run the cheapest model known (compare.validation_set) to be within it");
  compare->add_option("--sweep", compare_options.sweep, "theta=start:stop:step (deg): the comparison at each slope");
  compare->add_option("--bands", compare_options.bands, "none | cheap | all (default: compare.bands)");
  compare->add_option("--out", compare_options.out_dir, "output folder of a sweep (default: scene.output_dir/compare)");

  CLI::App* cross = scene_command(app, "cross-validate",
                                  "every model against the recorded DEM over a slope sweep: Markdown report, PNGs, "
                                  "validation set", "scene file (TOML) with compare.dem_data", true);
  cli::CrossValidateOptions cross_options;
  cross->add_option("--sweep", cross_options.sweep, "theta=start:stop:step (deg)")->capture_default_str();
  cross->add_option("--report", cross_options.report, "Markdown file; PNGs go to a folder of its stem beside it")
      ->capture_default_str();
  cross->add_option("--record", cross_options.record, "validation set to write (HDF5), read by compare --tolerance");
  cross->add_option("--models", cross_options.models, "comma-separated models (default: all)");
  cross->add_option("--bands", cross_options.bands, "none | cheap | all (default: all)");

  CLI::App* verify = scene_command(app, "verify",
                                   "a verification case of the shallow solver (scene with [verification]) against its reference",
                                   "scene file (TOML)", true);

  CLI::App* dem_app = app.add_subcommand("dem", "the 2D discrete-element engine");
  dem_app->require_subcommand(1);
  CLI::App* chute = scene_command(*dem_app, "chute", "periodic steady uniform chute flow: rheology point and profiles",
                                  "scene file (TOML)", true);
  bool resume = false;
  chute->add_option("--out", out_dir, "output folder (default: scene.output_dir or out/dem_chute)");
  chute->add_flag("--resume", resume, "continue from the folder's checkpoint when there is one");
  CLI::App* hstop = scene_command(*dem_app, "hstop", "h_stop(theta): the depth at which a flowing layer stops, by bisection",
                                  "scene file (TOML); slopes from hstop.slopes_deg", true);
  hstop->add_option("--out", out_dir, "output folder (default: out/dem_hstop)");
  CLI::App* wall = scene_command(*dem_app, "wall",
                                 "dense flow overflowing a wall (minimal domain fed by a periodic cell): force, dead zone",
                                 "scene file (TOML) with the [chute] control flow and a [wall_dem] table", true);
  wall->add_option("--out", out_dir, "output folder (default: scene.output_dir or out/dem_wall)");
  wall->add_flag("--resume", resume, "continue from the folder's checkpoint when there is one");
  std::optional<std::string> from_lammps;
  wall->add_option("--from-lammps", from_lammps,
                   "measure a LAMMPS run of this scene's deck (its output folder) instead of running our engine")
      ->excludes("--resume");
  std::optional<std::string> lammps_deck_dir;
  wall->add_option("--lammps-deck", lammps_deck_dir,
                   "write the scene (reservoir feed, wall.height_m set) as a LAMMPS deck DIR/wall.data, "
                   "DIR/in.wall instead of running it")
      ->excludes("--from-lammps");
  CLI::App* wall_sweep = scene_command(*dem_app, "wall-sweep",
                                       "the wall scene over a slope range, slopes in parallel, resumable",
                                       "scene file (TOML)", true);
  std::string wall_theta_range = "16:32:2";
  wall_sweep->add_option("--theta", wall_theta_range, "slopes start:stop:step in degrees")->capture_default_str();
  wall_sweep->add_option("--out", out_dir, "output folder (default: out/dem_wall_sweep)");
  std::vector<std::uint64_t> wall_seeds;
  wall_sweep->add_option("--seeds", wall_seeds,
                         "more seeds (dem.seed) to run at every slope, each in theta_<deg>/seed_<s>; the sweep file "
                         "merges each slope's seeds (mean, interval widened to their spread)");

  CLI::App* calibrate = scene_command(app, "calibrate", "rheology mu*(I), phi(I) from a sweep of DEM chute flows, fitted",
                                      "scene file (TOML) with a [calibrate] table", true);
  std::string rheology_out;
  std::optional<std::string> runs_dir;
  calibrate->add_option("--out", rheology_out, "rheology file to write (HDF5)")->required();
  calibrate->add_option("--runs", runs_dir, "folder of the individual runs (default: <out>_runs beside the file)");

  cli::ClosureCalibrationInput closure_input;
  CLI::App* calibrate_closure = app.add_subcommand(
      "calibrate-closure", "the control-volume closure (alpha_sl, alpha_zm, kappa, mu_zm) fitted to a DEM wall sweep");
  calibrate_closure->add_option("wall_sweep", closure_input.wall_sweep, "DEM wall sweep file (wallforce.dem_wall_sweep)");
  calibrate_closure->add_option("--out", closure_input.out_file, "closure file to write (HDF5)")->required();
  calibrate_closure->add_flag("--paper", closure_input.paper, "write the paper's closure (Sec. IV A) instead of fitting");
  calibrate_closure->add_option("--theta-min", closure_input.theta_min_deg, "theta_min of Eq. 17 (deg); default 14");
  calibrate_closure->add_option("--theta-max", closure_input.theta_max_deg,
                                "theta_max, the dense/dilute boundary of Eqs. 17-18 (deg); default 24");
  calibrate_closure->add_option("--rheology", closure_input.rheology_file,
                                "take theta_min and theta_max from a rheology file's law instead");
  calibrate_closure->add_option("--restitution", closure_input.restitution, "restitution e of kappa_e = (1 - e)/(pi/2)")
      ->capture_default_str();
  calibrate_closure->add_flag("--json", json, "print one JSON object");

  CLI::App* keys = app.add_subcommand("keys", "print every scene key with unit, default, range and meaning");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // --help and --version: 0; every usage error is bad input (README: 2)
    return code == 0 ? 0 : 2;
  }

  try {
    if (!scene_file.empty()) input.file = scene_file;
    if (predict->parsed()) {
      // The flags-only form: each flag is the scene key named in its help, applied before any --set.
      auto set = [&](const char* key, const std::optional<double>& v) {
        if (v) input.overrides.push_back(std::string(key) + "=" + number(*v));
      };
      set("slope.theta_deg", theta);
      set("inflow.h1_m", h1);
      if (u1) input.overrides.push_back("inflow.rule=\"velocity\"");
      set("inflow.u1_m_s", u1);
      if (mass_flux) input.overrides.push_back("inflow.rule=\"mass_flux\"");
      set("inflow.mass_flux_kg_m_s", mass_flux);
      if (inertial) input.overrides.push_back("inflow.rule=\"inertial_number\"");
      set("inflow.inertial_number", inertial);
      set("wall.height_m", wall_height);
      set("inflow.phi", phi);
      set("material.rho_p_kg_m3", rho_p);
      if (closure) input.overrides.push_back("closure.kind=\"" + *closure + "\"");
    }
    input.overrides.insert(input.overrides.end(), set_overrides.begin(), set_overrides.end());
    if (predict->parsed()) return cli::run_predict(input, json);
    if (sweep->parsed()) return cli::run_sweep(input, theta_range, out_dir, json);
    if (shallow->parsed()) return cli::run_shallow(input, out_dir, json);
    if (compare->parsed()) return cli::run_compare(input, compare_options, json);
    if (cross->parsed()) return cli::run_cross_validate(input, cross_options, json);
    if (verify->parsed()) return cli::run_verify(input, json);
    // The DEM runs checkpoint and stop on SIGINT/SIGTERM; every other command is short and simply ends.
    if (chute->parsed() || wall->parsed() || wall_sweep->parsed() || calibrate->parsed()) catch_interrupts();
    if (chute->parsed()) return cli::run_dem_chute(input, out_dir, resume, json);
    if (hstop->parsed()) return cli::run_dem_hstop(input, out_dir, json);
    if (wall->parsed() && lammps_deck_dir) return cli::run_dem_wall_lammps_deck(input, *lammps_deck_dir);
    if (wall->parsed()) return cli::run_dem_wall(input, out_dir, resume, json, from_lammps);
    if (wall_sweep->parsed()) return cli::run_dem_wall_sweep(input, wall_theta_range, wall_seeds, out_dir, json);
    if (calibrate->parsed()) return cli::run_calibrate(input, rheology_out, runs_dir, json);
    if (calibrate_closure->parsed()) {
      closure_input.command_line = input.command_line;
      return cli::run_calibrate_closure(closure_input, json);
    }
    if (keys->parsed()) return cli::run_keys();
  } catch (const Interrupted& e) {
    std::cerr << "\nwallforce: " << e.what() << "\n";
    return e.exit_code();
  } catch (const InputError& e) {
    std::cerr << "wallforce: error: " << e.what() << "\n";
    return 2;
  } catch (const ModelDomainError& e) {
    std::cerr << "wallforce: outside the model's domain: " << e.what() << "\n";
    return 3;
  } catch (const RunFailure& e) {
    std::cerr << "wallforce: run stopped: " << e.what() << "\n";
    return 4;
  } catch (const shallow::InvariantViolation& e) {  // the run's own state broke (h < 0, non-finite)
    std::cerr << "wallforce: run stopped: " << e.what() << "\n";
    return 4;
  } catch (const std::filesystem::filesystem_error& e) {  // an --out that is a file, a read-only folder
    std::cerr << "wallforce: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {  // a library's check of its parameters
    std::cerr << "wallforce: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wallforce: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
