#pragma once
// What made a file: every HDF5 file the tool writes carries these root attributes, so a result can be
// traced to the code and the exact resolved scene (all keys, defaults included) that produced it.
#include <string>

namespace wallforce {

class Hdf5Writer;

struct Provenance {
  std::string tool_version;   // project version
  std::string git_commit;     // commit of the build, "+dirty" when the tree had local changes
  std::string created_utc;    // ISO 8601
  std::string command_line;   // how the tool was called
  std::string scene_toml;     // the resolved scene, every key with its value
};

/// Version and commit of this build, the current time, and the given command and scene.
Provenance make_provenance(const std::string& command_line, const std::string& scene_toml);

void write_provenance(Hdf5Writer& file, const Provenance& provenance);

/// Build identity compiled in (generated at build time from git).
const char* build_version();
const char* build_git_commit();

}  // namespace wallforce
