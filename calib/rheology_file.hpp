#pragma once
// The rheology file (HDF5, schema "wallforce.rheology" version 1, docs/hdf5_schema.md): the fitted
// law's parameters as attributes of /law and, optionally, a dense monotone table /table/{I, mu, phi}
// for the continuum models. The reader checks the schema and every value and names what is wrong.
#include <filesystem>
#include <optional>

#include "calib/rheology.hpp"
#include "calib/rheology_calibration.hpp"
#include "calib/rheology_uncertainty.hpp"
#include "core/hdf5_file.hpp"
#include "core/provenance.hpp"

namespace wallforce::calib {

Rheology read_rheology_file(const std::filesystem::path& path);

/// The fit covariance of a calibrated file (/fits of the file's friction law and /fits/eq6, Birge-scaled);
/// empty for a file without /fits (a law or table written by hand).
std::optional<RheologyUncertainty> read_rheology_uncertainty(const std::filesystem::path& path);

void write_rheology_file(const std::filesystem::path& path, const Rheology& rheology, const Provenance& provenance);

/// /hstop (the measured slopes, B with the law's angles) and /fits/hstop (the free fit) of an h_stop
/// measurement; written into calibrated rheology files and into `wallforce dem hstop`'s file.
void write_hstop_group(Hdf5Writer& file, const HstopCalibration& hstop);

/// The rheology of a calibration (law and dense table, rheology_from_calibration) with what it came
/// from: /points (with errors), /rejected, /fits/{eq2,eq3,eq6} (parameters, covariance, chi2, dof,
/// p-value), /range (calibrated I), /calibration attributes (best law, verdict, run time).
void write_calibrated_rheology_file(const std::filesystem::path& path, const RheologyCalibration& calibration,
                                    const Provenance& provenance);

}  // namespace wallforce::calib
