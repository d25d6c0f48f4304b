#pragma once
// Reader of the DEM wall-scene slope sweep (HDF5, schema "wallforce.dem_wall_sweep" version 1,
// docs/hdf5_schema.md): group /sweep with one 1-D double dataset per field, one value per slope, each
// with a `unit` attribute. Angles are degrees in the file and radians here; lengths m, forces N/m.
// Uncertainties are optional: a dataset <field>_ci (half-width of the 95 % confidence interval) beside a
// field gives its standard error ci / 1.96 (normal quantile); without it the standard error is 0, which
// the fits read as "unknown" and replace by the scatter about the fit (docs/closure.md).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wallforce::calib {

/// One sweep as plain columns (same length; a value the DEM could not measure is NaN).
struct WallSweep {
  std::filesystem::path path;
  std::string domain;        // /sweep attribute `domain`, or the distinct values of the string dataset /sweep/domain
  std::string git_commit;    // provenance of the file (root attributes), when present
  std::string created_utc;
  std::vector<double> theta;                  // rad
  std::vector<double> H, h1, u1, phi1, rho1;  // m, m, m/s, 1, kg/m^3
  std::vector<double> I, Fr;
  std::vector<double> Fn, Fn_se, Ft, Ft_se;   // N/m
  std::vector<double> L, L_se;                // m, influence length
  std::vector<double> alpha_zm, alpha_zm_se;  // rad
  std::vector<double> alpha_sl, alpha_sl_se;  // rad
  std::vector<double> alpha, alpha_se;        // rad, outgoing-flow angle as measured
  std::vector<double> h2, h2_se;              // m
  std::vector<double> h1_se;                  // m
  std::vector<double> mu_zm, mu_zm_se;        // 1, basal stress ratio at -L/3
  std::vector<bool> steady_reached;
  std::vector<double> averaging_time_s, grains, wall_seconds;
  // Further columns the caller asked for by name (read_wall_sweep_file's `more`): one value per slope, NaN
  // where the file lacks the column (written before it existed).
  std::map<std::string, std::vector<double>> more;
  std::size_t size() const { return theta.size(); }
};

/// Throws InputError naming the file and the object at fault (schema, missing or mis-sized dataset).
/// `more`: further optional columns of /sweep to read into WallSweep::more.
WallSweep read_wall_sweep_file(const std::filesystem::path& path, const std::vector<std::string>& more = {});

/// Standard error from the half-width of a 95 % confidence interval.
inline double standard_error_from_ci95(double half_width) { return half_width / 1.959963984540054; }

/// Half-width of a 95 % confidence interval from a standard error (the inverse of the above).
inline double ci95_from_standard_error(double se) { return se * 1.959963984540054; }

}  // namespace wallforce::calib
