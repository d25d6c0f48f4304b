#pragma once
// Which scene keys may differ between a DEM run and its resumption: those that change neither the physics
// nor the result (threads, the neighbour skin: results are identical for any thread count and any skin),
// plus any the caller names.
// The resolved scene is compared line by line with those lines left out. A key added to the schema after a
// run was checkpointed appears in the new resolved scene only; at the value that reproduces the older
// behaviour it is left out as well, so the old checkpoint still resumes.
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace wallforce {

/// A run without --resume must not start afresh over an earlier run's checkpoint (issue 18): InputError
/// naming the folder and the checkpoint.
inline void require_resume_over_checkpoints(const std::filesystem::path& folder,
                                            std::initializer_list<std::filesystem::path> checkpoints, bool resume) {
  if (resume) return;
  for (const std::filesystem::path& cp : checkpoints)
    if (std::filesystem::exists(cp))
      throw InputError("folder '" + folder.string() + "' holds the checkpoint of an earlier run (" +
                       cp.filename().string() +
                       "): --resume to continue it (or to read a finished one back), or remove it to start afresh");
}

inline std::string scene_for_resume(const std::string& toml, std::initializer_list<const char*> also_free = {}) {
  std::string out, line;
  std::istringstream in(toml);
  while (std::getline(in, line)) {
    bool free = false;
    for (const char* key : {"checkpoint_interval_s", "threads", "min_grains_per_thread", "skin_over_d", "output_dir", "workers"}) free |= line.rfind(key, 0) == 0;
    for (const char* key : also_free) free |= line.rfind(key, 0) == 0;
    for (const char* added : {"coulomb_normal = \"elastic\""}) free |= line == added;
    if (!free) out += line + "\n";
  }
  return out;
}

}  // namespace wallforce
