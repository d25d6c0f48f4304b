#pragma once
// The same scene through several models, side by side: each model's answer, its relative difference
// to a reference model's Fn, and what it cost.
#include <optional>
#include <string>
#include <vector>

#include "src/base/scene_schema.hpp"
#include "src/compare/model_answer.hpp"

namespace wallforce {

enum class ModelKind { analytic, shallow, steady };

struct ModelComparison {
  std::vector<ModelAnswer> answers;
  std::optional<std::size_t> reference;  // index into answers
};

/// "analytic,shallow,steady" -> kinds; InputError names the flag and the known models.
std::vector<ModelKind> parse_model_list(const std::string& list);

/// Runs each model on the scene; `reference` names one of them (or is empty).
ModelComparison compare_models(const Scene& scene, const std::vector<ModelKind>& models,
                               const std::optional<std::string>& reference);

std::string comparison_json(const ModelComparison& comparison);
std::string comparison_table(const ModelComparison& comparison);

}  // namespace wallforce
