#pragma once
// Checkpoint files of the periodic chute (HDF5, schema "wallforce.dem_checkpoint" version 1): every
// field of dem::ChuteCheckpoint, so that a run resumed from the file continues bitwise as if it had
// never stopped (tests/checkpoint). Written atomically: an interrupted write leaves the previous
// checkpoint in place. The scene that made the run is stored with it; resuming with another scene is
// refused.
#include <filesystem>
#include <string>

#include "dem/chute_scene.hpp"
#include "core/provenance.hpp"

namespace wallforce {

void write_chute_checkpoint(const std::filesystem::path& path, const dem::ChuteCheckpoint& checkpoint,
                            const Provenance& provenance);

/// The checkpoint and the resolved scene it was made with (root attribute scene_toml).
dem::ChuteCheckpoint read_chute_checkpoint(const std::filesystem::path& path, std::string& scene_toml);

}  // namespace wallforce
