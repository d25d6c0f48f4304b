#include "src/report/calibration_output.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "src/report/gnuplot_figure.hpp"

namespace wallforce {
namespace {

FigureSeries curve(const std::string& label, double I_max, double (*model)(double, const std::vector<double>&),
                   const std::vector<double>& p) {
  std::vector<double> I, y;
  for (int k = 0; k <= 100; ++k) {
    I.push_back(1.2 * I_max * k / 100.0);
    y.push_back(model(I.back(), p));
  }
  return FigureSeries(label, I, y, "lines");
}

}  // namespace

std::vector<std::filesystem::path> write_calibration_plots(const calib::RheologyCalibration& c,
                                                           const std::filesystem::path& folder, std::string& warning) {
  const calib::RheologyPoints& p = c.points;
  Figure mu{folder / "mu_of_I.png", "Effective friction from steady uniform chute flows (cf. Fig. 2a)",
            "inertial number I (Eq. 1)", "{/Symbol m}^* = tan {/Symbol q}", false, false, {}, {}, "inside right bottom"};
  FigureSeries mu_points("DEM points", p.I, p.mu, "xerrorbars pt 7 ps 1");
  mu_points.x_error = p.I_se;
  mu.series.push_back(mu_points);
  mu.series.push_back(curve("Eq. 2 fit", c.I_max, calib::model_friction_eq2, c.eq2.parameters));
  if (c.eq3_fitted) mu.series.push_back(curve("Eq. 3 fit", c.I_max, calib::model_friction_eq3, c.eq3.parameters));
  mu.series.push_back(curve("paper: Eq. 3, {/Symbol q}_{min} = 14, {/Symbol q}_{max} = 24 deg, I_0 = 0.3", c.I_max,
                            calib::model_friction_eq3,
                            {std::tan(14 * M_PI / 180), std::tan(24 * M_PI / 180), 0.3}));
  mu.series.back().style = "lines dashtype 2";

  Figure phi{folder / "phi_of_I.png", "Volume fraction (cf. Fig. 2b)", "inertial number I (Eq. 1)",
             "{/Symbol f}_{3D} = (2/3) {/Symbol f}_{2D}", false, false, {}, {}, "inside left bottom"};
  FigureSeries phi_points("DEM points", p.I, p.phi, "xyerrorbars pt 7 ps 1");
  phi_points.x_error = p.I_se;
  phi_points.y_error = p.phi_se;
  phi.series.push_back(phi_points);
  phi.series.push_back(curve("Eq. 6 fit", c.I_max, calib::model_volume_fraction_eq6, c.eq6.parameters));
  phi.series.push_back(curve("paper: Eq. 6, {/Symbol f}_{max} = 0.55, {/Symbol f}_{min} = 0.4", c.I_max,
                             calib::model_volume_fraction_eq6, {0.55, 0.40}));
  phi.series.back().style = "lines dashtype 2";
  if (!render_figures({mu, phi}, warning)) return {};
  return {mu.png, phi.png};
}

std::string calibration_summary_json(const calib::RheologyCalibration& c, const std::filesystem::path& file,
                                     std::size_t ran, std::size_t reused) {
  const auto fit_json = [](const calib::FitResult& f, std::initializer_list<const char*> names) {
    nlohmann::ordered_json j;
    std::size_t k = 0;
    for (const char* name : names) {
      j[name] = f.parameters[k];
      j[std::string(name) + "_se"] = f.standard_error(k);
      j[std::string(name) + "_se_scaled"] = f.standard_error_scaled(k);
      ++k;
    }
    j["reduced_chi2"] = f.chi2 / f.dof;
    j["birge_ratio"] = f.birge_ratio();
    j["p_value"] = f.p_value;
    return j;
  };
  nlohmann::ordered_json j;
  j["rheology_file"] = file.string();
  j["points"] = c.points.I.size();
  j["rejected"] = c.rejected.size();
  j["runs_ran"] = ran;
  j["runs_reused"] = reused;
  j["I_min"] = c.I_min;
  j["I_max"] = c.I_max;
  j["eq2"] = fit_json(c.eq2, {"mu_min", "b"});
  j["eq2"]["theta_min_deg"] = std::atan(c.eq2.parameters[0]) * 180 / M_PI;
  if (c.eq3_fitted) {
    j["eq3"] = fit_json(c.eq3, {"mu_min", "mu_max", "I0"});
    j["eq3"]["theta_min_deg"] = std::atan(c.eq3.parameters[0]) * 180 / M_PI;
    j["eq3"]["theta_max_deg"] = std::atan(c.eq3.parameters[1]) * 180 / M_PI;
  }
  j["eq6"] = fit_json(c.eq6, {"phi_max", "phi_min"});
  j["best_friction_law"] = c.best_friction_law;
  j["verdict"] = c.verdict;
  j["total_run_wall_seconds"] = c.total_wall_seconds;
  return j.dump(2);
}

}  // namespace wallforce
