#pragma once
// Files and summary of a shallow-solver wall run: HDF5 fields over time with an XDMF index for
// ParaView (docs/hdf5_schema.md, schema "wallforce.shallow"), and the JSON summary of `wallforce
// shallow --json`.
#include <filesystem>
#include <string>

#include "core/provenance.hpp"
#include "src/runners/shallow_runner.hpp"

namespace wallforce {

struct ShallowFiles {
  std::filesystem::path hdf5, xdmf;
};

ShallowFiles write_shallow_outputs(const ShallowCase& scene, const ShallowWallRun& run,
                                   const std::filesystem::path& folder, const Provenance& provenance);

std::string shallow_summary_json(const ShallowCase& scene, const ShallowWallRun& run);

std::string shallow_summary_table(const ShallowCase& scene, const ShallowWallRun& run);

}  // namespace wallforce
