#pragma once
// Synthetic DEM wall sweeps (schema wallforce.dem_wall_sweep v1) drawn from known closure constants
// with Gaussian noise, for the closure-calibration tests. The analytic model with the true closure
// gives Fn, so a calibration that recovers the constants also recovers the force.
#include <cmath>
#include <filesystem>
#include <random>

#include "tests/support/portable_normal.hpp"
#include <string>

#include "calib/dead_zone_closure.hpp"
#include "calib/wall_sweep_file.hpp"
#include "core/hdf5_file.hpp"
#include "control_volume/wall_force_model.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce::test {

constexpr double kDegree = M_PI / 180.0;

/// The constants the synthetic DEM obeys: not the paper's, so that a fit that returned the paper's
/// values (or its starting point) would fail.
inline calib::DeadZoneClosure synthetic_truth() {
  calib::DeadZoneClosure t;
  t.source = "dem";
  t.alpha_sl_c = 12.0 * kDegree;
  t.theta_c = 70.0 * kDegree;
  t.dead_zone_angle = 15.0 * kDegree;
  t.kappa = 0.25;
  t.mu_zm = 0.26;  // below tan(15 deg): the weight of the dead zone exceeds its friction, Fn > 0
  return t;
}

struct SyntheticNoise {
  double alpha_sl = 0.4 * kDegree, alpha_zm = 0.3 * kDegree;  // rad, standard deviations
  double h2_relative = 0.02, L_relative = 0.03, mu_zm = 0.01, Fn_relative = 0.02;
  bool give_errors = true;  // write the <field>_ci datasets
};

/// Slopes 16..32 deg by 1 deg; the rows of `unsteady` are marked as not steady.
inline calib::WallSweep synthetic_wall_sweep(const calib::DeadZoneClosure& truth, const SyntheticNoise& noise,
                                             unsigned seed, std::vector<std::size_t> unsteady = {}) {
  PortableNormal n01(seed);
  calib::WallSweep s;
  for (double deg = 16.0; deg <= 32.0 + 1e-9; deg += 1.0) {
    const double theta = deg * kDegree, h1 = 0.02, H = 0.02, u1 = 0.25 + 0.08 * (deg - 16.0), rho1 = 0.55 * 2450.0;
    const double alpha_sl = calib::free_surface_angle_law(theta, truth);
    const double alpha_zm = theta - truth.dead_zone_angle;
    const double alpha = 0.5 * (alpha_sl + alpha_zm);
    const double h2 = h1 / (1.0 - truth.kappa * alpha);
    const double L = H / std::tan(theta - truth.dead_zone_angle);
    ApproachFlow flow;
    flow.theta = theta;
    flow.h1 = h1;
    flow.u1 = u1;
    flow.rho1 = rho1;
    flow.wall_height = H;
    ClosureParameters p;
    apply_closure_file(truth, p);
    const double Fn = predict_wall_force(flow, p).Fn;
    const double e = noise.give_errors ? 1.0 : 0.0;
    s.theta.push_back(theta);
    s.H.push_back(H);
    s.h1.push_back(h1);
    s.h1_se.push_back(0.0);
    s.u1.push_back(u1);
    s.phi1.push_back(0.55);
    s.rho1.push_back(rho1);
    s.I.push_back(0.1 + 0.03 * (deg - 16.0));
    s.Fr.push_back(u1 / std::sqrt(9.81 * h1 * std::cos(theta)));
    s.alpha_sl.push_back(alpha_sl + noise.alpha_sl * n01());
    s.alpha_sl_se.push_back(e * noise.alpha_sl);
    s.alpha_zm.push_back(alpha_zm + noise.alpha_zm * n01());
    s.alpha_zm_se.push_back(e * noise.alpha_zm);
    s.alpha.push_back(alpha);
    s.alpha_se.push_back(0.0);
    s.h2.push_back(h2 * (1.0 + noise.h2_relative * n01()));
    s.h2_se.push_back(e * noise.h2_relative * h2);
    s.L.push_back(L * (1.0 + noise.L_relative * n01()));
    s.L_se.push_back(e * noise.L_relative * L);
    s.mu_zm.push_back(truth.mu_zm + noise.mu_zm * n01());
    s.mu_zm_se.push_back(e * noise.mu_zm);
    s.Fn.push_back(Fn * (1.0 + noise.Fn_relative * n01()));
    s.Fn_se.push_back(e * noise.Fn_relative * Fn);
    s.Ft.push_back(0.0);
    s.Ft_se.push_back(0.0);
    s.steady_reached.push_back(true);
    s.averaging_time_s.push_back(5.0);
    s.grains.push_back(20000.0);
    s.wall_seconds.push_back(100.0);
  }
  for (std::size_t i : unsteady) s.steady_reached[i] = false;
  return s;
}

/// Writes `s` in the DEM's schema; with `skip` one dataset is left out (to test the reader).
inline void write_synthetic_wall_sweep(const std::filesystem::path& path, const calib::WallSweep& s,
                                       bool with_errors = true, const std::string& skip = "") {
  Hdf5Writer file(path);
  file.set_attribute("/", "schema", "wallforce.dem_wall_sweep");
  file.set_attribute("/", "schema_version", 1.0);
  file.set_attribute("/", "git_commit", "synthetic");
  file.set_attribute("/", "created_utc", "2026-01-01T00:00:00Z");
  const auto put = [&](const std::string& name, std::vector<double> v, const std::string& unit, double scale = 1.0) {
    if (name == skip) return;
    for (double& x : v) x /= scale;
    file.write_dataset("/sweep/" + name, v, unit);
  };
  const auto ci = [&](const std::string& name, std::vector<double> se, const std::string& unit, double scale = 1.0) {
    if (!with_errors) return;
    for (double& x : se) x /= calib::standard_error_from_ci95(1.0);  // back to the 95 % half-width
    put(name + "_ci", se, unit, scale);
  };
  std::vector<double> steady;
  for (bool b : s.steady_reached) steady.push_back(b ? 1.0 : 0.0);
  put("theta_deg", s.theta, "deg", kDegree);
  put("H", s.H, "m");
  put("h1", s.h1, "m");
  put("u1", s.u1, "m/s");
  put("phi1", s.phi1, "1");
  put("rho1", s.rho1, "kg/m^3");
  put("I", s.I, "1");
  put("Fr", s.Fr, "1");
  put("Fn", s.Fn, "N/m");
  ci("Fn", s.Fn_se, "N/m");
  put("Ft", s.Ft, "N/m");
  ci("Ft", s.Ft_se, "N/m");
  put("L", s.L, "m");
  ci("L", s.L_se, "m");
  put("alpha_zm_deg", s.alpha_zm, "deg", kDegree);
  ci("alpha_zm_deg", s.alpha_zm_se, "deg", kDegree);
  put("alpha_sl_deg", s.alpha_sl, "deg", kDegree);
  ci("alpha_sl_deg", s.alpha_sl_se, "deg", kDegree);
  put("alpha_deg", s.alpha, "deg", kDegree);
  put("h2", s.h2, "m");
  ci("h2", s.h2_se, "m");
  put("mu_zm", s.mu_zm, "1");
  ci("mu_zm", s.mu_zm_se, "1");
  put("steady_reached", steady, "1");
  put("averaging_time_s", s.averaging_time_s, "s");
  put("grains", s.grains, "1");
  put("wall_seconds", s.wall_seconds, "s");
  file.write_strings("/sweep/domain", std::vector<std::string>(s.size(), "synthetic"));  // as the DEM sweep writes it
  file.commit();
}

}  // namespace wallforce::test
