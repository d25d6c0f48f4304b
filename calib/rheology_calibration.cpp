#include "calib/rheology_calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace wallforce::calib {

namespace {

// A bisection bracket of width w holds h_stop uniformly: standard deviation w / sqrt(12).
double bracket_se(const HstopPointInput& p) { return (p.bracket_high_over_d - p.bracket_low_over_d) / std::sqrt(12.0); }

}  // namespace

HstopCalibration calibrate_hstop(const std::vector<HstopPointInput>& slopes, const RheologyLaw& law) {
  HstopCalibration h;
  h.slopes = slopes;
  std::vector<double> theta, value, se;
  for (const HstopPointInput& p : slopes)
    if (p.bracketed) {
      theta.push_back(p.theta_deg * M_PI / 180.0);
      value.push_back(p.hstop_over_d);
      se.push_back(bracket_se(p));
    }
  if (theta.size() >= 4) {
    try {
      h.free_fit = fit_hstop(theta, value, se);
      // Determined only when the angles bracket the measured slopes inside (0, 90 deg) and every parameter is
      // known better than its own size: four slopes near the middle of the range do not pin down a 3-parameter
      // law that diverges at both ends.
      const std::vector<double>& q = h.free_fit->parameters;
      const double lowest = *std::min_element(theta.begin(), theta.end());
      const double highest = *std::max_element(theta.begin(), theta.end());
      bool determined = q[0] > 0.0 && q[0] < lowest && q[1] > highest && q[1] < M_PI / 2 && q[2] > 0.0;
      for (std::size_t k = 0; k < 3; ++k)
        determined = determined && std::isfinite(h.free_fit->standard_error(k)) && h.free_fit->standard_error(k) < std::abs(q[k]);
      if (!determined) h.free_fit.reset();
    } catch (const InputError&) {
      h.free_fit.reset();
    }
  }
  // With the law's angles the model is linear in B, h = B f(theta): weighted least squares in closed form,
  // B = sum(w f h) / sum(w f^2), var(B) = 1 / sum(w f^2), scaled by the reduced chi^2 when it exceeds 1.
  double swfh = 0.0, swff = 0.0;
  std::vector<std::pair<double, double>> used;  // (f, h) with weight
  for (std::size_t i = 0; i < theta.size(); ++i) {
    if (!(theta[i] > law.theta_min && theta[i] < law.theta_max) || !(se[i] > 0.0)) continue;
    const double f = (law.theta_max - theta[i]) / (theta[i] - law.theta_min), w = 1.0 / (se[i] * se[i]);
    swfh += w * f * value[i];
    swff += w * f * f;
    used.emplace_back(f, value[i]);
  }
  h.B_points = used.size();
  if (swff > 0.0) {
    h.B = swfh / swff;
    double chi2 = 0.0;
    std::size_t k = 0;
    for (std::size_t i = 0; i < theta.size(); ++i) {
      if (!(theta[i] > law.theta_min && theta[i] < law.theta_max) || !(se[i] > 0.0)) continue;
      const double r = (value[i] - h.B * used[k++].first) / se[i];
      chi2 += r * r;
    }
    const double reduced = used.size() > 1 ? chi2 / static_cast<double>(used.size() - 1) : 1.0;
    h.B_se = std::sqrt(std::max(1.0, reduced) / swff);
  }
  return h;
}

RheologyCalibration calibrate_rheology(const std::vector<ChutePointInput>& runs,
                                       const std::vector<HstopPointInput>& hstop) {
  RheologyCalibration c;
  for (const HstopPointInput& p : hstop) c.total_wall_seconds += p.wall_seconds;
  for (const ChutePointInput& r : runs) {
    c.total_wall_seconds += r.wall_seconds;
    std::string reason;
    if (r.arrested)
      reason = "the flow stopped (below h_stop)";
    else if (r.nonuniform && !(std::isfinite(r.mu_star) && r.mu_star > 0.0))
      reason = "Eq. 5 gave no positive finite mu*";
    else if (!r.steady_reached && !r.nonuniform)
      reason = "no steady state within chute.max_transient_s (accelerating or slow to settle)";
    else if (!(std::isfinite(r.I) && r.I > 0.0 && std::isfinite(r.phi) && r.phi > 0.0))
      reason = "no finite inertial number or volume fraction";
    if (!reason.empty()) {
      c.rejected.push_back({r.theta_deg, r.depth_over_d, reason});
      continue;
    }
    c.points.I.push_back(r.I);
    c.points.I_se.push_back(r.I_se);
    c.points.mu.push_back(r.nonuniform ? r.mu_star : std::tan(r.theta_deg * M_PI / 180.0));
    c.points.mu_se.push_back(r.nonuniform ? r.mu_star_se : 0.0);
    c.kind.push_back(r.nonuniform ? "eq5" : "uniform");
    c.points.phi.push_back(r.phi);
    c.points.phi_se.push_back(r.phi_se);
    c.theta_deg.push_back(r.theta_deg);
    c.depth_over_d.push_back(r.depth_over_d);
    c.basal_friction.push_back(r.basal_friction);
    c.basal_friction_se.push_back(r.basal_friction_se);
  }
  const std::size_t n = c.points.I.size();
  if (n < 3)
    throw InputError(fmt::format("calibration: {} steady points remain ({} runs rejected); Eqs. 2 and 6 need at least 3 - "
                                 "add slopes between theta_min and theta_max or lengthen chute.max_transient_s",
                                 n, c.rejected.size()));
  // In steady uniform flow mu* = tan(theta) is set by the slope, so runs repeating a slope add no lever
  // arm to Eqs. 2 and 6: three runs at one slope gave a fit with a covariance of 1e27, written as a success.
  std::vector<double> slopes = c.theta_deg;
  std::sort(slopes.begin(), slopes.end());
  const auto distinct = static_cast<std::size_t>(std::unique(slopes.begin(), slopes.end()) - slopes.begin());
  if (distinct < 3)
    throw InputError(fmt::format("calibration: the {} steady points come from {} distinct slope(s); Eqs. 2 and 6 need "
                                 "at least 3 distinct slopes in calibrate.slopes_deg (between theta_min and theta_max)",
                                 n, distinct));
  c.I_min = *std::min_element(c.points.I.begin(), c.points.I.end());
  c.I_max = *std::max_element(c.points.I.begin(), c.points.I.end());
  // In steady uniform flow mu* = tan(theta) is exact (set by the slope, Sec. II B 1) and the measured
  // scatter is in I. Each fit therefore uses the effective-variance method (Orear, Am. J. Phys. 50, 912
  // (1982)): the error of I is carried to the fitted quantity through the law's slope, taken from a
  // first fit, and the fit is repeated; phi, and the mu* of Eq. 5 points, add their own errors in quadrature.
  const auto effective = [&](auto&& slope, const std::vector<double>& own) {
    std::vector<double> sigma;
    for (std::size_t i = 0; i < n; ++i) sigma.push_back(std::hypot(slope(c.points.I[i]) * c.points.I_se[i], own[i]));
    return sigma;
  };
  const std::vector<double> own_mu_se = c.points.mu_se;  // zero for uniform points
  RheologyPoints work = c.points;
  c.eq2 = fit_friction_linear_eq2(work);
  work.mu_se = effective([&](double) { return c.eq2.parameters[1]; }, own_mu_se);
  c.eq2 = fit_friction_linear_eq2(work);
  c.eq6 = fit_volume_fraction_eq6(work);
  work.phi_se = effective([&](double) { return c.eq6.parameters[1] - c.eq6.parameters[0]; }, c.points.phi_se);
  c.eq6 = fit_volume_fraction_eq6(work);
  if (n >= 4) {
    try {
      work.mu_se = own_mu_se;
      c.eq3 = fit_friction_saturating_eq3(work);
      const auto slope3 = [&](double I) {
        const std::vector<double>& p = c.eq3.parameters;
        return (p[1] - p[0]) * p[2] / ((p[2] + I) * (p[2] + I));
      };
      work.mu_se = effective(slope3, own_mu_se);
      c.eq3 = fit_friction_saturating_eq3(work);
      // Eq. 3 counts as determined only when the points pin down its saturation: I0 and the friction
      // rise mu_max - mu_min each known better than their own size (else the data are in Eq. 2's range).
      const std::vector<double>& q = c.eq3.parameters;
      c.eq3_fitted = q[2] > 0.0 && q[1] > q[0] && c.eq3.standard_error(2) < q[2] &&
                     c.eq3.standard_error(1) < q[1] - q[0];
    } catch (const InputError&) {
      c.eq3_fitted = false;
    }
  }
  const double reduced2 = c.eq2.chi2 / c.eq2.dof;
  const double reduced3 = c.eq3_fitted ? c.eq3.chi2 / c.eq3.dof : INFINITY;
  c.best_friction_law = reduced3 < reduced2 ? "eq3" : "eq2";
  if (!hstop.empty()) {
    RheologyLaw angles;
    const Rheology r = rheology_from_calibration(c);
    angles.theta_min = r.law().theta_min;
    angles.theta_max = r.law().theta_max;
    c.hstop = calibrate_hstop(hstop, angles);
  }
  c.verdict = fmt::format("over I in [{:.3g}, {:.3g}] ({} points): Eq. 2 reduced chi2 = {:.3g}{}; best: {}", c.I_min,
                          c.I_max, n, reduced2,
                          c.eq3_fitted ? fmt::format(", Eq. 3 reduced chi2 = {:.3g}", reduced3) : ", Eq. 3 not determined",
                          c.best_friction_law == "eq3" ? "Eq. 3" : "Eq. 2");
  return c;
}

Rheology rheology_from_calibration(const RheologyCalibration& c) {
  RheologyLaw law;
  law.b = c.eq2.parameters[1];
  if (c.eq3_fitted) {
    law.theta_min = std::atan(c.eq3.parameters[0]);
    law.theta_max = std::atan(c.eq3.parameters[1]);
    law.I0 = c.eq3.parameters[2];
  } else {
    law.theta_max = std::atan(c.eq2.parameters[0] + c.eq2.parameters[1] * c.I_max);
  }
  // theta_min is mu_min of the law the table follows, so the table, the closure (alpha_zm = theta -
  // theta_min) and the fit covariance read back with it all describe the same law.
  if (c.best_friction_law == "eq2" || !c.eq3_fitted) law.theta_min = std::atan(c.eq2.parameters[0]);
  law.phi_max = c.eq6.parameters[0];
  law.phi_min = c.eq6.parameters[1];
  law.friction = c.best_friction_law == "eq3" ? FrictionLaw::saturating_eq3 : FrictionLaw::linear_eq2;
  if (c.hstop.B > 0.0) law.B = c.hstop.B;
  // Dense table of the best law from I = 0 (the static limit) to the largest calibrated I.
  std::vector<double> I, mu, phi;
  const int samples = 201;
  for (int k = 0; k < samples; ++k) {
    const double i = c.I_max * k / (samples - 1);
    I.push_back(i);
    mu.push_back(friction_mu(i, law));
    phi.push_back(volume_fraction_phi(i, law));
  }
  return Rheology::from_table(law, I, mu, phi);
}

}  // namespace wallforce::calib
