#pragma once
// The recorded validation set: for each model, its relative Fn error against our DEM wall runs and
// its wall time, slope by slope (written by `wallforce cross-validate --record`, schema
// wallforce.validation_set v1, docs/hdf5_schema.md). `compare --tolerance` chooses a model from it.
//
// Known error of a model at a slope theta: the larger |error| of the two validated slopes that bracket
// theta (the error is not interpolated: it is not smooth where a closure changes regime). A slope
// outside a model's validated range has no known error for it, and the comparator says so instead of
// extrapolating. Cost: the median wall time of the model's validated runs.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/provenance.hpp"

namespace wallforce {

struct ValidationPoint {
  double theta_deg = 0, I = 0;
  double relative_error = 0;  // (Fn_model - Fn_dem) / Fn_dem
  double wall_seconds = 0;
  // Relative 95 % half-width of that error: the DEM's confidence interval and the model's band (where it
  // was computed) combined in quadrature, sqrt((ci_dem / Fn_dem)^2 + (band / Fn_model)^2).
  double uncertainty = 0;
};

struct ModelValidation {
  std::string model;
  std::vector<ValidationPoint> points;  // by increasing slope; slopes without an answer are absent
};

struct ValidationSet {
  std::string rheology;  // what the models used (Rheology::describe and the file)
  std::string dem_data;  // the DEM data set the errors are measured against
  std::vector<ModelValidation> models;
};

void write_validation_set(const std::filesystem::path& path, const ValidationSet& set, const Provenance& provenance);
ValidationSet read_validation_set(const std::filesystem::path& path);

struct KnownError {
  double relative_error = 0;  // |error|, at the bracketing slope whose bound is the larger
  double uncertainty = 0;     // that slope's relative 95 % half-width
  double theta_lo_deg = 0, theta_hi_deg = 0;
  /// What the model may be off by here, at 95 %: |error| + its uncertainty (issue 21, item 8).
  double bound() const { return relative_error + uncertainty; }
};

/// Empty outside the model's validated slopes.
std::optional<KnownError> known_error(const ModelValidation& model, double theta_deg);
double median_wall_seconds(const ModelValidation& model);

struct ModelChoice {
  std::optional<std::string> model;  // empty: no model can be chosen (reason says why)
  std::string reason;
};

/// The cheapest continuum model whose known error at theta is within `tolerance`; else the DEM when its
/// answer for theta is on disk; else none, with the reason.
ModelChoice choose_model(const ValidationSet& set, double theta_deg, double tolerance, bool dem_on_disk);

}  // namespace wallforce
