#pragma once
// The subcommands of the `wallforce` tool; each returns the process exit status.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wallforce::cli {

/// A scene file (or none: defaults and flags only) and the overrides to apply, in order.
struct SceneInput {
  std::optional<std::string> file;
  std::vector<std::string> overrides;  // "table.key=value"
  std::string command_line;
};

int run_predict(const SceneInput& input, bool json);
int run_sweep(const SceneInput& input, const std::string& theta_range, const std::optional<std::string>& out_dir,
              bool json);
int run_shallow(const SceneInput& input, const std::optional<std::string>& out_dir, bool json);
struct CompareOptions {
  std::optional<std::string> models, reference, sweep, bands, out_dir;
  std::optional<double> tolerance;
};
int run_compare(const SceneInput& input, const CompareOptions& options, bool json);
struct CrossValidateOptions {
  std::string sweep = "theta=16:32:2";
  std::string report = "docs/cross_validation.md";
  std::optional<std::string> record, models, bands;
};
int run_cross_validate(const SceneInput& input, const CrossValidateOptions& options, bool json);
int run_dem_chute(const SceneInput& input, const std::optional<std::string>& out_dir, bool resume, bool json);
int run_calibrate(const SceneInput& input, const std::string& out_file, const std::optional<std::string>& runs_dir,
                  bool json);
int run_dem_hstop(const SceneInput& input, const std::optional<std::string>& out_dir, bool json);
int run_verify(const SceneInput& input, bool json);
int run_dem_wall(const SceneInput& input, const std::optional<std::string>& out_dir, bool resume, bool json,
                 const std::optional<std::string>& from_lammps = std::nullopt);
/// `dem wall SCENE --lammps-deck DIR`: DIR/wall.data and DIR/in.wall (dem/wall/lammps_wall_deck.hpp).
int run_dem_wall_lammps_deck(const SceneInput& input, const std::string& deck_dir);
int run_dem_wall_sweep(const SceneInput& input, const std::string& theta_range, const std::vector<std::uint64_t>& seeds,
                       const std::optional<std::string>& out_dir, bool json);
int run_keys();

/// `calibrate-closure`: a DEM wall sweep in, a closure file out (or the paper's closure with --paper).
struct ClosureCalibrationInput {
  std::optional<std::string> wall_sweep;
  std::string out_file;
  bool paper = false;
  std::optional<double> theta_min_deg, theta_max_deg;  // Eqs. 17-18 anchors; default the paper's 14 / 24
  std::optional<std::string> rheology_file;            // or theta_min, theta_max of a rheology file's law
  double restitution = 0.5;                            // e of kappa_e
  std::string command_line;
};
int run_calibrate_closure(const ClosureCalibrationInput& input, bool json);

}  // namespace wallforce::cli
