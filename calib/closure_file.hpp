#pragma once
// The closure file (HDF5, schema "wallforce.closure" version 1, docs/hdf5_schema.md and
// docs/closure.md): the constants of DeadZoneClosure as attributes of /closure (angles in rad, so that
// they read back bit for bit), with their standard errors and the slopes they are valid for; a
// calibrated file adds the points, the fits with covariances and the checks against the paper's laws.
// The reader checks the schema and every value and names the object at fault.
#include <filesystem>

#include "calib/closure_fits.hpp"
#include "calib/dead_zone_closure.hpp"
#include "core/provenance.hpp"

namespace wallforce::calib {

DeadZoneClosure read_closure_file(const std::filesystem::path& path);

/// Constants only (e.g. the paper's closure).
void write_closure_file(const std::filesystem::path& path, const DeadZoneClosure& closure, const Provenance& provenance);

/// Constants with what they came from: /input (the sweep file and its provenance), /points, /rejected,
/// /fits/<fit> (parameters, covariance, chi2, ...) and /checks (the paper's laws tested).
void write_calibrated_closure_file(const std::filesystem::path& path, const ClosureCalibration& calibration,
                                  const WallSweep& sweep, const Provenance& provenance);

}  // namespace wallforce::calib
