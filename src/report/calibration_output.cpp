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
  std::vector<Figure> figures = {mu, phi};
  if (!c.hstop.slopes.empty()) {
    // Fig. 1a: bracketed slopes with their brackets, the free fit, B with the friction law's angles, the paper.
    Figure h{folder / "hstop_of_theta.png", "h_{stop}({/Symbol q}) from flowing layers that stop (cf. Fig. 1a)",
             "slope {/Symbol q} (deg)", "h_{stop} / d", false, false, {}, {}, "inside right top"};
    std::vector<double> theta, value, half;
    for (const calib::HstopPointInput& q : c.hstop.slopes)
      if (q.bracketed) {
        theta.push_back(q.theta_deg);
        value.push_back(q.hstop_over_d);
        half.push_back(0.5 * (q.bracket_high_over_d - q.bracket_low_over_d));
      }
    FigureSeries points("DEM (bisection bracket)", theta, value, "yerrorbars pt 7 ps 1");
    points.y_error = half;
    h.series.push_back(points);
    const auto law_curve = [&](const std::string& label, double tmin, double tmax, double B, const char* style) {
      std::vector<double> x, y;
      for (int k = 1; k < 100; ++k) {
        const double t = tmin + (tmax - tmin) * k / 100.0;
        const double v = B * (tmax - t) / (t - tmin);
        if (v > 25.0) continue;
        x.push_back(t * 180 / M_PI);
        y.push_back(v);
      }
      h.series.emplace_back(label, x, y, style);
    };
    if (const auto& f = c.hstop.free_fit)
      law_curve("free fit", f->parameters[0], f->parameters[1], f->parameters[2], "lines");
    if (c.hstop.B_points > 0) {
      const calib::Rheology r = calib::rheology_from_calibration(c);
      law_curve("B with the friction law's {/Symbol q}_{min}, {/Symbol q}_{max}", r.law().theta_min, r.law().theta_max,
                c.hstop.B, "lines dashtype 3");
    }
    law_curve("paper: B = 2.3, 14-24 deg", 14 * M_PI / 180, 24 * M_PI / 180, 2.3, "lines dashtype 2");
    figures.push_back(h);
  }
  if (!render_figures(figures, warning)) return {};
  std::vector<std::filesystem::path> pngs;
  for (const Figure& f : figures) pngs.push_back(f.png);
  return pngs;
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
  if (const auto& f = c.hstop.free_fit) {
    j["hstop"] = fit_json(*f, {"theta_min_rad", "theta_max_rad", "B"});
    j["hstop"]["theta_min_deg"] = f->parameters[0] * 180 / M_PI;
    j["hstop"]["theta_max_deg"] = f->parameters[1] * 180 / M_PI;
  }
  if (c.hstop.B_points > 0) j["hstop_B_with_law_angles"] = {{"B", c.hstop.B}, {"B_se", c.hstop.B_se}};
  j["best_friction_law"] = c.best_friction_law;
  j["verdict"] = c.verdict;
  j["total_run_wall_seconds"] = c.total_wall_seconds;
  return j.dump(2);
}

}  // namespace wallforce
