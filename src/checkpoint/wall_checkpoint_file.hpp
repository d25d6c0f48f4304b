#pragma once
// Checkpoint of the wall scene's wall phase (HDF5, schema "wallforce.dem_wall_checkpoint" version 1): the
// geometry, both engines' states (periodic inflow cell under /inflow, channel under /channel, with its
// segment wall) and the run-control progress, so that a resumed run continues bitwise (tests/checkpoint).
// The control phase is checkpointed as a chute (chute_checkpoint_file.hpp). Written atomically; the scene
// that made the run is stored with it (root attribute scene_toml).
#include <filesystem>
#include <string>

#include "dem/wall/wall_runner.hpp"
#include "core/provenance.hpp"

namespace wallforce {

void write_wall_checkpoint(const std::filesystem::path& path, const dem::WallCheckpoint& checkpoint,
                           const Provenance& provenance);

/// The checkpoint (its config left default: the caller rebuilds it from the scene) and the scene it was made with.
dem::WallCheckpoint read_wall_checkpoint(const std::filesystem::path& path, std::string& scene_toml);

}  // namespace wallforce
