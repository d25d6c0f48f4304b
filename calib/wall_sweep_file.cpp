#include "calib/wall_sweep_file.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::calib {
namespace {

constexpr double kDeg = M_PI / 180.0;

class SweepColumns {
 public:
  explicit SweepColumns(const Hdf5Reader& file) : file_(file) {}

  std::vector<double> required(const std::string& name, double scale = 1.0) {
    const std::string path = "/sweep/" + name;
    if (!file_.exists(path)) fail(path, "is missing");
    return checked(path, scale);
  }
  /// The standard errors of `name` from its optional `<name>_ci` dataset (zeros without one).
  std::vector<double> standard_errors(const std::string& name, double scale = 1.0) {
    const std::string path = "/sweep/" + name + "_ci";
    if (!file_.exists(path)) return std::vector<double>(rows_, 0.0);
    std::vector<double> v = checked(path, scale);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (std::isfinite(v[i]) && v[i] < 0.0) fail(path, "holds a negative half-width at row " + std::to_string(i));
      v[i] = std::isfinite(v[i]) ? standard_error_from_ci95(v[i]) : 0.0;
    }
    return v;
  }
  std::vector<double> optional(const std::string& name, double scale = 1.0) {
    if (!file_.exists("/sweep/" + name)) return std::vector<double>(rows_, NAN);
    return checked("/sweep/" + name, scale);
  }
  [[noreturn]] void fail(const std::string& object, const std::string& what) const {
    throw InputError("wall sweep file '" + file_.path().string() + "': " + object + " " + what);
  }

 private:
  std::vector<double> checked(const std::string& path, double scale) {
    const std::vector<std::size_t> shape = file_.dataset_shape(path);
    if (shape.size() != 1) fail(path, "must be one-dimensional (one value per slope)");
    std::vector<double> v = file_.read_dataset(path);
    if (rows_ == 0 && !v.empty()) rows_ = v.size();
    if (v.size() != rows_)
      fail(path, "has " + std::to_string(v.size()) + " values, /sweep/theta_deg has " + std::to_string(rows_));
    for (double& x : v) x *= scale;
    return v;
  }
  const Hdf5Reader& file_;
  std::size_t rows_ = 0;
};

}  // namespace

WallSweep read_wall_sweep_file(const std::filesystem::path& path, const std::vector<std::string>& more) {
  if (!std::filesystem::exists(path)) throw InputError("wall sweep file '" + path.string() + "' does not exist");
  const Hdf5Reader file(path);
  file.require_schema("wallforce.dem_wall_sweep", 1.0, "DEM wall sweep file");
  WallSweep s;
  s.path = path;
  // The flow domain: an attribute of /sweep, or a string dataset with one entry per slope (its
  // distinct values, in order of appearance).
  if (file.exists("/sweep/domain")) {
    std::vector<std::string> seen;
    for (const std::string& d : file.read_strings("/sweep/domain"))
      if (std::find(seen.begin(), seen.end(), d) == seen.end()) {
        s.domain += (seen.empty() ? "" : ", ") + d;
        seen.push_back(d);
      }
  } else if (file.exists("/sweep")) {
    s.domain = file.read_string_attribute("/sweep", "domain").value_or("");
  }
  s.git_commit = file.read_string_attribute("/", "git_commit").value_or("");
  s.created_utc = file.read_string_attribute("/", "created_utc").value_or("");
  SweepColumns c(file);
  s.theta = c.required("theta_deg", kDeg);
  if (s.theta.empty()) c.fail("/sweep/theta_deg", "is empty");
  for (std::size_t i = 0; i < s.theta.size(); ++i)
    if (!(s.theta[i] > 0.0 && s.theta[i] < M_PI / 2))
      c.fail("/sweep/theta_deg", "row " + std::to_string(i) + " is not a slope in (0, 90) deg");
  s.H = c.required("H");
  s.h1 = c.required("h1");
  s.h1_se = c.standard_errors("h1");
  s.u1 = c.required("u1");
  s.phi1 = c.optional("phi1");
  s.rho1 = c.required("rho1");
  s.I = c.required("I");
  s.Fr = c.optional("Fr");
  s.Fn = c.required("Fn");
  s.Fn_se = c.standard_errors("Fn");
  s.Ft = c.optional("Ft");
  s.Ft_se = c.standard_errors("Ft");
  s.L = c.required("L");
  s.L_se = c.standard_errors("L");
  s.alpha_zm = c.required("alpha_zm_deg", kDeg);
  s.alpha_zm_se = c.standard_errors("alpha_zm_deg", kDeg);
  s.alpha_sl = c.required("alpha_sl_deg", kDeg);
  s.alpha_sl_se = c.standard_errors("alpha_sl_deg", kDeg);
  s.alpha = c.optional("alpha_deg", kDeg);
  s.alpha_se = c.standard_errors("alpha_deg", kDeg);
  s.h2 = c.required("h2");
  s.h2_se = c.standard_errors("h2");
  s.mu_zm = c.required("mu_zm");
  s.mu_zm_se = c.standard_errors("mu_zm");
  for (double v : c.required("steady_reached")) s.steady_reached.push_back(v != 0.0 && std::isfinite(v));
  s.averaging_time_s = c.optional("averaging_time_s");
  s.grains = c.optional("grains");
  s.wall_seconds = c.optional("wall_seconds");
  for (const std::string& name : more) s.more[name] = c.optional(name);
  return s;
}

}  // namespace wallforce::calib
