#include "calib/closure_fits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace wallforce::calib {
namespace {

constexpr double kRightAngle = M_PI / 2.0;
constexpr double kDeg = M_PI / 180.0;

/// x, y, se of the rows where x and y are finite (a missing error counts as unknown, 0).
struct Columns {
  std::vector<double> x, y, se;
  std::size_t size() const { return x.size(); }
};

Columns finite_rows(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& se,
                    const std::function<bool(double)>& keep = [](double) { return true; }) {
  Columns c;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && keep(x[i])) {
      c.x.push_back(x[i]);
      c.y.push_back(y[i]);
      c.se.push_back(i < se.size() && std::isfinite(se[i]) ? se[i] : 0.0);
    }
  return c;
}

/// Unknown errors on some points make the whole fit residual-based (least_squares_fit needs all or none).
void drop_partial_errors(Columns& c) {
  const bool all = std::all_of(c.se.begin(), c.se.end(), [](double s) { return s > 0.0; });
  if (!all) std::fill(c.se.begin(), c.se.end(), 0.0);
}

/// The rows a one-parameter closure fit can use; InputError when fewer than 2 (1 parameter + its error).
Columns fit_rows(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& se,
                 const std::string& what) {
  Columns c = finite_rows(x, y, se);
  drop_partial_errors(c);
  if (c.size() < 2) throw InputError(fmt::format("{}: {} steady point(s) with finite values; need 2", what, c.size()));
  return c;
}

double line(double x, const std::vector<double>& p) { return p[0] + p[1] * x; }

std::optional<FitResult> fit_line(const Columns& c, const std::string& what) {
  if (c.size() < 3) return std::nullopt;  // a line and an error estimate need 3 points
  return fit_least_squares(line, c.x, c.y, c.se, {c.y.front(), 0.0}, what);
}

}  // namespace

Estimate derived_estimate(const FitResult& fit, double value, const std::vector<double>& g) {
  const std::size_t p = fit.parameters.size();
  double variance = 0.0;
  for (std::size_t a = 0; a < p; ++a)
    for (std::size_t b = 0; b < p; ++b) variance += g[a] * fit.covariance[a * p + b] * g[b];
  Estimate e;
  e.value = value;
  e.se = fit.birge_ratio() * std::sqrt(std::max(0.0, variance));
  e.determined = std::isfinite(value) && std::isfinite(e.se);
  return e;
}

Estimate parameter_estimate(const FitResult& fit, std::size_t k) {
  return {fit.parameters[k], fit.standard_error_scaled(k), true};
}

FreeSurfaceFit fit_free_surface_angle(const std::vector<double>& theta, const std::vector<double>& alpha_sl,
                                      const std::vector<double>& alpha_sl_se, double theta_min, double theta_max) {
  FreeSurfaceFit r;
  Columns all = finite_rows(theta, alpha_sl, alpha_sl_se);
  drop_partial_errors(all);
  for (double t : all.x) (t <= theta_max ? r.dense_points : r.dilute_points)++;
  if (r.dense_points == 0)
    throw InputError(fmt::format("alpha_sl fit (Eqs. 17-18): no steady point at or below theta_max = {:.4g} deg",
                                 theta_max / kDeg));
  // Eq. (17) below theta_max; Eq. (18) above it, written with its slope a2 so that the fit stays
  // linear (theta_c = theta_max + (pi/2 - alpha_sl_c)/a2 follows).
  const auto closure_model = [theta_min, theta_max](double t, const std::vector<double>& p) {
    if (t <= theta_max) return p[0] * (t - theta_min) / (theta_max - theta_min);
    return p[0] + p[1] * (t - theta_max);
  };
  const bool dilute = r.dilute_points > 0;
  r.closure = fit_least_squares(closure_model, all.x, all.y, all.se,
                                dilute ? std::vector<double>{theta_min, 1.0} : std::vector<double>{theta_min},
                                "alpha_sl fit (Eqs. 17-18)");
  r.alpha_sl_c = parameter_estimate(r.closure, 0);
  if (dilute && r.closure.parameters[1] > 0.0) {
    const double a = r.closure.parameters[0], a2 = r.closure.parameters[1];
    r.theta_c = derived_estimate(r.closure, theta_max + (kRightAngle - a) / a2,
                                 {-1.0 / a2, -(kRightAngle - a) / (a2 * a2)});
  }

  const auto regime_line = [&](bool dense) {
    Columns c = finite_rows(theta, alpha_sl, alpha_sl_se, [&](double t) { return (t <= theta_max) == dense; });
    drop_partial_errors(c);
    return fit_line(c, dense ? "alpha_sl line, dense regime" : "alpha_sl line, dilute regime");
  };
  r.dense_line = regime_line(true);
  if (r.dense_line) {
    const double b = r.dense_line->parameters[0], a = r.dense_line->parameters[1];
    if (a != 0.0) r.dense_zero = derived_estimate(*r.dense_line, -b / a, {-1.0 / a, b / (a * a)});
    r.dense_at_theta_max = derived_estimate(*r.dense_line, b + a * theta_max, {1.0, theta_max});
  }
  r.dilute_line = regime_line(false);
  if (r.dilute_line) {
    const double b = r.dilute_line->parameters[0], a = r.dilute_line->parameters[1];
    r.dilute_at_theta_max = derived_estimate(*r.dilute_line, b + a * theta_max, {1.0, theta_max});
    if (a > 0.0)
      r.dilute_theta_c = derived_estimate(*r.dilute_line, (kRightAngle - b) / a,
                                          {-1.0 / a, -(kRightAngle - b) / (a * a)});
  }
  return r;
}

DeadZoneAngleFit fit_dead_zone_angle(const std::vector<double>& theta, const std::vector<double>& alpha_zm,
                                     const std::vector<double>& alpha_zm_se, double theta_min) {
  const Columns c = fit_rows(theta, alpha_zm, alpha_zm_se, "alpha_zm fit (Fig. 6b)");
  DeadZoneAngleFit r;
  r.constant = fit_least_squares([](double t, const std::vector<double>& p) { return t - p[0]; }, c.x, c.y, c.se,
                                 {theta_min}, "alpha_zm fit, alpha_zm = theta - dead-zone angle (Fig. 6b)");
  r.dead_zone_angle = parameter_estimate(r.constant, 0);
  r.z_vs_theta_min = (r.dead_zone_angle.value - theta_min) / r.dead_zone_angle.se;
  r.line = fit_line(c, "alpha_zm line");
  if (r.line) r.line_slope = parameter_estimate(*r.line, 1);
  return r;
}

KappaFit fit_kappa(const std::vector<double>& alpha, const std::vector<double>& h1, const std::vector<double>& h1_se,
                   const std::vector<double>& h2, const std::vector<double>& h2_se, double restitution) {
  std::vector<double> y(alpha.size(), NAN), se(alpha.size(), 0.0);
  for (std::size_t i = 0; i < alpha.size(); ++i) {
    if (!(h1[i] > 0.0 && h2[i] > 0.0)) continue;
    y[i] = 1.0 - h1[i] / h2[i];  // kappa alpha by Eq. (22)
    const double s1 = h1_se[i] / h2[i], s2 = h1[i] * h2_se[i] / (h2[i] * h2[i]);
    se[i] = h2_se[i] > 0.0 ? std::sqrt(s1 * s1 + s2 * s2) : 0.0;  // h2's error is the one that matters
  }
  const Columns c = fit_rows(alpha, y, se, "kappa fit (Eq. 22), points with h1, h2 and alpha");
  KappaFit r;
  r.points = c.size();
  r.fit = fit_least_squares([](double a, const std::vector<double>& p) { return p[0] * a; }, c.x, c.y, c.se,
                            {0.3}, "kappa fit, 1 - h1/h2 = kappa alpha (Eq. 22)");
  r.kappa = parameter_estimate(r.fit, 0);
  r.kappa_e = (1.0 - restitution) / kRightAngle;
  r.z_vs_kappa_e = (r.kappa.value - r.kappa_e) / r.kappa.se;
  return r;
}

DeadZoneFrictionFit fit_dead_zone_friction(const std::vector<double>& I, const std::vector<double>& mu_zm,
                                           const std::vector<double>& mu_zm_se, double theta_min) {
  const Columns c = fit_rows(I, mu_zm, mu_zm_se, "mu_zm (Fig. 7b), points with I and mu_zm");
  DeadZoneFrictionFit r;
  r.points = c.size();
  const double mean = std::accumulate(c.y.begin(), c.y.end(), 0.0) / c.size();
  r.mean_fit = fit_least_squares([](double, const std::vector<double>& p) { return p[0]; }, c.x, c.y, c.se, {mean},
                                 "mu_zm mean (Fig. 7b)");
  r.mean = parameter_estimate(r.mean_fit, 0);
  double ss = 0.0;
  for (double v : c.y) ss += (v - mean) * (v - mean);
  r.spread = std::sqrt(ss / (c.size() - 1));
  r.tan_theta_min = std::tan(theta_min);
  r.z_vs_tan_theta_min = (r.mean.value - r.tan_theta_min) / r.mean.se;
  r.line = fit_line(c, "mu_zm line in I");
  return r;
}

InfluenceLengthCheck check_influence_length(const std::vector<double>& theta, const std::vector<double>& I,
                                            const std::vector<double>& L_over_H, const std::vector<double>& L_over_H_se,
                                            double dead_zone_angle, double theta_min) {
  InfluenceLengthCheck r;
  double ss_closure = 0.0, ss_paper = 0.0;
  std::size_t paper_points = 0;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    if (!std::isfinite(theta[i]) || !(L_over_H[i] > 0.0) || !std::isfinite(L_over_H[i])) continue;
    r.theta.push_back(theta[i]);
    r.I.push_back(I[i]);
    r.L_over_H.push_back(L_over_H[i]);
    r.L_over_H_se.push_back(std::isfinite(L_over_H_se[i]) ? L_over_H_se[i] : 0.0);
    const auto law = [&](double angle) { return theta[i] > angle ? 1.0 / std::tan(theta[i] - angle) : NAN; };
    r.closure_L_over_H.push_back(law(dead_zone_angle));
    r.paper_L_over_H.push_back(law(theta_min));
    const double dc = (r.closure_L_over_H.back() - L_over_H[i]) / L_over_H[i];
    const double dp = (r.paper_L_over_H.back() - L_over_H[i]) / L_over_H[i];
    if (std::isfinite(dc)) ss_closure += dc * dc;
    if (std::isfinite(dp)) {
      ss_paper += dp * dp;
      ++paper_points;
    }
  }
  if (!r.theta.empty()) r.rms_relative_closure = std::sqrt(ss_closure / r.theta.size());
  if (paper_points > 0) r.rms_relative_paper = std::sqrt(ss_paper / paper_points);
  if (r.theta.size() >= 2) {
    Columns c{r.theta, r.L_over_H, r.L_over_H_se};
    drop_partial_errors(c);
    const double lowest = *std::min_element(c.x.begin(), c.x.end());
    // Start below the smallest slope so that every point has tan(theta - angle) > 0. This is a check,
    // not a closure constant: when L/H does not follow the law closely enough for the fit to converge,
    // the angle stays undetermined rather than stopping the calibration.
    try {
      r.fit = fit_least_squares([](double t, const std::vector<double>& p) { return 1.0 / std::tan(t - p[0]); }, c.x,
                                c.y, c.se, {std::min(dead_zone_angle, lowest - 0.01)},
                                "dead-zone angle from L/H = 1/tan(theta - angle) (Fig. 6c)");
      r.angle_from_L = parameter_estimate(*r.fit, 0);
    } catch (const InputError&) {
      r.fit.reset();
    }
  }
  return r;
}

MomentumFluxFactorFit fit_momentum_flux_factor(const std::vector<double>& I, const std::vector<double>& beta) {
  if (I.size() < 3) throw InputError("beta fit: needs at least 3 slopes with a measured beta_in");
  MomentumFluxFactorFit r;
  r.points = I.size();
  r.fit = fit_least_squares([](double x, const std::vector<double>& a) { return momentum_flux_factor_law(x, a[0], a[1]); },
                            I, beta, std::vector<double>(I.size(), 0.0), {1.3, 0.5},
                            "beta fit, beta = 1 + (beta_0 - 1) / (1 + I / I_beta)");
  r.beta_0 = parameter_estimate(r.fit, 0);
  r.I_beta = parameter_estimate(r.fit, 1);
  if (!(r.I_beta.value > 0.0))
    throw InputError(fmt::format("beta fit: I_beta = {:.4g} is not positive; the measured beta_in does not fall with I",
                                 r.I_beta.value));
  return r;
}

ClosureCalibration calibrate_closure(const WallSweep& s, const ClosureFitSettings& settings) {
  if (!(settings.theta_max > settings.theta_min && settings.theta_min > 0.0 && settings.theta_max < kRightAngle))
    throw InputError(fmt::format("closure calibration: need 0 < theta_min < theta_max < 90 deg (got {:.4g}, {:.4g} deg)",
                                 settings.theta_min / kDeg, settings.theta_max / kDeg));
  ClosureCalibration c;
  c.settings = settings;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.steady_reached[i])
      c.rejected.push_back({s.theta[i], "no steady state reached in the DEM run"});
    else if (!(s.H[i] > 0.0) || !(s.h1[i] > 0.0))
      c.rejected.push_back({s.theta[i], "wall height H or depth h1 not positive"});
    else
      c.rows.push_back(i);
  }
  if (c.rows.empty()) throw InputError("wall sweep file '" + s.path.string() + "': no steady slope to calibrate on");
  const auto column = [&](const std::vector<double>& v) {
    std::vector<double> out;
    for (std::size_t i : c.rows) out.push_back(v[i]);
    return out;
  };
  const std::vector<double> theta = column(s.theta), alpha_sl = column(s.alpha_sl), alpha_zm = column(s.alpha_zm);
  c.free_surface = fit_free_surface_angle(theta, alpha_sl, column(s.alpha_sl_se), settings.theta_min, settings.theta_max);
  c.dead_zone = fit_dead_zone_angle(theta, alpha_zm, column(s.alpha_zm_se), settings.theta_min);
  std::vector<double> alpha;  // Eq. (19) of the measured angles: the alpha the model multiplies kappa by
  for (std::size_t k = 0; k < theta.size(); ++k) alpha.push_back(0.5 * (alpha_sl[k] + alpha_zm[k]));
  c.kappa = fit_kappa(alpha, column(s.h1), column(s.h1_se), column(s.h2), column(s.h2_se), settings.restitution);
  const std::vector<double> measured_alpha = column(s.alpha);
  if (std::count_if(measured_alpha.begin(), measured_alpha.end(), [](double a) { return std::isfinite(a); }) >= 2)
    c.kappa_measured_alpha =
        fit_kappa(measured_alpha, column(s.h1), column(s.h1_se), column(s.h2), column(s.h2_se), settings.restitution);
  c.friction = fit_dead_zone_friction(column(s.I), column(s.mu_zm), column(s.mu_zm_se), settings.theta_min);
  std::vector<double> L_over_H, L_over_H_se;
  for (std::size_t i : c.rows) {
    L_over_H.push_back(s.L[i] / s.H[i]);
    L_over_H_se.push_back(s.L_se[i] / s.H[i]);
  }
  c.influence = check_influence_length(theta, column(s.I), L_over_H, L_over_H_se, c.dead_zone.dead_zone_angle.value,
                                       settings.theta_min);

  DeadZoneClosure& k = c.closure;
  k.source = "dem";
  k.theta_min = settings.theta_min;
  k.theta_max = settings.theta_max;
  k.alpha_sl_c = c.free_surface.alpha_sl_c.value;
  k.alpha_sl_c_se = c.free_surface.alpha_sl_c.se;
  // theta_c beyond 180 deg means a dilute branch too flat to say where it would reach pi/2.
  k.theta_c_determined = c.free_surface.theta_c.determined && c.free_surface.theta_c.value <= M_PI;
  k.theta_c = k.theta_c_determined ? c.free_surface.theta_c.value : kRightAngle;
  k.theta_c_se = k.theta_c_determined ? c.free_surface.theta_c.se : 0.0;
  k.dead_zone_angle = c.dead_zone.dead_zone_angle.value;
  k.dead_zone_angle_se = c.dead_zone.dead_zone_angle.se;
  k.kappa = c.kappa.kappa.value;
  k.kappa_se = c.kappa.kappa.se;
  k.mu_zm = c.friction.mean.value;
  k.mu_zm_se = c.friction.mean.se;
  if (const auto it = s.more.find("beta_in"); it != s.more.end()) {
    const std::vector<double> beta = column(it->second);
    if (std::all_of(beta.begin(), beta.end(), [](double b) { return std::isfinite(b) && b > 0.0; }))
      c.momentum_flux = fit_momentum_flux_factor(column(s.I), beta);
  }
  if (c.momentum_flux) {
    k.beta_0 = c.momentum_flux->beta_0.value;
    k.beta_0_se = c.momentum_flux->beta_0.se;
    k.beta_I = c.momentum_flux->I_beta.value;
    k.beta_I_se = c.momentum_flux->I_beta.se;
    const std::vector<double>& C = c.momentum_flux->fit.covariance;  // scaled by chi^2/dof (no given errors)
    k.beta_cov_00 = C[0], k.beta_cov_01 = C[1], k.beta_cov_11 = C[3];
  }
  k.theta_valid_min = *std::min_element(theta.begin(), theta.end());
  k.theta_valid_max = *std::max_element(theta.begin(), theta.end());
  return c;
}

}  // namespace wallforce::calib
