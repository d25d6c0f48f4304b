#include "src/compare/validation_set.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce {

void write_validation_set(const std::filesystem::path& path, const ValidationSet& set, const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  file.set_attribute("/", "schema", "wallforce.validation_set");
  file.set_attribute("/", "schema_version", 2.0);
  file.set_attribute("/", "rheology", set.rheology);
  file.set_attribute("/", "dem_data", set.dem_data);
  std::vector<std::string> names;
  for (const ModelValidation& m : set.models) {
    names.push_back(m.model);
    std::vector<double> theta, I, error, seconds, uncertainty;
    for (const ValidationPoint& p : m.points) {
      theta.push_back(p.theta_deg);
      I.push_back(p.I);
      error.push_back(p.relative_error);
      seconds.push_back(p.wall_seconds);
      uncertainty.push_back(p.uncertainty);
    }
    const std::string g = "/models/" + m.model;
    file.write_dataset(g + "/theta_deg", theta, "deg", "slopes where the model answered");
    file.write_dataset(g + "/I", I, "1", "inertial number of the incoming flow");
    file.write_dataset(g + "/relative_error", error, "1", "(Fn_model - Fn_dem) / Fn_dem");
    file.write_dataset(g + "/wall_seconds", seconds, "s", "wall time of the model's run");
    file.write_dataset(g + "/uncertainty", uncertainty, "1",
                       "relative 95 % half-width of the error: DEM CI and model band in quadrature");
  }
  file.write_strings("/models/names", names);
  file.commit();
}

ValidationSet read_validation_set(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path))
    throw InputError("validation set '" + path.string() +
                     "' does not exist (made by `wallforce cross-validate --record`, see docs/cross_validation.md)");
  const Hdf5Reader file(path);
  const auto schema = file.read_string_attribute("/", "schema");
  if (!schema || *schema != "wallforce.validation_set")
    throw InputError("file '" + path.string() + "' is not a validation set (root attribute schema = '" +
                     schema.value_or("") + "', expected 'wallforce.validation_set')");
  ValidationSet set;
  set.rheology = file.read_string_attribute("/", "rheology").value_or("");
  set.dem_data = file.read_string_attribute("/", "dem_data").value_or("");
  for (const std::string& name : file.read_strings("/models/names")) {
    ModelValidation m;
    m.model = name;
    const std::string g = "/models/" + name;
    if (!file.exists(g + "/uncertainty"))
      throw InputError("validation set '" + path.string() + "' has no uncertainties (made by an older wallforce): "
                       "record it again with `wallforce cross-validate --record` (docs/cross_validation.md)");
    const std::vector<double> theta = file.read_dataset(g + "/theta_deg"), I = file.read_dataset(g + "/I"),
                              error = file.read_dataset(g + "/relative_error"),
                              seconds = file.read_dataset(g + "/wall_seconds"),
                              uncertainty = file.read_dataset(g + "/uncertainty");
    if (I.size() != theta.size() || error.size() != theta.size() || seconds.size() != theta.size() ||
        uncertainty.size() != theta.size())
      throw InputError("validation set '" + path.string() + "': the datasets of " + g + " differ in length");
    for (std::size_t i = 0; i < theta.size(); ++i) {
      if (!std::isfinite(error[i]) || !(uncertainty[i] >= 0.0) || !std::isfinite(uncertainty[i]))
        throw InputError("validation set '" + path.string() + "': " + g + " holds an error or uncertainty that is not a "
                         "finite number (uncertainty must be >= 0)");
      m.points.push_back({theta[i], I[i], error[i], seconds[i], uncertainty[i]});
    }
    std::sort(m.points.begin(), m.points.end(),
              [](const ValidationPoint& a, const ValidationPoint& b) { return a.theta_deg < b.theta_deg; });
    set.models.push_back(std::move(m));
  }
  return set;
}

std::optional<KnownError> known_error(const ModelValidation& m, double theta) {
  const std::vector<ValidationPoint>& p = m.points;
  constexpr double kSame = 1e-9;  // deg
  if (p.empty() || theta < p.front().theta_deg - kSame || theta > p.back().theta_deg + kSame) return std::nullopt;
  const auto at = [](const ValidationPoint& q) {
    return KnownError{std::abs(q.relative_error), q.uncertainty, q.theta_deg, q.theta_deg};
  };
  for (const ValidationPoint& q : p)
    if (std::abs(q.theta_deg - theta) <= kSame) return at(q);
  const auto hi = std::upper_bound(p.begin(), p.end(), theta,
                                   [](double t, const ValidationPoint& q) { return t < q.theta_deg; });
  const auto lo = hi - 1;
  KnownError e = at(*lo).bound() >= at(*hi).bound() ? at(*lo) : at(*hi);
  e.theta_lo_deg = lo->theta_deg;
  e.theta_hi_deg = hi->theta_deg;
  return e;
}

double median_wall_seconds(const ModelValidation& m) {
  std::vector<double> t;
  for (const ValidationPoint& p : m.points) t.push_back(p.wall_seconds);
  if (t.empty()) return INFINITY;
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.size() / 2), t.end());
  return t[t.size() / 2];
}

ModelChoice choose_model(const ValidationSet& set, double theta, double tolerance, bool dem_on_disk) {
  std::vector<const ModelValidation*> continuum;
  for (const ModelValidation& m : set.models)
    if (m.model != "dem") continuum.push_back(&m);
  std::sort(continuum.begin(), continuum.end(), [](const ModelValidation* a, const ModelValidation* b) {
    return median_wall_seconds(*a) < median_wall_seconds(*b);
  });
  std::string rejected;
  bool any_validated = false;
  for (const ModelValidation* m : continuum) {
    const std::optional<KnownError> e = known_error(*m, theta);
    if (!e) {
      rejected += fmt::format("; {}: not validated at {:g} deg (validated {:g}-{:g} deg)", m->model, theta,
                              m->points.empty() ? NAN : m->points.front().theta_deg,
                              m->points.empty() ? NAN : m->points.back().theta_deg);
      continue;
    }
    any_validated = true;
    const std::string where = e->theta_lo_deg == e->theta_hi_deg
                                  ? fmt::format("at {:g} deg", e->theta_lo_deg)
                                  : fmt::format("at {:g} and {:g} deg", e->theta_lo_deg, e->theta_hi_deg);
    // The model must be within the tolerance with its uncertainty: a small recorded error inside a wide
    // band (or beside a wide DEM interval) is no evidence of accuracy.
    if (e->bound() <= tolerance)
      return {m->model, fmt::format("{}: known error {:.1f} % +- {:.1f} % against the DEM {} is within the tolerance "
                                    "{:.1f} %, and it is the cheapest such model (median {:.3g} s){}",
                                    m->model, 100 * e->relative_error, 100 * e->uncertainty, where, 100 * tolerance,
                                    median_wall_seconds(*m), rejected)};
    rejected += fmt::format("; {}: known error {:.1f} % +- {:.1f} % {} exceeds the tolerance", m->model,
                            100 * e->relative_error, 100 * e->uncertainty, where);
  }
  if (!any_validated)
    return {std::nullopt, fmt::format("slope {:g} deg is outside every model's validated range{}; no model is chosen "
                                      "rather than guessing (validation set: {})",
                                      theta, rejected, set.dem_data)};
  if (dem_on_disk)
    return {"dem", fmt::format("no continuum model is known to be within {:.1f} % here{}; the DEM answer recorded on "
                               "disk is used", 100 * tolerance, rejected)};
  return {std::nullopt, fmt::format("no continuum model is known to be within {:.1f} % here{}; only the DEM meets it "
                                    "and no DEM result for {:g} deg is on disk: run `wallforce dem wall`",
                                    100 * tolerance, rejected, theta)};
}

}  // namespace wallforce
