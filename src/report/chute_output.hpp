#pragma once
// Files and summary of a periodic-chute DEM run: chute.h5 (schema "wallforce.dem_chute",
// docs/hdf5_schema.md) with the block-averaged results, time series and depth profiles; a particle
// snapshot particles.h5 with particles.xdmf for ParaView; and the JSON of `wallforce dem chute --json`.
#include <filesystem>
#include <string>

#include "dem/chute_scene.hpp"
#include "src/base/provenance.hpp"

namespace wallforce {

struct ChuteFiles {
  std::filesystem::path results, particles, xdmf;
};

ChuteFiles write_chute_outputs(const dem::ChuteConfig& config, const dem::ChuteResult& result,
                               const dem::Grains& grains, double time, const std::filesystem::path& folder,
                               const Provenance& provenance);

std::string chute_summary_json(const dem::ChuteConfig& config, const dem::ChuteResult& result, std::uint64_t steps,
                               double wall_seconds);

}  // namespace wallforce
