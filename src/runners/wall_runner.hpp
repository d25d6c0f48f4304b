#pragma once
// A DEM wall run in a folder: resumed from the folder's checkpoint when asked (wall.checkpoint.h5 in the
// wall phase, control.checkpoint.h5 while the control flow still runs), checkpointed every
// `checkpoint_interval` seconds of wall-clock time and at the end, its results written there (wall.h5,
// particles.h5/.xdmf). Used by `wallforce dem wall` and by each slope of `wallforce dem wall-sweep`.
#include <filesystem>
#include <functional>
#include <string>

#include "dem/wall/wall_runner.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "src/report/wall_output.hpp"

namespace wallforce {

struct WallRunOptions {
  std::filesystem::path folder;
  double checkpoint_interval = 60.0;  // s of wall-clock time
  bool resume = false;
  bool particles = true;              // write the final snapshot
  Provenance provenance;              // its scene_toml must match a resumed checkpoint's
  std::function<void(double fraction_done, double particle_steps_per_second)> progress;
  std::function<void(const std::string& message)> notice;  // phase changes and warnings
};

struct WallRunOutcome {
  dem::WallResult result;
  WallSummary summary;
  double wall_seconds = 0.0;  // this call's plus those of the runs it resumed
  WallFiles files;
  std::filesystem::path checkpoint;
};

/// InputError for bad parameters or a checkpoint of another scene; RunFailure, with the last checkpoint kept,
/// when the run breaks an invariant (overlaps, mass balance).
WallRunOutcome run_wall_in_folder(const dem::WallConfig& config, const WallRunOptions& options);

/// A LAMMPS run of the wall scene's deck (`wallforce dem wall SCENE --lammps-deck DIR`, dem/wall/lammps_wall_deck.hpp),
/// its output files in `lammps`, measured by this scene's own phases and measures (WallRunner's replay) and
/// written to options.folder as a run of our own would be (wall.h5, its figures). wall_seconds: LAMMPS's loop
/// times from log.lammps. InputError naming the file and line for missing or malformed output, or a run that
/// does not fit the scene (another scene's deck, a run too short for the scene's phases).
WallRunOutcome import_lammps_wall_in_folder(const dem::WallConfig& config, const std::filesystem::path& lammps,
                                            const WallRunOptions& options);

/// The run stopped because the channel's flow jammed against the periodic feed's ghosts at the inlet
/// (dem::InletJam): as "inlet reached", a channel longer than `channel_over_d` (inlet to wall, grain
/// diameters) may be needed. A sweep grows it, up to its cap.
class InletJamFailure : public RunFailure {
 public:
  InletJamFailure(const std::string& what, double channel_over_d) : RunFailure(what), channel_over_d(channel_over_d) {}
  double channel_over_d;
};

}  // namespace wallforce
