#include "src/report/closure_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>

#include "src/report/gnuplot_figure.hpp"

namespace wallforce {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::vector<double> degrees(const std::vector<double>& rad) {
  std::vector<double> d;
  for (double x : rad) d.push_back(x / kDeg);
  return d;
}

std::vector<double> pick(const std::vector<double>& v, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  for (std::size_t i : rows) out.push_back(v[i]);
  return out;
}

/// A law y(theta) in degrees over [lo, hi], as a line.
template <typename Law>
FigureSeries law_curve(const std::string& label, double lo, double hi, Law law, const std::string& style = "lines") {
  std::vector<double> x, y;
  for (int k = 0; k <= 200; ++k) {
    const double theta = lo + (hi - lo) * k / 200.0;
    const double v = law(theta);
    if (!std::isfinite(v)) continue;
    x.push_back(theta / kDeg);
    y.push_back(v);
  }
  return FigureSeries(label, x, y, style);
}

FigureSeries points(const std::string& label, std::vector<double> x, std::vector<double> y, std::vector<double> y_se) {
  const bool errors = std::any_of(y_se.begin(), y_se.end(), [](double s) { return s > 0.0; });
  FigureSeries s(label, std::move(x), std::move(y), errors ? "yerrorbars pt 7 ps 1" : "points pt 7 ps 1");
  if (errors) s.y_error = std::move(y_se);
  return s;
}

/// A model evaluated at the points, as a line through them sorted by x (the sweep's I follows its slopes).
FigureSeries sorted_by_x(const std::string& label, const std::vector<double>& x_values, const std::vector<double>& y,
                        const std::string& style) {
  std::vector<std::size_t> order(x_values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x_values[a] < x_values[b]; });
  std::vector<double> x, v;
  for (std::size_t k : order)
    if (std::isfinite(x_values[k]) && std::isfinite(y[k])) {
      x.push_back(x_values[k]);
      v.push_back(y[k]);
    }
  return FigureSeries(label, x, v, style);
}

std::string pm(const calib::Estimate& e, double scale = 1.0, int digits = 3) {
  if (!e.determined) return "not determined";
  return fmt::format("{:.{}f} ± {:.{}f}", e.value / scale, digits, e.se / scale, digits);
}

nlohmann::ordered_json estimate_json(const calib::Estimate& e, double scale = 1.0) {
  if (!e.determined) return nullptr;
  return {{"value", e.value / scale}, {"se", e.se / scale}};
}

}  // namespace

std::vector<std::filesystem::path> write_closure_plots(const calib::ClosureCalibration& c, const calib::WallSweep& s,
                                                       const ClosureForceComparison& forces,
                                                       const std::filesystem::path& folder, const std::string& stem,
                                                       std::string& warning) {
  const calib::DeadZoneClosure ours = c.closure, paper = calib::paper_dead_zone_closure();
  const std::vector<double> theta = pick(s.theta, c.rows), I = pick(s.I, c.rows);
  const std::vector<double> theta_deg = degrees(theta);
  const double lo = std::min(*std::min_element(theta.begin(), theta.end()), paper.theta_min) + 1e-6;
  const double hi = *std::max_element(theta.begin(), theta.end());
  const std::string ours_label = "our closure", paper_label = "paper";
  std::vector<Figure> figures;

  Figure a{folder / (stem + "_alpha_sl.png"), "Free-surface angle (cf. Fig. 6a)", "slope {/Symbol q} (deg)",
           "{/Symbol a}_{sl} (deg)", false, false, {c.settings.theta_max / kDeg}, {}, "inside left top"};
  a.series.push_back(points("DEM", theta_deg, degrees(pick(s.alpha_sl, c.rows)), degrees(pick(s.alpha_sl_se, c.rows))));
  a.series.push_back(law_curve(ours_label + ", Eqs. 17-18 fitted", lo, hi,
                               [&](double t) { return calib::free_surface_angle_law(t, ours) / kDeg; }));
  const auto line_curve = [&](const std::optional<calib::FitResult>& fit, const char* label, double from, double to) {
    if (fit)
      a.series.push_back(law_curve(label, from, to, [&](double t) { return (fit->parameters[0] + fit->parameters[1] * t) / kDeg; },
                                   "lines dashtype 3"));
  };
  line_curve(c.free_surface.dense_line, "dense-regime line", lo, c.settings.theta_max);
  line_curve(c.free_surface.dilute_line, "dilute-regime line", c.settings.theta_max, hi);
  a.series.push_back(law_curve("paper, Eqs. 23-24", lo, hi,
                               [&](double t) { return calib::free_surface_angle_law(t, paper) / kDeg; }, "lines dashtype 2"));
  figures.push_back(a);

  Figure b{folder / (stem + "_dead_zone_angles.png"), "Dead-zone and free-surface angles to the horizontal (cf. Fig. 6b)",
           "slope {/Symbol q} (deg)", "angle (deg)", false, false, {}, {}, "inside left top"};
  std::vector<double> dz, dz_se, sl;
  for (std::size_t i : c.rows) {
    dz.push_back((s.theta[i] - s.alpha_zm[i]) / kDeg);
    dz_se.push_back(s.alpha_zm_se[i] / kDeg);
    sl.push_back((s.theta[i] - s.alpha_sl[i]) / kDeg);
  }
  b.series.push_back(points("DEM {/Symbol q} - {/Symbol a}_{zm}", theta_deg, dz, dz_se));
  b.series.push_back(points("DEM {/Symbol q} - {/Symbol a}_{sl}", theta_deg, sl, degrees(pick(s.alpha_sl_se, c.rows))));
  b.series.back().style = b.series.back().y_error.empty() ? "points pt 5 ps 1" : "yerrorbars pt 5 ps 1";
  b.series.push_back(law_curve(ours_label + ": {/Symbol q} - {/Symbol a}_{zm} fitted", lo, hi,
                               [&](double) { return ours.dead_zone_angle / kDeg; }));
  b.series.push_back(law_curve(ours_label + ": {/Symbol q} - {/Symbol a}_{sl}", lo, hi,
                               [&](double t) { return (t - calib::free_surface_angle_law(t, ours)) / kDeg; }));
  b.series.push_back(law_curve("paper: {/Symbol q}_{min}", lo, hi, [&](double) { return paper.theta_min / kDeg; },
                               "lines dashtype 2"));
  b.series.push_back(law_curve("paper: {/Symbol q} - {/Symbol a}_{sl}, Eqs. 23-24", lo, hi,
                               [&](double t) { return (t - calib::free_surface_angle_law(t, paper)) / kDeg; },
                               "lines dashtype 2"));
  figures.push_back(b);

  const calib::InfluenceLengthCheck& L = c.influence;
  Figure cfig{folder / (stem + "_influence_length.png"), "Influence length (cf. Fig. 6c)", "inertial number I",
              "L / H", false, false, {}, {}, "inside right top"};
  cfig.series.push_back(points("DEM", L.I, L.L_over_H, L.L_over_H_se));
  cfig.series.push_back(sorted_by_x(ours_label + ": 1/tan({/Symbol q} - ({/Symbol q} - {/Symbol a}_{zm}))", L.I,
                                       L.closure_L_over_H, "linespoints pt 6"));
  cfig.series.push_back(sorted_by_x("paper: 1/tan({/Symbol q} - {/Symbol q}_{min})", L.I, L.paper_L_over_H,
                                       "linespoints dashtype 2 pt 4"));
  figures.push_back(cfig);

  Figure d{folder / (stem + "_depth_ratio.png"), "Depth ratio (cf. Fig. 6d)", "inertial number I",
           "{/Symbol d}_h = h_2 / h_1", false, false, {}, {}, "inside left top"};
  std::vector<double> dh, dh_se, dh_ours, dh_paper;
  const auto eq22 = [](double t, const calib::DeadZoneClosure& k) {
    const double alpha_zm = t - k.dead_zone_angle;
    const double alpha = 0.5 * (calib::free_surface_angle_law(t, k) + alpha_zm);  // Eq. (19)
    return 1.0 / (1.0 - k.kappa * alpha);                                        // Eq. (22)
  };
  for (std::size_t i : c.rows) {
    dh.push_back(s.h2[i] / s.h1[i]);
    dh_se.push_back(s.h2_se[i] / s.h1[i]);
    dh_ours.push_back(eq22(s.theta[i], ours));
    dh_paper.push_back(eq22(s.theta[i], paper));
  }
  d.series.push_back(points("DEM", I, dh, dh_se));
  d.series.push_back(sorted_by_x(fmt::format("{}: Eq. 22, {{/Symbol k}} = {:.3f}", ours_label, ours.kappa), I, dh_ours,
                                    "linespoints pt 6"));
  d.series.push_back(sorted_by_x("paper: Eq. 22, {/Symbol k}_e = 0.32", I, dh_paper, "linespoints dashtype 2 pt 4"));
  figures.push_back(d);

  Figure e{folder / (stem + "_mu_zm.png"), "Basal friction in the dead zone (cf. Fig. 7b)", "inertial number I",
           "{/Symbol m}_{zm}", false, false, {}, {}, "inside right top"};
  e.series.push_back(points("DEM", I, pick(s.mu_zm, c.rows), pick(s.mu_zm_se, c.rows)));
  const double I_lo = *std::min_element(I.begin(), I.end()), I_hi = *std::max_element(I.begin(), I.end());
  e.series.push_back(FigureSeries(fmt::format("{}: mean {:.3f}", ours_label, ours.mu_zm), {I_lo, I_hi},
                                  {ours.mu_zm, ours.mu_zm}, "lines"));
  if (c.friction.line) {
    const auto& p = c.friction.line->parameters;
    e.series.push_back(FigureSeries("linear fit in I", {I_lo, I_hi}, {p[0] + p[1] * I_lo, p[0] + p[1] * I_hi},
                                    "lines dashtype 3"));
  }
  e.series.push_back(FigureSeries("paper: tan {/Symbol q}_{min}", {I_lo, I_hi}, {paper.mu_zm, paper.mu_zm},
                                  "lines dashtype 2"));
  figures.push_back(e);

  Figure f{folder / (stem + "_wall_force.png"), "Normal force on the wall (cf. Fig. 8a)", "slope {/Symbol q} (deg)",
           "F_n (N/m)", false, false, {}, {}, "inside left top"};
  f.series.push_back(points("DEM", degrees(forces.theta), forces.Fn_dem, forces.Fn_dem_se));
  f.series.push_back(sorted_by_x("analytic model, our closure", degrees(forces.theta), forces.Fn_closure, "linespoints pt 6"));
  f.series.push_back(sorted_by_x("analytic model, paper's closure", degrees(forces.theta), forces.Fn_paper,
                                    "linespoints dashtype 2 pt 4"));
  figures.push_back(f);

  if (!render_figures(figures, warning)) return {};
  std::vector<std::filesystem::path> pngs;
  for (const Figure& fig : figures) pngs.push_back(fig.png);
  return pngs;
}

std::string closure_summary_table(const calib::ClosureCalibration& c, const ClosureForceComparison& forces) {
  const calib::DeadZoneClosure& k = c.closure;
  const calib::FreeSurfaceFit& f = c.free_surface;
  std::string out = fmt::format(
      "closure from {} steady slopes ({} rejected), theta in [{:.2f}, {:.2f}] deg; theta_min = {:.2f} deg, theta_max = "
      "{:.2f} deg from {}\n",
      c.rows.size(), c.rejected.size(), k.theta_valid_min / kDeg, k.theta_valid_max / kDeg, c.settings.theta_min / kDeg,
      c.settings.theta_max / kDeg, c.settings.theta_bounds_source);
  out += fmt::format("  {:<34} {:>24} {:>12}\n", "constant", "ours (± std. error)", "paper");
  const auto row = [&](const std::string& name, const std::string& ours, const std::string& paper) {
    out += fmt::format("  {:<34} {:>24} {:>12}\n", name, ours, paper);
  };
  row("alpha_sl_c (deg), Eqs. 17-18", pm(f.alpha_sl_c, kDeg, 2), "14 (Eq. 23)");
  row("theta_c (deg), Eqs. 17-18", k.theta_c_determined ? pm(f.theta_c, kDeg, 1) : "not determined", "90 (Eq. 24)");
  row("theta - alpha_zm (deg), Fig. 6b", pm(c.dead_zone.dead_zone_angle, kDeg, 2), "14");
  row("kappa, Eq. 22", pm(c.kappa.kappa, 1.0, 4), fmt::format("{:.4f}", c.kappa.kappa_e));
  row("mu_zm, Fig. 7b", pm(c.friction.mean, 1.0, 4), fmt::format("{:.4f}", std::tan(14 * kDeg)));
  if (k.influence_zone_determined) {
    row("influence zone Pi, theta <= theta_max", fmt::format("{:.4f} ± {:.4f}", k.influence_factor, k.influence_factor_se), "-");
    row("influence zone Pi, theta > theta_max", fmt::format("{:.4f} ± {:.4f}", k.influence_factor_dilute, k.influence_factor_dilute_se), "-");
    row("S1 upstream of the wall / L, > theta_max", fmt::format("{:.4f} ± {:.4f}", k.influence_length_factor, k.influence_length_factor_se), "-");
  }
  if (c.momentum_flux) {
    row("beta_0 (beta(I) at S1)", pm(c.momentum_flux->beta_0, 1.0, 4), "1.25 (beta)");
    row("I_beta", pm(c.momentum_flux->I_beta, 1.0, 4), "-");
  }
  out += "  checks of the paper's laws:\n";
  out += fmt::format("    dense line ({} pts): zero at {} deg (Eq. 17: theta_min), alpha_sl(theta_max) = {} deg\n",
                     f.dense_points, pm(f.dense_zero, kDeg, 2), pm(f.dense_at_theta_max, kDeg, 2));
  out += fmt::format("    dilute line ({} pts): alpha_sl(theta_max) = {} deg, reaches 90 deg at {} deg\n", f.dilute_points,
                     pm(f.dilute_at_theta_max, kDeg, 2), pm(f.dilute_theta_c, kDeg, 1));
  out += fmt::format("    (theta - alpha_zm) - theta_min = {:.2f} standard errors; slope of alpha_zm(theta) = {} (law: 1)\n",
                     c.dead_zone.z_vs_theta_min, pm(c.dead_zone.line_slope, 1.0, 3));
  if (c.kappa_measured_alpha)
    out += fmt::format("    kappa with the DEM's measured alpha in place of Eq. 19: {}\n",
                       pm(c.kappa_measured_alpha->kappa, 1.0, 4));
  out += fmt::format("    kappa - kappa_e = {:.2f} standard errors; mu_zm - tan(theta_min) = {:.2f} standard errors; "
                     "mu_zm spread {:.4f}{}\n",
                     c.kappa.z_vs_kappa_e, c.friction.z_vs_tan_theta_min, c.friction.spread,
                     c.friction.line ? fmt::format(", slope d mu_zm/dI = {:.3f} ± {:.3f}", c.friction.line->parameters[1],
                                                   c.friction.line->standard_error_scaled(1))
                                     : "");
  out += fmt::format("    L/H: rms relative deviation {:.3f} (our angle), {:.3f} (theta_min); angle fitting L/H best {} deg\n",
                     c.influence.rms_relative_closure, c.influence.rms_relative_paper,
                     pm(c.influence.angle_from_L, kDeg, 2));
  out += fmt::format("  analytic Fn on the DEM's incoming flows ({} slopes): rms relative deviation from the DEM's Fn "
                     "{:.1f} % with the paper's closure, {:.1f} % with ours; ours changes Fn by {:+.1f} % on average "
                     "(largest |change| {:.1f} %)\n",
                     forces.compared, 100 * forces.rms_relative_paper, 100 * forces.rms_relative_closure,
                     100 * forces.mean_relative_change, 100 * forces.max_abs_relative_change);
  return out;
}

std::string closure_summary_json(const calib::ClosureCalibration& c, const ClosureForceComparison& forces,
                                 const std::filesystem::path& file, const std::vector<std::filesystem::path>& pngs) {
  const calib::DeadZoneClosure& k = c.closure;
  const calib::DeadZoneClosure paper = calib::paper_dead_zone_closure();
  const calib::FreeSurfaceFit& f = c.free_surface;
  nlohmann::ordered_json j;
  j["closure_file"] = file.string();
  j["slopes_used"] = c.rows.size();
  j["slopes_rejected"] = c.rejected.size();
  j["theta_valid_deg"] = {k.theta_valid_min / kDeg, k.theta_valid_max / kDeg};
  j["theta_min_deg"] = c.settings.theta_min / kDeg;
  j["theta_max_deg"] = c.settings.theta_max / kDeg;
  j["theta_bounds_source"] = c.settings.theta_bounds_source;
  j["constants"] = {
      {"alpha_sl_c_deg", estimate_json(f.alpha_sl_c, kDeg)},
      {"theta_c_deg", k.theta_c_determined ? estimate_json(f.theta_c, kDeg) : nullptr},
      {"dead_zone_angle_deg", estimate_json(c.dead_zone.dead_zone_angle, kDeg)},
      {"kappa", estimate_json(c.kappa.kappa)},
      {"mu_zm", estimate_json(c.friction.mean)}};
  if (k.influence_zone_determined) {
    j["constants"]["influence_factor"] = {{"value", k.influence_factor}, {"se", k.influence_factor_se}};
    j["constants"]["influence_factor_dilute"] = {{"value", k.influence_factor_dilute}, {"se", k.influence_factor_dilute_se}};
    j["constants"]["influence_length_factor"] = {{"value", k.influence_length_factor}, {"se", k.influence_length_factor_se}};
  }
  if (c.momentum_flux) {
    j["constants"]["beta_0"] = estimate_json(c.momentum_flux->beta_0);
    j["constants"]["I_beta"] = estimate_json(c.momentum_flux->I_beta);
  }
  j["paper"] = {{"alpha_sl_c_deg", paper.alpha_sl_c / kDeg}, {"theta_c_deg", paper.theta_c / kDeg},
                {"dead_zone_angle_deg", paper.dead_zone_angle / kDeg}, {"kappa", paper.kappa}, {"mu_zm", paper.mu_zm}};
  j["checks"] = {{"dense_points", f.dense_points},
                 {"dilute_points", f.dilute_points},
                 {"dense_line_zero_deg", estimate_json(f.dense_zero, kDeg)},
                 {"dense_line_alpha_sl_c_deg", estimate_json(f.dense_at_theta_max, kDeg)},
                 {"dilute_line_alpha_sl_c_deg", estimate_json(f.dilute_at_theta_max, kDeg)},
                 {"dilute_line_theta_c_deg", estimate_json(f.dilute_theta_c, kDeg)},
                 {"dead_zone_angle_z_vs_theta_min", c.dead_zone.z_vs_theta_min},
                 {"alpha_zm_line_slope", estimate_json(c.dead_zone.line_slope)},
                 {"kappa_e", c.kappa.kappa_e},
                 {"kappa_z_vs_kappa_e", c.kappa.z_vs_kappa_e},
                 {"kappa_measured_alpha", c.kappa_measured_alpha ? estimate_json(c.kappa_measured_alpha->kappa) : nullptr},
                 {"mu_zm_spread", c.friction.spread},
                 {"mu_zm_z_vs_tan_theta_min", c.friction.z_vs_tan_theta_min},
                 {"mu_zm_line_slope", c.friction.line ? estimate_json(calib::parameter_estimate(*c.friction.line, 1)) : nullptr},
                 {"L_over_H_rms_relative_closure", c.influence.rms_relative_closure},
                 {"L_over_H_rms_relative_paper", c.influence.rms_relative_paper},
                 {"dead_zone_angle_from_L_deg", estimate_json(c.influence.angle_from_L, kDeg)}};
  j["wall_force"] = {{"slopes_compared", forces.compared},
                     {"rms_relative_paper", forces.rms_relative_paper},
                     {"rms_relative_closure", forces.rms_relative_closure},
                     {"mean_relative_change", forces.mean_relative_change},
                     {"max_abs_relative_change", forces.max_abs_relative_change}};
  j["png"] = nlohmann::json::array();
  for (const auto& p : pngs) j["png"].push_back(p.string());
  return j.dump(2);
}

}  // namespace wallforce
