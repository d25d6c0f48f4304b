#include "core/provenance.hpp"

#include <chrono>
#include <ctime>

#include "core/hdf5_file.hpp"

namespace wallforce {

Provenance make_provenance(const std::string& command_line, const std::string& scene_toml) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return {build_version(), build_git_commit(), stamp, command_line, scene_toml};
}

void write_provenance(Hdf5Writer& file, const Provenance& provenance) {
  file.set_attribute("/", "tool", "wallforce");
  file.set_attribute("/", "tool_version", provenance.tool_version);
  file.set_attribute("/", "git_commit", provenance.git_commit);
  file.set_attribute("/", "created_utc", provenance.created_utc);
  file.set_attribute("/", "command_line", provenance.command_line);
  file.set_attribute("/", "scene_toml", provenance.scene_toml);
}

}  // namespace wallforce
