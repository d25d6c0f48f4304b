#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "calib/rheology_fits.hpp"
#include "src/base/error.hpp"
#include "src/base/hdf5_file.hpp"
#include "src/base/provenance.hpp"
#include "src/cli/commands.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"

namespace wallforce::cli {

// h_stop(theta) by bisection on fresh flowing layers (dem/hstop_scene.hpp), one slope after another,
// and, with four or more bracketed slopes, the fit h_stop/d = B (theta_max - theta)/(theta - theta_min).
int run_dem_hstop(const SceneInput& input, const std::optional<std::string>& out_dir, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const std::vector<double> slopes = hstop_slopes(scene);
  std::vector<dem::HstopResult> results;
  std::vector<double> seconds;
  for (double theta : slopes) {
    const dem::HstopConfig config = build_hstop_config(scene, theta);
    const auto start = std::chrono::steady_clock::now();
    try {
      results.push_back(dem::hstop_measure(config));
    } catch (const std::invalid_argument& e) {
      throw InputError(scene.source() + ": DEM parameters: " + e.what());
    }
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    const dem::HstopResult& r = results.back();
    std::cerr << fmt::format("dem hstop: theta = {:g} deg: h_stop/d = {:.3g} in [{:.3g}, {:.3g}]{} ({} trials, {:.1f} s)\n",
                             theta, r.hstop_over_d, r.bracket_low_over_d, r.bracket_high_over_d,
                             r.bracketed ? "" : " NOT bracketed", r.trials.size(), seconds.back());
  }
  std::vector<double> theta_fit, h_fit, se_fit;
  for (std::size_t k = 0; k < slopes.size(); ++k)
    if (results[k].bracketed) {
      theta_fit.push_back(slopes[k] * M_PI / 180.0);
      h_fit.push_back(results[k].hstop_over_d);
      // A bisection bracket of width w holds h_stop uniformly: standard deviation w / sqrt(12).
      se_fit.push_back((results[k].bracket_high_over_d - results[k].bracket_low_over_d) / std::sqrt(12.0));
    }
  std::optional<calib::FitResult> fit;
  if (theta_fit.size() >= 4) fit = calib::fit_hstop(theta_fit, h_fit, se_fit);

  const std::filesystem::path folder = out_dir ? std::filesystem::path(*out_dir) : std::filesystem::path("out") / "dem_hstop";
  Hdf5Writer h5(folder / "hstop.h5");
  write_provenance(h5, make_provenance(input.command_line, scene.resolved_toml()));
  h5.set_attribute("/", "schema", "wallforce.dem_hstop");
  h5.set_attribute("/", "schema_version", 1.0);
  std::vector<double> hstop, low, high, bracketed;
  for (const dem::HstopResult& r : results) {
    hstop.push_back(r.hstop_over_d);
    low.push_back(r.bracket_low_over_d);
    high.push_back(r.bracket_high_over_d);
    bracketed.push_back(r.bracketed ? 1.0 : 0.0);
  }
  h5.write_dataset("/hstop/theta_deg", slopes, "deg", "slopes measured");
  h5.write_dataset("/hstop/hstop_over_d", hstop, "1", "midpoint of the final bracket");
  h5.write_dataset("/hstop/bracket_low_over_d", low, "1", "deepest layer that stopped");
  h5.write_dataset("/hstop/bracket_high_over_d", high, "1", "shallowest layer that flowed");
  h5.write_dataset("/hstop/bracketed", bracketed, "1", "1 when depth_min stopped and depth_max flowed");
  h5.write_dataset("/hstop/wall_seconds", seconds, "s", "run time per slope");
  if (fit) {
    h5.write_dataset("/fit/parameters", fit->parameters, "rad, rad, 1", "theta_min, theta_max, B");
    h5.write_matrix("/fit/covariance", 3, 3, fit->covariance, "1", "parameter covariance");
    h5.set_attribute("/fit", "reduced_chi2", fit->chi2 / fit->dof);
  }
  h5.commit();

  nlohmann::ordered_json j;
  j["model"] = "dem_hstop";
  j["slopes"] = nlohmann::json::array();
  for (std::size_t k = 0; k < slopes.size(); ++k)
    j["slopes"].push_back({{"theta_deg", slopes[k]}, {"hstop_over_d", results[k].hstop_over_d},
                           {"bracket_low_over_d", results[k].bracket_low_over_d},
                           {"bracket_high_over_d", results[k].bracket_high_over_d},
                           {"bracketed", results[k].bracketed}, {"wall_seconds", seconds[k]}});
  if (fit) {
    j["fit"] = {{"theta_min_deg", fit->parameters[0] * 180 / M_PI}, {"theta_min_se_deg", fit->standard_error(0) * 180 / M_PI},
                {"theta_max_deg", fit->parameters[1] * 180 / M_PI}, {"theta_max_se_deg", fit->standard_error(1) * 180 / M_PI},
                {"B", fit->parameters[2]}, {"B_se", fit->standard_error(2)}, {"reduced_chi2", fit->chi2 / fit->dof}};
  }
  j["hdf5"] = (folder / "hstop.h5").string();
  if (json)
    std::cout << j.dump(2) << "\n";
  else
    std::cout << (fit ? fmt::format("h_stop fit: theta_min = {:.2f} deg, theta_max = {:.2f} deg, B = {:.3g}\n",
                                     fit->parameters[0] * 180 / M_PI, fit->parameters[1] * 180 / M_PI, fit->parameters[2])
                      : std::string("h_stop fit needs four or more bracketed slopes\n"))
              << "  " << (folder / "hstop.h5").string() << "\n";
  return 0;
}

}  // namespace wallforce::cli
