#include "src/report/wall_sweep_output.hpp"

#include <cmath>

#include "control_volume/momentum_balance.hpp"
#include "core/hdf5_file.hpp"
#include "src/report/gnuplot_figure.hpp"

namespace wallforce {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<double> column(const std::vector<WallSummary>& runs, double WallSummary::*member) {
  std::vector<double> v;
  for (const WallSummary& s : runs) v.push_back(s.*member);
  return v;
}

template <class F>
std::vector<double> derived(const std::vector<WallSummary>& runs, F&& f) {
  std::vector<double> v;
  for (const WallSummary& s : runs) v.push_back(f(s));
  return v;
}

}  // namespace

double hydrostatic_force(const WallSummary& s, double gravity) {
  return hydrostatic_force(s.rho1, gravity, s.h1, s.theta_deg * kDeg);
}

std::filesystem::path write_wall_sweep(const std::vector<WallSummary>& runs, double gravity, double theta_min_deg,
                                       const std::filesystem::path& folder, const Provenance& provenance) {
  const std::filesystem::path file = folder / "wall_sweep.h5";
  Hdf5Writer h5(file);
  write_provenance(h5, provenance);
  h5.set_attribute("/", "schema", "wallforce.dem_wall_sweep");
  h5.set_attribute("/", "schema_version", 1.0);
  h5.set_attribute("/sweep", "theta_min_deg", theta_min_deg);
  for (const WallSummaryField& f : wall_summary_fields())
    h5.write_dataset(std::string("/sweep/") + f.name, column(runs, f.member), f.unit, "one value per slope");
  h5.write_dataset("/sweep/steady_reached", derived(runs, [](const WallSummary& s) { return s.steady_reached ? 1.0 : 0.0; }),
                   "1", "1 when the wall run reached its steady state");
  std::vector<std::string> domains;
  for (const WallSummary& s : runs) domains.push_back(s.domain);
  h5.write_strings("/sweep/domain", domains);
  h5.write_dataset("/sweep/F0_hydro", derived(runs, [&](const WallSummary& s) { return hydrostatic_force(s, gravity); }),
                   "N/m", "(1/2) rho1 g cos(theta) h1^2");
  h5.write_dataset("/sweep/Fn_over_F0_hydro", derived(runs, [&](const WallSummary& s) {
                     const double f0 = hydrostatic_force(s, gravity);
                     return f0 > 0.0 ? s.Fn / f0 : 0.0;
                   }),
                   "1", "Fig. 4c inset");
  h5.commit();
  return file;
}

std::vector<std::filesystem::path> write_wall_sweep_plots(const std::vector<WallSummary>& runs, double gravity,
                                                          double theta_min_deg, const std::filesystem::path& folder,
                                                          std::string& warning) {
  if (runs.empty()) {
    warning = "no slope produced a result: nothing to draw";
    return {};
  }
  const std::vector<double> theta = column(runs, &WallSummary::theta_deg), I = column(runs, &WallSummary::I);
  const std::vector<double> fn = column(runs, &WallSummary::Fn), fn_ci = column(runs, &WallSummary::Fn_ci);
  const std::vector<double> ratio = derived(runs, [&](const WallSummary& s) {
    const double f0 = hydrostatic_force(s, gravity);
    return f0 > 0.0 ? s.Fn / f0 : 0.0;
  });
  const std::vector<double> ratio_ci = derived(runs, [&](const WallSummary& s) {
    const double f0 = hydrostatic_force(s, gravity);
    return f0 > 0.0 ? s.Fn_ci / f0 : 0.0;
  });
  const std::vector<double> dead_angle = derived(runs, [](const WallSummary& s) { return s.theta_deg - s.alpha_zm_deg; });
  const std::vector<double> l_over_h = derived(runs, [](const WallSummary& s) { return s.H > 0.0 ? s.L / s.H : 0.0; });
  const std::vector<double> l_estimate = derived(runs, [&](const WallSummary& s) {
    return s.theta_deg > theta_min_deg ? 1.0 / std::tan((s.theta_deg - theta_min_deg) * kDeg) : 0.0;
  });

  std::vector<Figure> figures;
  Figure force{folder / "Fn_of_theta.png", "Mean normal force on the wall (cf. Fig. 4c)", "slope {/Symbol q} (deg)",
               "F_n (N/m)", false, false, {}, {}, "inside right top"};
  FigureSeries fs("DEM, minimal domain (95 % CI)", theta, fn, "yerrorbars pt 7 ps 1");
  fs.y_error = fn_ci;
  force.series.push_back(fs);
  figures.push_back(force);

  Figure scaled{folder / "Fn_over_F0_of_I.png", "Rescaled force (cf. Fig. 4c inset)", "inertial number I",
                "F_n / F_0^{hydro}", false, false, {}, {}, "inside right top"};
  FigureSeries ss("DEM (95 % CI)", I, ratio, "yerrorbars pt 7 ps 1");
  ss.y_error = ratio_ci;
  scaled.series.push_back(ss);
  scaled.series.emplace_back("paper: about 4 in the dense regime", std::vector<double>{0.0, 0.4},
                             std::vector<double>{4.0, 4.0}, "lines dashtype 2");
  figures.push_back(scaled);

  for (int by_I = 0; by_I < 2; ++by_I) {
    const std::vector<double>& x = by_I ? I : theta;
    const std::string xl = by_I ? "inertial number I" : "slope {/Symbol q} (deg)";
    const std::string suffix = by_I ? "_of_I.png" : "_of_theta.png";
    Figure angles{folder / ("angles" + suffix), "Dead-zone and free-surface angles (cf. Fig. 6a, b)", xl, "angle (deg)",
                  false, false, {}, {}, "inside left top"};
    angles.series.emplace_back("{/Symbol a}_{zm}", x, column(runs, &WallSummary::alpha_zm_deg), "linespoints pt 7");
    angles.series.emplace_back("{/Symbol a}_{sl}", x, column(runs, &WallSummary::alpha_sl_deg), "linespoints pt 5");
    angles.series.emplace_back("{/Symbol q} - {/Symbol a}_{zm}", x, dead_angle, "linespoints pt 9");
    angles.series.emplace_back("{/Symbol q}_{min}", std::vector<double>{x.front(), x.back()},
                               std::vector<double>{theta_min_deg, theta_min_deg}, "lines dashtype 2");
    figures.push_back(angles);
    Figure length{folder / ("L_over_H" + suffix), "Length of the dead zone (cf. Fig. 6c)", xl, "L / H", false, false,
                  {}, {}, "inside right top"};
    length.series.emplace_back("DEM", x, l_over_h, "linespoints pt 7");
    length.series.emplace_back("1 / tan({/Symbol q} - {/Symbol q}_{min})", x, l_estimate, "lines dashtype 2");
    figures.push_back(length);
  }

  Figure mu{folder / "mu_zm_of_I.png", "Basal friction in the dead zone (cf. Fig. 7b)", "inertial number I",
            "{/Symbol m}_{zm} = P_{/Symbol m}(-L/3)", false, false, {}, {}, "inside right top"};
  mu.series.emplace_back("DEM", I, column(runs, &WallSummary::mu_zm), "linespoints pt 7");
  mu.series.emplace_back("tan {/Symbol q}_{min}", std::vector<double>{I.front(), I.back()},
                         std::vector<double>(2, std::tan(theta_min_deg * kDeg)), "lines dashtype 2");
  figures.push_back(mu);
  if (!render_figures(figures, warning)) return {};
  std::vector<std::filesystem::path> pngs;
  for (const Figure& f : figures) pngs.push_back(f.png);
  return pngs;
}

}  // namespace wallforce
