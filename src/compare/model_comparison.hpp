#pragma once
// The same scene through several models, side by side (issue 7): each model's answer with its
// uncertainty, its relative difference to a reference model's Fn (the DEM where it answers), and what
// it cost. The continuum models see one incoming flow (compare.inflow: the DEM control flow, undisturbed by
// the wall: the periodic cell's uniform flow, or the reservoir channel's at the wall's place without the wall,
// where the DEM data set has the slope; or the scene's inflow rule) and one rheology.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/scene_schema.hpp"
#include "src/compare/model_answer.hpp"
#include "src/scene/compare_scene.hpp"

namespace wallforce {

enum class ModelKind { analytic, steady, shallow, dem };

const char* model_name(ModelKind kind);

struct CompareRequest {
  std::vector<ModelKind> models;
  std::optional<std::string> reference;  // empty: the DEM when it answers, else none
  std::optional<BandPolicy> bands;       // overrides compare.bands
};

struct ModelComparison {
  double theta_deg = 0;
  std::vector<ModelAnswer> answers;
  std::optional<std::size_t> reference;  // index into answers
  std::string inflow;                    // which incoming flow the continuum models saw
  std::optional<std::string> selection;  // why the model was chosen (compare --tolerance)
};

/// "analytic,steady,shallow,dem" -> kinds; InputError names the flag and the known models.
std::vector<ModelKind> parse_model_list(const std::string& list);

/// Runs each model on the scene. A model without an answer is listed with its reason; ModelDomainError
/// when none answers or the named reference does not.
ModelComparison compare_models(const Scene& scene, const CompareRequest& request);

/// Chooses the model from the scene's validation set (validation_set.hpp) and runs it alone;
/// ModelDomainError, with the reason, when no model can be chosen.
ModelComparison compare_within_tolerance(const Scene& scene, double tolerance, std::optional<BandPolicy> bands);

/// relative difference of a's Fn to the reference's
double relative_difference(const ModelAnswer& a, const ModelAnswer& reference);

std::string comparison_json(const ModelComparison& comparison);
std::string comparison_table(const ModelComparison& comparison);

}  // namespace wallforce
