#include <chrono>
#include <iostream>

#include "src/cli/commands.hpp"
#include "src/report/prediction_report.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce::cli {

int run_predict(const SceneInput& input, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const ControlVolumeScene wall = build_control_volume_scene(scene);
  const auto start = std::chrono::steady_clock::now();
  const ApproachFlow flow = approach_flow_at(wall, wall.theta);
  const WallForcePrediction prediction = predict_wall_force(flow, wall.closure);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (json)
    std::cout << prediction_json(flow, prediction, wall.closure, seconds) << "\n";
  else
    std::cout << prediction_table(flow, prediction, wall.closure);
  return 0;
}

}  // namespace wallforce::cli
