#pragma once
// One fit as an HDF5 group (docs/hdf5_schema.md): /parameters, /covariance, /standard_error,
// /standard_error_scaled (times the Birge ratio) and the attributes chi2, dof, reduced_chi2, p_value,
// birge_ratio, errors_given. Shared by the rheology and the closure files.
#include <string>

#include "calib/least_squares_fit.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::calib {

/// `parameters` names the parameters in order ("mu_min, b"); `unit` is their unit(s).
void write_fit_group(Hdf5Writer& file, const std::string& group, const FitResult& fit, const std::string& parameters,
                     const std::string& unit = "1");

}  // namespace wallforce::calib
