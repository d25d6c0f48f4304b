#pragma once
// Files and summary of a periodic-chute DEM run: chute.h5 (schema "wallforce.dem_chute",
// docs/hdf5_schema.md) with the block-averaged results, time series and depth profiles; a particle
// snapshot particles.h5 with particles.xdmf for ParaView; and the JSON of `wallforce dem chute --json`.
#include <filesystem>
#include <string>

#include "dem/chute_scene.hpp"
#include "core/provenance.hpp"

namespace wallforce {

struct ChuteFiles {
  std::filesystem::path results, particles, xdmf;
};

ChuteFiles write_chute_outputs(const dem::ChuteConfig& config, const dem::ChuteResult& result,
                               const dem::Grains& grains, double time, double wall_seconds,
                               const std::filesystem::path& folder, const Provenance& provenance);

/// What a calibration needs from a finished chute run, read back from its chute.h5.
struct ChuteSummary {
  double theta_deg = 0.0;
  bool steady_reached = false, arrested = false;
  double h = 0.0, h_se = 0.0;                    // m
  double u = 0.0, u_se = 0.0;                    // m/s
  double I = 0.0, I_se = 0.0;
  double phi = 0.0, phi_se = 0.0;                // 3D-equivalent, bulk
  double basal_friction = 0.0, basal_friction_se = 0.0;
  double stress_ratio = 0.0, stress_ratio_se = 0.0;
  double wall_seconds = 0.0;
};

ChuteSummary read_chute_summary(const std::filesystem::path& results_file);

/// `steps`: of the whole run, every resumption included; the rate is that of the `timed_steps` this call
/// took in `wall_seconds`.
std::string chute_summary_json(const dem::ChuteConfig& config, const dem::ChuteResult& result, std::uint64_t steps,
                               std::uint64_t timed_steps, double wall_seconds);

}  // namespace wallforce
