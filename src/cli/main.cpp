// wallforce: mean force of a dense granular flow on a wall it overflows (docs/ and README.md).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "src/base/error.hpp"
#include "src/base/provenance.hpp"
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
  std::vector<std::string> set_overrides;
  bool json = false;

  // predict
  CLI::App* predict = app.add_subcommand("predict", "control-volume prediction for one scene (Eqs. 9-24)");
  std::string predict_file;
  predict->add_option("scene", predict_file, "scene file (TOML); without it, flags and defaults only");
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
  predict->add_option("--set", set_overrides, "override any scene key: --set table.key=value (repeatable)");
  predict->add_flag("--json", json, "print one JSON object");

  // sweep
  CLI::App* sweep = app.add_subcommand("sweep", "slope sweep of the control-volume model: CSV, HDF5 and PNG plots");
  std::string sweep_file, theta_range = "16:32:0.5";
  std::optional<std::string> out_dir;
  sweep->add_option("scene", sweep_file, "scene file (TOML)")->required();
  sweep->add_option("--theta", theta_range, "slopes start:stop:step in degrees")->capture_default_str();
  sweep->add_option("--out", out_dir, "output folder (default: scene.output_dir)");
  sweep->add_option("--set", set_overrides, "override any scene key: --set table.key=value (repeatable)");
  sweep->add_flag("--json", json, "print a JSON summary");

  // shallow
  CLI::App* shallow = app.add_subcommand("shallow", "finite-volume shallow-flow solver on the scene, wall force by the control-volume balance");
  std::string shallow_file;
  shallow->add_option("scene", shallow_file, "scene file (TOML)")->required();
  shallow->add_option("--out", out_dir, "output folder (default: scene.output_dir)");
  shallow->add_option("--set", set_overrides, "override any scene key: --set table.key=value (repeatable)");
  shallow->add_flag("--json", json, "print one JSON object");

  // compare
  CLI::App* compare = app.add_subcommand("compare", "the scene through several models, side by side");
  std::string compare_file, models = "analytic,steady,shallow";
  std::optional<std::string> reference;
  compare->add_option("scene", compare_file, "scene file (TOML)")->required();
  compare->add_option("--models", models, "comma-separated: analytic, steady, shallow")->capture_default_str();
  compare->add_option("--reference", reference, "model whose Fn the others are compared with");
  compare->add_option("--set", set_overrides, "override any scene key: --set table.key=value (repeatable)");
  compare->add_flag("--json", json, "print one JSON object");

  // dem
  CLI::App* dem_app = app.add_subcommand("dem", "the 2D discrete-element engine");
  dem_app->require_subcommand(1);
  CLI::App* chute = dem_app->add_subcommand("chute", "periodic steady uniform chute flow: rheology point and profiles");
  std::string chute_file;
  bool resume = false;
  chute->add_option("scene", chute_file, "scene file (TOML)")->required();
  chute->add_option("--out", out_dir, "output folder (default: scene.output_dir or out/dem_chute)");
  chute->add_option("--set", set_overrides, "override any scene key: --set table.key=value (repeatable)");
  chute->add_flag("--resume", resume, "continue from the folder's checkpoint when there is one");
  chute->add_flag("--json", json, "print one JSON object");
  CLI::App* hstop = dem_app->add_subcommand("hstop", "h_stop(theta): the depth at which a flowing layer stops, by bisection");
  std::string hstop_file;
  hstop->add_option("scene", hstop_file, "scene file (TOML); slopes from hstop.slopes_deg")->required();
  hstop->add_option("--out", out_dir, "output folder (default: out/dem_hstop)");
  hstop->add_option("--set", set_overrides, "override any scene key: --set table.key=value (repeatable)");
  hstop->add_flag("--json", json, "print one JSON object");

  // calibrate
  CLI::App* calibrate = app.add_subcommand("calibrate", "rheology mu*(I), phi(I) from a sweep of DEM chute flows, fitted");
  std::string calibrate_file, rheology_out;
  std::optional<std::string> runs_dir;
  calibrate->add_option("scene", calibrate_file, "scene file (TOML) with a [calibrate] table")->required();
  calibrate->add_option("--out", rheology_out, "rheology file to write (HDF5)")->required();
  calibrate->add_option("--runs", runs_dir, "folder of the individual runs (default: <out>_runs beside the file)");
  calibrate->add_option("--set", set_overrides, "override any scene key: --set table.key=value (repeatable)");
  calibrate->add_flag("--json", json, "print one JSON object");

  CLI::App* keys = app.add_subcommand("keys", "print every scene key with unit, default, range and meaning");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    if (predict->parsed()) {
      if (!predict_file.empty()) input.file = predict_file;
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
      input.overrides.insert(input.overrides.end(), set_overrides.begin(), set_overrides.end());
      return cli::run_predict(input, json);
    }
    if (sweep->parsed()) {
      input.file = sweep_file;
      input.overrides = set_overrides;
      return cli::run_sweep(input, theta_range, out_dir, json);
    }
    if (shallow->parsed()) {
      input.file = shallow_file;
      input.overrides = set_overrides;
      return cli::run_shallow(input, out_dir, json);
    }
    if (compare->parsed()) {
      input.file = compare_file;
      input.overrides = set_overrides;
      return cli::run_compare(input, models, reference, json);
    }
    if (chute->parsed()) {
      input.file = chute_file;
      input.overrides = set_overrides;
      return cli::run_dem_chute(input, out_dir, resume, json);
    }
    if (calibrate->parsed()) {
      input.file = calibrate_file;
      input.overrides = set_overrides;
      return cli::run_calibrate(input, rheology_out, runs_dir, json);
    }
    if (hstop->parsed()) {
      input.file = hstop_file;
      input.overrides = set_overrides;
      return cli::run_dem_hstop(input, out_dir, json);
    }
    if (keys->parsed()) return cli::run_keys();
  } catch (const InputError& e) {
    std::cerr << "wallforce: error: " << e.what() << "\n";
    return 2;
  } catch (const ModelDomainError& e) {
    std::cerr << "wallforce: outside the model's domain: " << e.what() << "\n";
    return 3;
  } catch (const RunFailure& e) {
    std::cerr << "wallforce: run stopped: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "wallforce: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
