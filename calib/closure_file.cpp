#include "calib/closure_file.hpp"

#include <fmt/format.h>

#include <cmath>

#include "calib/fit_file.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::calib {
namespace {

constexpr double kDeg = M_PI / 180.0;

class ClosureAttributes {
 public:
  explicit ClosureAttributes(const Hdf5Reader& file) : file_(file) {}
  double get(const std::string& name, double lo, double hi, bool open_lo = false) const {
    const std::optional<double> v = file_.read_double_attribute("/closure", name);
    if (!v) fail(name, "is missing");
    if (!std::isfinite(*v) || (open_lo ? !(*v > lo) : !(*v >= lo)) || !(*v <= hi))
      fail(name, fmt::format("= {:.17g} is outside {}{:.6g}, {:.6g}]", *v, open_lo ? "(" : "[", lo, hi));
    return *v;
  }
  [[noreturn]] void fail(const std::string& name, const std::string& what) const {
    throw InputError("closure file '" + file_.path().string() + "': attribute /closure/" + name + " " + what);
  }

 private:
  const Hdf5Reader& file_;
};

/// The numeric attributes of /closure, each with the range the reader accepts.
struct ConstantSpec {
  const char* name;
  double DeadZoneClosure::*member;
  double lo, hi;
  bool open_lo;
};

constexpr double kRight = M_PI / 2.0, kHugeError = 1e6;
const ConstantSpec kConstants[] = {
    {"theta_min_rad", &DeadZoneClosure::theta_min, 0.0, kRight, true},
    {"theta_max_rad", &DeadZoneClosure::theta_max, 0.0, kRight, true},
    {"alpha_sl_c_rad", &DeadZoneClosure::alpha_sl_c, 0.0, kRight, true},
    {"theta_c_rad", &DeadZoneClosure::theta_c, 0.0, M_PI, true},
    {"dead_zone_angle_rad", &DeadZoneClosure::dead_zone_angle, 0.0, kRight, true},
    {"kappa", &DeadZoneClosure::kappa, 0.0, 1.0, false},
    {"mu_zm", &DeadZoneClosure::mu_zm, 0.0, 5.0, false},
    {"theta_valid_min_rad", &DeadZoneClosure::theta_valid_min, 0.0, kRight, false},
    {"theta_valid_max_rad", &DeadZoneClosure::theta_valid_max, 0.0, kRight, false},
    {"alpha_sl_c_se_rad", &DeadZoneClosure::alpha_sl_c_se, 0.0, kHugeError, false},
    {"theta_c_se_rad", &DeadZoneClosure::theta_c_se, 0.0, kHugeError, false},
    {"dead_zone_angle_se_rad", &DeadZoneClosure::dead_zone_angle_se, 0.0, kHugeError, false},
    {"kappa_se", &DeadZoneClosure::kappa_se, 0.0, kHugeError, false},
    {"mu_zm_se", &DeadZoneClosure::mu_zm_se, 0.0, kHugeError, false},
};

// The influence-zone law, present only in a file calibrated with a measured budget (absent: the reader
// leaves influence_zone_determined false).
const ConstantSpec kInfluenceConstants[] = {
    {"influence_factor", &DeadZoneClosure::influence_factor, -100.0, 100.0, false},
    {"influence_factor_se", &DeadZoneClosure::influence_factor_se, 0.0, kHugeError, false},
    {"influence_factor_dilute", &DeadZoneClosure::influence_factor_dilute, -100.0, 100.0, false},
    {"influence_factor_dilute_se", &DeadZoneClosure::influence_factor_dilute_se, 0.0, kHugeError, false},
    {"influence_length_factor", &DeadZoneClosure::influence_length_factor, 0.0, 100.0, false},
    {"influence_length_factor_se", &DeadZoneClosure::influence_length_factor_se, 0.0, kHugeError, false},
    {"beta_0", &DeadZoneClosure::beta_0, 1.0, 2.0, false},
    {"beta_0_se", &DeadZoneClosure::beta_0_se, 0.0, kHugeError, false},
    {"beta_I", &DeadZoneClosure::beta_I, 0.0, 1e3, false},
    {"beta_I_se", &DeadZoneClosure::beta_I_se, 0.0, kHugeError, false},
    {"influence_cov_00", &DeadZoneClosure::influence_cov_00, 0.0, kHugeError, false},
    {"influence_cov_01", &DeadZoneClosure::influence_cov_01, -kHugeError, kHugeError, false},
    {"influence_cov_11", &DeadZoneClosure::influence_cov_11, 0.0, kHugeError, false},
    {"beta_cov_00", &DeadZoneClosure::beta_cov_00, 0.0, kHugeError, false},
    {"beta_cov_01", &DeadZoneClosure::beta_cov_01, -kHugeError, kHugeError, false},
    {"beta_cov_11", &DeadZoneClosure::beta_cov_11, 0.0, kHugeError, false},
};

void write_constants(Hdf5Writer& file, const DeadZoneClosure& c) {
  file.set_attribute("/", "schema", "wallforce.closure");
  file.set_attribute("/", "schema_version", 1.0);
  const std::string g = "/closure";
  file.set_attribute(g, "source", c.source);
  for (const ConstantSpec& k : kConstants) file.set_attribute(g, k.name, c.*k.member);
  file.set_attribute(g, "theta_c_determined", static_cast<long long>(c.theta_c_determined));
  if (c.influence_zone_determined)
    for (const ConstantSpec& k : kInfluenceConstants) file.set_attribute(g, k.name, c.*k.member);
  file.set_attribute(g, "summary",
                     fmt::format("theta_min = {:.4f} deg, theta_max = {:.4f} deg, alpha_sl_c = {:.4f} deg, theta_c = "
                                 "{:.4f} deg, theta - alpha_zm = {:.4f} deg, kappa = {:.5f}, mu_zm = {:.5f}, valid for "
                                 "theta in [{:.4f}, {:.4f}] deg",
                                 c.theta_min / kDeg, c.theta_max / kDeg, c.alpha_sl_c / kDeg, c.theta_c / kDeg,
                                 c.dead_zone_angle / kDeg, c.kappa, c.mu_zm, c.theta_valid_min / kDeg,
                                 c.theta_valid_max / kDeg));
}

std::vector<double> in_degrees(std::vector<double> v) {
  for (double& x : v) x /= kDeg;
  return v;
}

void set_estimate(Hdf5Writer& file, const std::string& name, const Estimate& e, double scale = 1.0) {
  file.set_attribute("/checks", name, e.determined ? e.value / scale : NAN);
  file.set_attribute("/checks", name + "_se", e.determined ? e.se / scale : NAN);
}

}  // namespace

DeadZoneClosure read_closure_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError("closure file '" + path.string() + "' does not exist");
  const Hdf5Reader file(path);
  file.require_schema("wallforce.closure", 1.0, "wallforce closure file");
  if (!file.exists("/closure")) throw InputError("closure file '" + path.string() + "': group /closure is missing");
  const ClosureAttributes a(file);
  // Files calibrated before 24 Dec 2026 carry Pi = Pi_0 + Pi_1 I, which this reader would misread as Pi_0 in
  // both regimes.
  if (file.read_double_attribute("/closure", "influence_factor_per_I").has_value())
    a.fail("influence_factor_per_I", "is the former law Pi = Pi_0 + Pi_1 I; regenerate the file with "
                                     "`wallforce calibrate-closure`, whose law is one Pi per regime");
  DeadZoneClosure c;
  c.source = file.read_string_attribute("/closure", "source").value_or("");
  if (c.source.empty()) a.fail("source", "is missing");
  for (const ConstantSpec& k : kConstants) c.*k.member = a.get(k.name, k.lo, k.hi, k.open_lo);
  if (!(c.theta_max > c.theta_min)) a.fail("theta_max_rad", "must exceed /closure/theta_min_rad");
  if (!(c.theta_c > c.theta_max)) a.fail("theta_c_rad", "must exceed /closure/theta_max_rad");
  if (!(c.theta_valid_max >= c.theta_valid_min)) a.fail("theta_valid_max_rad", "must not be below theta_valid_min_rad");
  c.theta_c_determined = a.get("theta_c_determined", 0.0, 1.0) != 0.0;
  c.influence_zone_determined = file.read_double_attribute("/closure", "influence_factor").has_value();
  if (c.influence_zone_determined)
    for (const ConstantSpec& k : kInfluenceConstants) c.*k.member = a.get(k.name, k.lo, k.hi, k.open_lo);
  return c;
}

void write_closure_file(const std::filesystem::path& path, const DeadZoneClosure& closure, const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  write_constants(file, closure);
  file.commit();
}

void write_calibrated_closure_file(const std::filesystem::path& path, const ClosureCalibration& c, const WallSweep& s,
                                  const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  write_constants(file, c.closure);
  file.set_attribute("/input", "wall_sweep_file", s.path.string());
  file.set_attribute("/input", "wall_sweep_git_commit", s.git_commit);
  file.set_attribute("/input", "wall_sweep_created_utc", s.created_utc);
  file.set_attribute("/input", "domain", s.domain);
  file.set_attribute("/input", "theta_bounds_source", c.settings.theta_bounds_source);
  file.set_attribute("/input", "restitution", c.settings.restitution);

  const auto column = [&](const std::vector<double>& v) {
    std::vector<double> out;
    for (std::size_t i : c.rows) out.push_back(v[i]);
    return out;
  };
  std::vector<double> L_over_H, h2_over_h1;
  for (std::size_t i : c.rows) {
    L_over_H.push_back(s.L[i] / s.H[i]);
    h2_over_h1.push_back(s.h2[i] / s.h1[i]);
  }
  file.write_dataset("/points/theta_deg", in_degrees(column(s.theta)), "deg", "slope of each steady DEM wall run");
  file.write_dataset("/points/I", column(s.I), "1", "inertial number of the incoming flow");
  file.write_dataset("/points/alpha_sl_deg", in_degrees(column(s.alpha_sl)), "deg", "free-surface angle");
  file.write_dataset("/points/alpha_zm_deg", in_degrees(column(s.alpha_zm)), "deg", "dead-zone angle");
  file.write_dataset("/points/L_over_H", L_over_H, "1", "influence length over wall height");
  file.write_dataset("/points/h2_over_h1", h2_over_h1, "1", "depth ratio delta_h");
  file.write_dataset("/points/mu_zm", column(s.mu_zm), "1", "basal stress ratio in the dead zone");
  std::vector<double> rejected_theta;
  std::vector<std::string> rejected_reason;
  for (const RejectedSlope& r : c.rejected) {
    rejected_theta.push_back(r.theta / kDeg);
    rejected_reason.push_back(r.reason);
  }
  file.write_dataset("/rejected/theta_deg", rejected_theta, "deg", "slopes not used");
  file.write_strings("/rejected/reason", rejected_reason);

  const FreeSurfaceFit& f = c.free_surface;
  write_fit_group(file, "/fits/alpha_sl", f.closure, f.closure.parameters.size() == 2 ? "alpha_sl_c, a2" : "alpha_sl_c",
                  f.closure.parameters.size() == 2 ? "rad, 1" : "rad");
  if (f.dense_line) write_fit_group(file, "/fits/alpha_sl_dense_line", *f.dense_line, "b1, a1 (alpha_sl = b1 + a1 theta)", "rad, 1");
  if (f.dilute_line) write_fit_group(file, "/fits/alpha_sl_dilute_line", *f.dilute_line, "b2, a2 (alpha_sl = b2 + a2 theta)", "rad, 1");
  write_fit_group(file, "/fits/alpha_zm", c.dead_zone.constant, "dead-zone angle (alpha_zm = theta - angle)", "rad");
  if (c.dead_zone.line) write_fit_group(file, "/fits/alpha_zm_line", *c.dead_zone.line, "c0, c1 (alpha_zm = c0 + c1 theta)", "rad, 1");
  write_fit_group(file, "/fits/kappa", c.kappa.fit, "kappa (1 - h1/h2 = kappa alpha)");
  if (c.kappa_measured_alpha)
    write_fit_group(file, "/fits/kappa_measured_alpha", c.kappa_measured_alpha->fit,
                    "kappa (1 - h1/h2 = kappa alpha, alpha as the DEM measured it)");
  write_fit_group(file, "/fits/mu_zm_mean", c.friction.mean_fit, "mean mu_zm");
  if (c.momentum_flux) write_fit_group(file, "/fits/beta", c.momentum_flux->fit, "beta_0, I_beta (beta = 1 + (beta_0 - 1)/(1 + I/I_beta))");
  if (c.influence_fit) {
    write_fit_group(file, "/fits/influence_factor", *c.influence_fit,
                    "Pi_dense, Pi_dilute (Pi at theta <= theta_max, above it)");
    file.write_dataset("/points/influence_factor", c.influence_factor_measured, "1",
                       "influence zone's weight less friction over Eq. 16's of V0, as the DEM budget measured it");
    file.write_dataset("/points/influence_length_factor", c.influence_length_measured, "1",
                       "the budget's S1 upstream of the wall over the closure's L (Eq. 11), as the DEM measured it");
  }
  if (c.friction.line) write_fit_group(file, "/fits/mu_zm_line", *c.friction.line, "m0, m1 (mu_zm = m0 + m1 I)");
  if (c.influence.fit) write_fit_group(file, "/fits/dead_zone_angle_from_L", *c.influence.fit, "angle (L/H = 1/tan(theta - angle))", "rad");

  file.set_attribute("/checks", "theta_min_deg", c.settings.theta_min / kDeg);
  file.set_attribute("/checks", "theta_max_deg", c.settings.theta_max / kDeg);
  file.set_attribute("/checks", "dense_points", static_cast<long long>(f.dense_points));
  file.set_attribute("/checks", "dilute_points", static_cast<long long>(f.dilute_points));
  set_estimate(file, "alpha_sl_c_deg", f.alpha_sl_c, kDeg);
  set_estimate(file, "theta_c_deg", f.theta_c, kDeg);
  set_estimate(file, "dense_line_zero_deg", f.dense_zero, kDeg);
  set_estimate(file, "dense_line_alpha_sl_c_deg", f.dense_at_theta_max, kDeg);
  set_estimate(file, "dilute_line_alpha_sl_c_deg", f.dilute_at_theta_max, kDeg);
  set_estimate(file, "dilute_line_theta_c_deg", f.dilute_theta_c, kDeg);
  set_estimate(file, "dead_zone_angle_deg", c.dead_zone.dead_zone_angle, kDeg);
  file.set_attribute("/checks", "dead_zone_angle_z_vs_theta_min", c.dead_zone.z_vs_theta_min);
  set_estimate(file, "alpha_zm_line_slope", c.dead_zone.line_slope);
  set_estimate(file, "kappa", c.kappa.kappa);
  file.set_attribute("/checks", "kappa_e", c.kappa.kappa_e);
  file.set_attribute("/checks", "kappa_z_vs_kappa_e", c.kappa.z_vs_kappa_e);
  if (c.kappa_measured_alpha) set_estimate(file, "kappa_measured_alpha", c.kappa_measured_alpha->kappa);
  set_estimate(file, "mu_zm_mean", c.friction.mean);
  file.set_attribute("/checks", "mu_zm_spread", c.friction.spread);
  file.set_attribute("/checks", "tan_theta_min", c.friction.tan_theta_min);
  file.set_attribute("/checks", "mu_zm_z_vs_tan_theta_min", c.friction.z_vs_tan_theta_min);
  set_estimate(file, "dead_zone_angle_from_L_deg", c.influence.angle_from_L, kDeg);
  file.set_attribute("/checks", "L_over_H_rms_relative_closure", c.influence.rms_relative_closure);
  file.set_attribute("/checks", "L_over_H_rms_relative_paper", c.influence.rms_relative_paper);
  file.commit();
}

}  // namespace wallforce::calib
