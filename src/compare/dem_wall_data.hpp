#pragma once
// A DEM wall data set already on disk (schema wallforce.dem_wall_sweep v1, written by
// `wallforce dem wall-sweep`, docs/hdf5_schema.md): one record per slope with the mean wall force and
// its confidence interval, the dead-zone and free-surface geometry and the incoming flow at S1.
// The comparator reads it instead of re-running the DEM (issue 7, deliverable 2).
#include <filesystem>
#include <optional>
#include <vector>

namespace wallforce {

struct DemWallRecord {
  double theta_deg = 0;
  double H = 0, h1 = 0, u1 = 0, phi1 = 0, rho1 = 0, I = 0, Fr = 0;  // m, m, m/s, 1, kg/m^3, 1, 1
  double Fn = 0, Fn_ci = 0, Ft = 0, Ft_ci = 0;                      // N/m; *_ci: half-width of the 95 % CI
  double L = 0, alpha_zm_deg = 0, alpha_sl_deg = 0, alpha_deg = 0;  // m, deg
  double h2 = 0, mu_zm = 0;                                         // m, 1
  bool steady_reached = false;
  double averaging_time_s = 0, wall_seconds = 0;                    // s
};

struct DemWallData {
  std::filesystem::path file;
  std::vector<DemWallRecord> records;  // by increasing slope
  /// The record at theta (deg) within tolerance_deg, if any.
  std::optional<DemWallRecord> at(double theta_deg, double tolerance_deg = 1e-6) const;
};

/// `path` is the sweep file or the folder holding wall_sweep.h5; InputError names what is missing.
DemWallData read_dem_wall_data(const std::filesystem::path& path);

}  // namespace wallforce
