#pragma once
// A DEM wall data set already on disk (schema wallforce.dem_wall_sweep v1, written by
// `wallforce dem wall-sweep`, docs/hdf5_schema.md): one record per slope with the mean wall force and
// its confidence interval, the dead-zone and free-surface geometry and the incoming flow at S1 — the
// same summary a single `wallforce dem wall` run writes (report/wall_output.hpp), read through the one reader
// of the file kind, calib/wall_sweep_file.hpp. The comparator reads
// it instead of re-running the DEM (issue 7, deliverable 2).
#include <filesystem>
#include <optional>
#include <vector>

#include "src/report/wall_output.hpp"

namespace wallforce {

using DemWallRecord = WallSummary;

struct DemWallData {
  std::filesystem::path file;
  std::vector<DemWallRecord> records;  // by increasing slope
  /// The record at theta (deg) within tolerance_deg, if any.
  std::optional<DemWallRecord> at(double theta_deg, double tolerance_deg = 1e-6) const;
};

/// `path` is the sweep file or the folder holding wall_sweep.h5; InputError names what is missing.
DemWallData read_dem_wall_data(const std::filesystem::path& path);

}  // namespace wallforce
