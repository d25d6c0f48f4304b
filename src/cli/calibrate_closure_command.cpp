// wallforce calibrate-closure: the control-volume closure (Faug et al. 2009, Sec. IV A) from a DEM wall
// sweep, written as a closure file with plots; or the paper's closure as a closure file (--paper).
#include <fmt/format.h>

#include <cmath>

#include "control_volume/influence_zone_fit.hpp"
#include "src/scene/control_volume_scene.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

#include "calib/closure_file.hpp"
#include "calib/rheology_file.hpp"
#include "core/error.hpp"
#include "src/cli/commands.hpp"
#include "src/compare/closure_force_comparison.hpp"
#include "src/report/closure_output.hpp"

namespace wallforce::cli {
namespace {

constexpr double kDeg = M_PI / 180.0;

calib::ClosureFitSettings fit_settings(const ClosureCalibrationInput& in) {
  calib::ClosureFitSettings s;
  if (in.rheology_file) {
    if (in.theta_min_deg || in.theta_max_deg)
      throw InputError("--rheology gives theta_min and theta_max; do not also give --theta-min or --theta-max");
    const calib::RheologyLaw law = calib::read_rheology_file(*in.rheology_file).law();
    s.theta_min = law.theta_min;
    s.theta_max = law.theta_max;
    s.theta_bounds_source = "rheology file " + *in.rheology_file;
  } else if (in.theta_min_deg || in.theta_max_deg) {
    if (in.theta_min_deg) s.theta_min = *in.theta_min_deg * kDeg;
    if (in.theta_max_deg) s.theta_max = *in.theta_max_deg * kDeg;
    s.theta_bounds_source = "command line (--theta-min, --theta-max; the paper's 14 / 24 deg otherwise)";
  }
  s.restitution = in.restitution;
  if (!(s.restitution > 0.0 && s.restitution <= 1.0))
    throw InputError(fmt::format("--restitution {:g}: allowed (0, 1]", s.restitution));
  return s;
}

std::string settings_toml(const ClosureCalibrationInput& in, const calib::ClosureFitSettings& s) {
  return fmt::format("[calibrate_closure]\nwall_sweep = \"{}\"\ntheta_min_deg = {:.17g}\ntheta_max_deg = {:.17g}\n"
                     "theta_bounds_source = \"{}\"\nrestitution = {:.17g}\n",
                     in.wall_sweep.value_or(""), s.theta_min / kDeg, s.theta_max / kDeg, s.theta_bounds_source,
                     s.restitution);
}

// The influence-zone factor (issue 16), where every calibration row has a measured budget: fitted with the
// closure's own new constants, as the influence-zone closure will use them.
void fit_influence_zone_law(const calib::WallSweep& sweep, calib::ClosureCalibration& calibration) {
  const std::vector<double>& weight = sweep.more.at("budget_weight");
  const std::vector<double>& shear = sweep.more.at("budget_basal_shear");
  const std::vector<double>& mass = sweep.more.at("budget_mass");
  const std::vector<double>& S1_x = sweep.more.at("S1_x");
  std::vector<InfluenceZoneSlope> slopes;
  for (std::size_t i : calibration.rows) {
    if (!(mass[i] > 0.0) || !std::isfinite(weight[i]) || !std::isfinite(shear[i])) return;  // no budget
    InfluenceZoneSlope s;
    s.flow.theta = sweep.theta[i];
    s.flow.h1 = sweep.h1[i];
    s.flow.u1 = sweep.u1[i];
    s.flow.rho1 = sweep.rho1[i];
    s.flow.wall_height = sweep.H[i];
    s.F_weight_friction = weight[i] + shear[i];
    s.Fn = sweep.Fn[i];
    s.S1_distance = -S1_x[i];
    slopes.push_back(s);
  }
  ClosureParameters closure;  // beta = 5/4, k = 1: the analytic model's defaults
  apply_closure_file(calibration.closure, closure);
  const InfluenceZoneFit fit = fit_influence_zone(slopes, closure);
  calib::DeadZoneClosure& c = calibration.closure;
  c.influence_zone_determined = true;
  c.influence_factor = fit.factor;
  c.influence_factor_se = fit.factor_se;
  c.influence_factor_dilute = fit.dilute;
  c.influence_factor_dilute_se = fit.dilute_se;
  c.influence_length_factor = fit.length_factor;
  c.influence_length_factor_se = fit.length_factor_se;
  c.influence_cov_00 = fit.covariance[0], c.influence_cov_01 = fit.covariance[1], c.influence_cov_11 = fit.covariance[2];
  calibration.influence_fit = fit.fit;
  calibration.influence_factor_measured = fit.Pi_measured;
  calibration.influence_length_measured = fit.length_measured;
}

}  // namespace

int run_calibrate_closure(const ClosureCalibrationInput& in, bool json) {
  const std::filesystem::path out = in.out_file;
  if (in.paper) {
    if (in.wall_sweep) throw InputError("--paper writes the paper's closure; give no wall sweep file with it");
    calib::write_closure_file(out, calib::paper_dead_zone_closure(),
                              make_provenance(in.command_line, "[calibrate_closure]\npaper = true\n"));
    std::cout << (json ? nlohmann::ordered_json{{"closure_file", out.string()}, {"source", "paper"}}.dump(2) + "\n"
                       : "the paper's closure (Sec. IV A)\n  " + out.string() + "\n");
    return 0;
  }
  if (!in.wall_sweep) throw InputError("give a DEM wall sweep file (wallforce.dem_wall_sweep), or --paper");
  const calib::ClosureFitSettings settings = fit_settings(in);
  const calib::WallSweep sweep =
      calib::read_wall_sweep_file(*in.wall_sweep, {"budget_weight", "budget_basal_shear", "budget_mass", "beta_in", "S1_x"});
  calib::ClosureCalibration calibration = calib::calibrate_closure(sweep, settings);
  fit_influence_zone_law(sweep, calibration);
  const ClosureForceComparison forces =
      compare_closure_forces(sweep, calibration.rows, calib::paper_dead_zone_closure(), calibration.closure);
  calib::write_calibrated_closure_file(out, calibration, sweep,
                                       make_provenance(in.command_line, settings_toml(in, settings)));
  std::string warning;
  const auto pngs = write_closure_plots(calibration, sweep, forces, out.parent_path().empty() ? "." : out.parent_path(),
                                        out.stem().string(), warning);
  if (!warning.empty()) std::cerr << "warning: " << warning << "\n";
  for (const calib::RejectedSlope& r : calibration.rejected)
    std::cerr << fmt::format("calibrate-closure: theta = {:g} deg rejected: {}\n", r.theta / kDeg, r.reason);
  if (!calibration.closure.theta_c_determined)
    std::cerr << "warning: theta_c is not determined by the sweep (no dilute slope above theta_max, or a dilute "
                 "branch that does not rise); the file keeps Eq. 24's 90 deg\n";
  if (json) {
    std::cout << closure_summary_json(calibration, forces, out, pngs) << "\n";
  } else {
    std::cout << closure_summary_table(calibration, forces) << "  " << out.string() << "\n";
    for (const auto& p : pngs) std::cout << "  " << p.string() << "\n";
  }
  return 0;
}

}  // namespace wallforce::cli
