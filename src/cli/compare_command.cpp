#include <iostream>

#include "src/cli/commands.hpp"
#include "src/compare/model_comparison.hpp"
#include "src/scene/scene_keys.hpp"

namespace wallforce::cli {

int run_compare(const SceneInput& input, const std::string& models, const std::optional<std::string>& reference,
                bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const ModelComparison comparison = compare_models(scene, parse_model_list(models), reference);
  std::cout << (json ? comparison_json(comparison) + "\n" : comparison_table(comparison));
  return 0;
}

}  // namespace wallforce::cli
