#pragma once
// A periodic-chute DEM run in a folder: resumed from the folder's checkpoint when asked, checkpointed
// every `checkpoint_interval` seconds of wall-clock time and at the end, its results written there
// (chute.h5, particles.h5/.xdmf). Used by `wallforce dem chute` and by each run of a calibration.
#include <filesystem>
#include <functional>
#include <string>

#include "dem/chute_scene.hpp"
#include "core/provenance.hpp"
#include "src/report/chute_output.hpp"

namespace wallforce {

struct ChuteRunOptions {
  std::filesystem::path folder;
  double checkpoint_interval = 60.0;  // s of wall-clock time
  bool resume = false;
  Provenance provenance;              // its scene_toml must match a resumed checkpoint's
  std::function<void(double fraction_done, double particle_steps_per_second)> progress;
  std::function<void(const dem::ChuteResult& initial)> started;  // once the state is built
};

struct ChuteRunOutcome {
  dem::ChuteResult result;
  std::uint64_t steps = 0;          // of the whole run, from its start (a resumed run counts its earlier steps)
  std::uint64_t steps_this_call = 0;  // taken by this call, in wall_seconds
  double wall_seconds = 0.0;
  ChuteFiles files;
  std::filesystem::path checkpoint;
};

/// InputError for bad parameters (the stability limit named) or a checkpoint of another scene;
/// RunFailure, with the last checkpoint kept, when the run breaks an invariant.
ChuteRunOutcome run_chute_in_folder(const dem::ChuteConfig& config, const ChuteRunOptions& options);

}  // namespace wallforce
