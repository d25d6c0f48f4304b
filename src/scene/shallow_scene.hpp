#pragma once
// The shallow-solver case of a wall scene: the same material, slope, incoming flow, rheology and
// closure as the control-volume model (control_volume_scene.hpp), plus the [shallow] table (grid, scheme,
// obstacle, run length). The incoming flow enters at the left boundary; the obstacle stands at the
// right end of a channel `upstream_length_over_L` dead-zone lengths long.
#include "shallow/scene.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce {

struct ShallowCase {
  ControlVolumeScene wall;
  ApproachFlow inflow;              // at the scene's slope (the left boundary state)
  shallow::SceneConfig scene;       // the solver's whole case; its obstacle is always set
  double influence_length = 0.0;    // m, L = H / tan(theta - theta_min)
  const shallow::ObstacleConfig& obstacle() const { return *scene.obstacle; }
};

void declare_shallow_scene_keys(SceneSchema& schema);

/// The scheme from the [shallow] table (flux, limiter, integrator, splitting, cfl).
shallow::NumericsConfig shallow_numerics(const Scene& scene);

/// InputError names the key at fault; ModelDomainError where no dead zone exists (theta <= theta_min).
ShallowCase build_shallow_case(const Scene& scene, const ControlVolumeSceneOverrides& overrides = {});

}  // namespace wallforce
