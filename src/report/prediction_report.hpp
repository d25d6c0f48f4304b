#pragma once
// One prediction as JSON (`predict --json`) or as a readable table.
#include <string>

#include "control_volume/wall_force_model.hpp"

namespace wallforce {

/// One JSON object: "model", every prediction field, closure details and units.
std::string prediction_json(const ApproachFlow& flow, const WallForcePrediction& prediction,
                            const ClosureParameters& closure, double wall_seconds);

std::string prediction_table(const ApproachFlow& flow, const WallForcePrediction& prediction,
                             const ClosureParameters& closure);

}  // namespace wallforce
