// `wallforce verify SCENE`: one verification case of the shallow solver over its refinement ladder,
// measured against its independent reference (shallow/verification.hpp). The scene's expected figures
// (examples/<name>.expected.toml) bound what it prints.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/error.hpp"
#include "src/cli/commands.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/verification_scene.hpp"

namespace wallforce::cli {

int run_verify(const SceneInput& input, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const shallow::VerificationConfig config = build_verification_case(scene);
  shallow::VerificationResult r;
  try {
    r = shallow::verification_run(config);
  } catch (const std::invalid_argument& e) {
    throw ModelDomainError(e.what());
  }
  double mass_error = 0.0;
  for (const auto& l : r.levels) mass_error = std::max(mass_error, l.mass_error);
  if (json) {
    nlohmann::json j;
    j["case"] = r.name;
    j["error_measure"] = r.error_measure;
    j["error"] = r.levels.back().error;
    j["cells"] = r.levels.back().cells;
    j["order"] = r.order;
    j["mass_error_max"] = mass_error;
    for (const auto& l : r.levels)
      j["levels"].push_back({{"cells", l.cells}, {"error", l.error}, {"cpu_seconds", l.cpu_seconds}, {"mass_error", l.mass_error}});
    for (const auto& [name, value] : r.figures) j[name] = value;
    for (const auto& [t, f] : r.wall_force_history) j["wall_force_history"].push_back({t, f});
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << fmt::format("{}: {}\n{:>8} {:>12} {:>10} {:>10}\n", r.name, r.error_measure, "cells", "error", "CPU s", "mass err");
  for (const auto& l : r.levels)
    std::cout << fmt::format("{:>8} {:>12.4e} {:>10.4f} {:>10.1e}\n", l.cells, l.error, l.cpu_seconds, l.mass_error);
  std::cout << fmt::format("order {:.3f}\n", r.order);
  for (const auto& [name, value] : r.figures) std::cout << fmt::format("{} = {:.6g}\n", name, value);
  return 0;
}

}  // namespace wallforce::cli
