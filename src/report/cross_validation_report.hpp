#pragma once
// The cross-validation report (issue 7, deliverable 4): for a slope sweep with the DEM as reference,
// each model's Fn error against our DEM, contribution by contribution (the DEM's contributions are the
// control-volume balance with its measured geometry, model_answer.hpp), with its wall time; where a
// model departs from the DEM by more than the combined uncertainty (its band plus the DEM's interval),
// the report names the contribution whose difference is largest. Markdown with the PNGs beside it, and
// the validation set that `compare --tolerance` reads.
#include <filesystem>
#include <string>

#include "src/compare/comparison_sweep.hpp"
#include "src/compare/validation_set.hpp"

namespace wallforce {

struct ContributionVerdict {
  bool departs = false;          // |Fn - Fn_dem| > band + ci
  std::string responsible;       // contribution with the largest |difference| (when it departs)
  double difference = 0;         // N/m, of that contribution
};

/// a against the DEM answer d of the same slope.
ContributionVerdict contribution_verdict(const ModelAnswer& a, const ModelAnswer& dem);

/// The validation set of a sweep: each continuum model's error against the DEM where both answered.
ValidationSet validation_set_from(const ComparisonSweep& sweep, const std::string& rheology, const std::string& dem_data);

/// One JSON object: per continuum model its mean and largest |relative error| against the DEM, how many
/// slopes its 95 % band (with the DEM's CI) covers the DEM, and per slope theta_deg, Fn, Fn_dem,
/// relative_error, wall_seconds and heldout; `files` lists what the run wrote. The held-out sweep (slopes
/// no fit has seen, issue 16 item 5) gives heldout_mean_abs_error, heldout_max_abs_error and its own band
/// count; an empty one gives nulls.
std::string cross_validation_json(const ComparisonSweep& sweep, const ComparisonSweep& heldout,
                                  const std::vector<std::string>& files);

/// Markdown, with a section for the held-out slopes when there are any; `figures` are the PNG paths
/// relative to the Markdown file, `command` how it was made.
std::string cross_validation_markdown(const ComparisonSweep& sweep, const ComparisonSweep& heldout,
                                      const std::string& title, const std::string& command,
                                      const std::vector<std::string>& figures);

}  // namespace wallforce
