#pragma once
// The named outputs of one control-volume prediction: each with its unit and meaning, read by the
// JSON report, the text table, and the sweep's CSV and HDF5 columns, so all of them agree.
#include <string>
#include <vector>

#include "control_volume/wall_force_model.hpp"

namespace wallforce {

struct PredictionField {
  const char* name;  // JSON key and column name
  const char* unit;
  const char* doc;
  double (*value)(const ApproachFlow&, const WallForcePrediction&);
};

const std::vector<PredictionField>& prediction_fields();

}  // namespace wallforce
