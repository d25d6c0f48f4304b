#pragma once
// One model's answer to a wall scene, in the terms every model shares (control-volume contributions,
// Eqs. 12-16), so answers can be set side by side. Fields a model does not produce stay empty.
#include <optional>
#include <string>
#include <vector>

#include "src/control_volume/wall_force_model.hpp"
#include "src/runners/shallow_runner.hpp"

namespace wallforce {

struct ModelAnswer {
  std::string model;                    // "analytic", "shallow", "steady"
  double Fn = 0.0;                      // N/m
  std::optional<double> Ft;             // N/m
  double F_dyn = 0.0, F_pressure = 0.0, F_weight_friction = 0.0;  // N/m
  double L = 0.0;                       // m
  double alpha_zm_deg = 0.0;            // deg
  double F0_hydro = 0.0;                // N/m, of the scene's incoming flow
  double wall_seconds = 0.0;
  std::optional<std::string> no_answer;  // why the model has no answer for this scene (then no figures)
};

ModelAnswer answer_from(const WallForcePrediction& prediction, double wall_seconds);
ModelAnswer answer_from(const ShallowCase& scene, const ShallowWallRun& run);
ModelAnswer answer_from(const ShallowCase& scene, const SteadyWallRun& run);
ModelAnswer answer_from(const ShallowCase& scene, const std::string& model, const shallow::WallForce& force,
                        double wall_seconds);

}  // namespace wallforce
