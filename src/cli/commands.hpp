#pragma once
// The subcommands of the `wallforce` tool; each returns the process exit status.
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
int run_compare(const SceneInput& input, const std::string& models, const std::optional<std::string>& reference,
                bool json);
int run_dem_chute(const SceneInput& input, const std::optional<std::string>& out_dir, bool resume, bool json);
int run_calibrate(const SceneInput& input, const std::string& out_file, const std::optional<std::string>& runs_dir,
                  bool json);
int run_dem_hstop(const SceneInput& input, const std::optional<std::string>& out_dir, bool json);
int run_dem_wall(const SceneInput& input, const std::optional<std::string>& out_dir, bool resume, bool json);
int run_dem_wall_sweep(const SceneInput& input, const std::string& theta_range, const std::optional<std::string>& out_dir,
                       bool json);
int run_keys();

}  // namespace wallforce::cli
