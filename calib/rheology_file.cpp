#include "calib/rheology_file.hpp"

#include <algorithm>
#include <cmath>

#include "calib/fit_file.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::calib {
namespace {

constexpr double kDeg = M_PI / 180.0;

double required_attribute(const Hdf5Reader& file, const std::string& name, double lo, double hi) {
  const std::optional<double> v = file.read_double_attribute("/law", name);
  if (!v) throw InputError("rheology file '" + file.path().string() + "': attribute /law/" + name + " is missing");
  if (!std::isfinite(*v) || *v < lo || *v > hi)
    throw InputError("rheology file '" + file.path().string() + "': /law/" + name + " = " + std::to_string(*v) +
                     " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return *v;
}

}  // namespace

Rheology read_rheology_file(const std::filesystem::path& path) {
  const Hdf5Reader file(path);
  file.require_schema("wallforce.rheology", 1.0, "wallforce rheology file");
  RheologyLaw law;
  law.theta_min = required_attribute(file, "theta_min_deg", 0.0, 89.0) * kDeg;
  law.theta_max = required_attribute(file, "theta_max_deg", 0.0, 89.0) * kDeg;
  if (!(law.theta_max > law.theta_min))
    throw InputError("rheology file '" + path.string() + "': /law/theta_max_deg must exceed theta_min_deg");
  law.b = required_attribute(file, "b", 0.0, 100.0);
  law.I0 = required_attribute(file, "I0", 1e-9, 100.0);
  law.phi_max = required_attribute(file, "phi_max", 0.0, 1.0);
  law.phi_min = required_attribute(file, "phi_min", 0.0, 1.0);
  law.B = required_attribute(file, "B", 0.0, 1e6);
  const auto friction = file.read_string_attribute("/law", "friction_law");
  if (!friction || (*friction != "eq2" && *friction != "eq3"))
    throw InputError("rheology file '" + path.string() + "': /law/friction_law must be 'eq2' or 'eq3'");
  law.friction = *friction == "eq2" ? FrictionLaw::linear_eq2 : FrictionLaw::saturating_eq3;
  if (!file.exists("/table")) return Rheology::from_law(law);

  std::vector<double> I = file.read_dataset("/table/I");
  std::vector<double> mu = file.read_dataset("/table/mu");
  std::vector<double> phi = file.read_dataset("/table/phi");
  if (I.size() != mu.size() || I.size() != phi.size())
    throw InputError("rheology file '" + path.string() + "': /table/I, /table/mu and /table/phi differ in length");
  for (std::size_t i = 0; i < I.size(); ++i)
    if (!std::isfinite(I[i]) || !std::isfinite(mu[i]) || !std::isfinite(phi[i]))
      throw InputError("rheology file '" + path.string() + "': /table holds a non-finite value at row " +
                       std::to_string(i));
  try {
    return Rheology::from_table(law, std::move(I), std::move(mu), std::move(phi));
  } catch (const InputError& e) {
    throw InputError("rheology file '" + path.string() + "': " + e.what());
  }
}

std::optional<RheologyUncertainty> read_rheology_uncertainty(const std::filesystem::path& path) {
  const Hdf5Reader file(path);
  const auto friction = file.read_string_attribute("/law", "friction_law");
  const std::string law_group = "/fits/" + friction.value_or("eq3");
  if (!file.exists(law_group) || !file.exists("/fits/eq6")) return std::nullopt;
  struct Block {
    std::string group;
    std::vector<std::string> names;
  };
  const Block blocks[] = {{law_group, *friction == "eq2" ? std::vector<std::string>{"mu_min", "b"}
                                                         : std::vector<std::string>{"mu_min", "mu_max", "I0"}},
                          {"/fits/eq6", {"phi_max", "phi_min"}}};
  RheologyUncertainty u;
  const std::size_t n = blocks[0].names.size() + blocks[1].names.size();
  u.values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  u.covariance = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  Eigen::Index offset = 0;
  for (const Block& b : blocks) {
    const std::vector<double> p = file.read_dataset(b.group + "/parameters");
    const std::vector<double> c = file.read_dataset(b.group + "/covariance");
    const auto k = static_cast<Eigen::Index>(b.names.size());
    if (p.size() != b.names.size() || c.size() != b.names.size() * b.names.size())
      throw InputError("rheology file '" + path.string() + "': " + b.group + " holds " + std::to_string(p.size()) +
                       " parameters, expected " + std::to_string(b.names.size()));
    const double birge = file.read_double_attribute(b.group, "birge_ratio").value_or(1.0);
    for (Eigen::Index i = 0; i < k; ++i) {
      u.values[offset + i] = p[static_cast<std::size_t>(i)];
      for (Eigen::Index j = 0; j < k; ++j)
        u.covariance(offset + i, offset + j) = c[static_cast<std::size_t>(i * k + j)] * birge * birge;
    }
    u.names.insert(u.names.end(), b.names.begin(), b.names.end());
    offset += k;
  }
  return u;
}

namespace {

void write_law_and_table(Hdf5Writer& file, const Rheology& rheology) {
  file.set_attribute("/", "schema", "wallforce.rheology");
  file.set_attribute("/", "schema_version", 1.0);
  const RheologyLaw& law = rheology.law();
  file.set_attribute("/law", "theta_min_deg", law.theta_min / kDeg);
  file.set_attribute("/law", "theta_max_deg", law.theta_max / kDeg);
  file.set_attribute("/law", "b", law.b);
  file.set_attribute("/law", "I0", law.I0);
  file.set_attribute("/law", "phi_max", law.phi_max);
  file.set_attribute("/law", "phi_min", law.phi_min);
  file.set_attribute("/law", "B", law.B);
  file.set_attribute("/law", "friction_law", law.friction == FrictionLaw::linear_eq2 ? "eq2" : "eq3");
  if (const Interpolation1D* mu = rheology.mu_table()) {
    file.write_dataset("/table/I", mu->x(), "1", "inertial number (Eq. 1)");
    file.write_dataset("/table/mu", mu->y(), "1", "effective friction mu*");
    file.write_dataset("/table/phi", rheology.phi_table()->y(), "1", "volume fraction, 3D-equivalent");
  }
}

}  // namespace

void write_hstop_group(Hdf5Writer& file, const HstopCalibration& h) {
  std::vector<double> theta, value, low, high, bracketed, seconds;
  for (const HstopPointInput& p : h.slopes) {
    theta.push_back(p.theta_deg);
    value.push_back(p.hstop_over_d);
    low.push_back(p.bracket_low_over_d);
    high.push_back(p.bracket_high_over_d);
    bracketed.push_back(p.bracketed ? 1.0 : 0.0);
    seconds.push_back(p.wall_seconds);
  }
  file.write_dataset("/hstop/theta_deg", theta, "deg", "slopes of the h_stop measurement");
  file.write_dataset("/hstop/hstop_over_d", value, "1", "midpoint of the final bisection bracket");
  file.write_dataset("/hstop/bracket_low_over_d", low, "1", "deepest layer that stopped");
  file.write_dataset("/hstop/bracket_high_over_d", high, "1", "shallowest layer that flowed");
  file.write_dataset("/hstop/bracketed", bracketed, "1", "1 when the bracket holds h_stop");
  file.write_dataset("/hstop/wall_seconds", seconds, "s", "run time per slope");
  file.set_attribute("/hstop", "B_with_law_angles", h.B);
  file.set_attribute("/hstop", "B_with_law_angles_se", h.B_se);
  file.set_attribute("/hstop", "B_points", static_cast<long long>(h.B_points));
  if (h.free_fit) write_fit_group(file, "/fits/hstop", *h.free_fit, "theta_min (rad), theta_max (rad), B");
}

void write_rheology_file(const std::filesystem::path& path, const Rheology& rheology, const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  write_law_and_table(file, rheology);
  file.commit();
}

void write_calibrated_rheology_file(const std::filesystem::path& path, const RheologyCalibration& c,
                                    const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  write_law_and_table(file, rheology_from_calibration(c));
  const RheologyPoints& p = c.points;
  file.write_dataset("/points/theta_deg", c.theta_deg, "deg", "slope of each steady uniform flow");
  file.write_dataset("/points/depth_over_d", c.depth_over_d, "1", "target depth of the run");
  file.write_dataset("/points/I", p.I, "1", "inertial number (Eq. 1), block-averaged");
  file.write_dataset("/points/I_se", p.I_se, "1", "standard error of I");
  file.write_dataset("/points/mu", p.mu, "1", "mu*: tan(theta) (steady uniform flow) or Eq. 5 (kind eq5)");
  file.write_dataset("/points/mu_se", p.mu_se, "1", "standard error of mu* (0: exact, uniform flow)");
  file.write_strings("/points/kind", c.kind);
  file.write_dataset("/points/basal_friction", c.basal_friction, "1", "measured tau_b / sigma_b (cross-check of mu*)");
  file.write_dataset("/points/basal_friction_se", c.basal_friction_se, "1", "its standard error");
  file.write_dataset("/points/phi", p.phi, "1", "bulk volume fraction, 3D-equivalent");
  file.write_dataset("/points/phi_se", p.phi_se, "1", "standard error of phi");
  std::vector<double> rejected_theta, rejected_depth;
  std::vector<std::string> rejected_reason;
  for (const RejectedRun& r : c.rejected) {
    rejected_theta.push_back(r.theta_deg);
    rejected_depth.push_back(r.depth_over_d);
    rejected_reason.push_back(r.reason);
  }
  file.write_dataset("/rejected/theta_deg", rejected_theta, "deg", "runs not used");
  file.write_dataset("/rejected/depth_over_d", rejected_depth, "1", "their target depths");
  file.write_strings("/rejected/reason", rejected_reason);
  write_fit_group(file, "/fits/eq2", c.eq2, "mu_min, b");
  if (c.eq3_fitted) write_fit_group(file, "/fits/eq3", c.eq3, "mu_min, mu_max, I0");
  write_fit_group(file, "/fits/eq6", c.eq6, "phi_max, phi_min");
  if (!c.hstop.slopes.empty()) write_hstop_group(file, c.hstop);
  file.set_attribute("/range", "I_min", c.I_min);
  file.set_attribute("/range", "I_max", c.I_max);
  file.set_attribute("/calibration", "best_friction_law", c.best_friction_law);
  file.set_attribute("/calibration", "verdict", c.verdict);
  file.set_attribute("/calibration", "total_run_wall_seconds", c.total_wall_seconds);
  file.commit();
}

}  // namespace wallforce::calib
