#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/provenance.hpp"
#include "src/cli/commands.hpp"
#include "src/report/hstop_output.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce::cli {

// h_stop(theta) by bisection on fresh flowing layers (dem/hstop_scene.hpp), one slope after another,
// and, with four or more bracketed slopes, the fit h_stop/d = B (theta_max - theta)/(theta - theta_min);
// B is also fitted with the scene's rheology angles held (calib::calibrate_hstop).
int run_dem_hstop(const SceneInput& input, const std::optional<std::string>& out_dir, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  std::vector<calib::HstopPointInput> slopes;
  for (double theta : hstop_slopes(scene)) {
    const dem::HstopConfig config = build_hstop_config(scene, theta);
    const auto start = std::chrono::steady_clock::now();
    dem::HstopResult r;
    try {
      r = dem::hstop_measure(config);
    } catch (const std::invalid_argument& e) {
      throw InputError(scene.source() + ": DEM parameters: " + e.what());
    }
    slopes.push_back(hstop_point(theta, r, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
    std::cerr << fmt::format("dem hstop: theta = {:g} deg: h_stop/d = {:.3g} in [{:.3g}, {:.3g}]{} ({} trials, {:.1f} s)\n",
                             theta, r.hstop_over_d, r.bracket_low_over_d, r.bracket_high_over_d,
                             r.bracketed ? "" : " NOT bracketed", r.trials.size(), slopes.back().wall_seconds);
  }
  const calib::HstopCalibration h = calib::calibrate_hstop(slopes, build_control_volume_scene(scene).rheology.law());
  const std::filesystem::path folder = out_dir ? std::filesystem::path(*out_dir) : std::filesystem::path("out") / "dem_hstop";
  write_hstop_file(folder / "hstop.h5", h, make_provenance(input.command_line, scene.resolved_toml()));

  nlohmann::ordered_json j;
  j["model"] = "dem_hstop";
  j["slopes"] = nlohmann::json::array();
  for (const calib::HstopPointInput& p : slopes)
    j["slopes"].push_back({{"theta_deg", p.theta_deg}, {"hstop_over_d", p.hstop_over_d},
                           {"bracket_low_over_d", p.bracket_low_over_d}, {"bracket_high_over_d", p.bracket_high_over_d},
                           {"bracketed", p.bracketed}, {"wall_seconds", p.wall_seconds}});
  if (const auto& fit = h.free_fit) {
    j["fit"] = {{"theta_min_deg", fit->parameters[0] * 180 / M_PI}, {"theta_min_se_deg", fit->standard_error(0) * 180 / M_PI},
                {"theta_max_deg", fit->parameters[1] * 180 / M_PI}, {"theta_max_se_deg", fit->standard_error(1) * 180 / M_PI},
                {"B", fit->parameters[2]}, {"B_se", fit->standard_error(2)}, {"reduced_chi2", fit->chi2 / fit->dof}};
  }
  if (h.B_points > 0) j["B_with_rheology_angles"] = {{"B", h.B}, {"B_se", h.B_se}, {"slopes", h.B_points}};
  j["hdf5"] = (folder / "hstop.h5").string();
  if (json)
    std::cout << j.dump(2) << "\n";
  else
    std::cout << (h.free_fit ? fmt::format("h_stop fit: theta_min = {:.2f} deg, theta_max = {:.2f} deg, B = {:.3g}\n",
                                           h.free_fit->parameters[0] * 180 / M_PI, h.free_fit->parameters[1] * 180 / M_PI,
                                           h.free_fit->parameters[2])
                             : std::string("h_stop fit needs four or more bracketed slopes\n"))
              << "  " << (folder / "hstop.h5").string() << "\n";
  return 0;
}

}  // namespace wallforce::cli
