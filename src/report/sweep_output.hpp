#pragma once
// Files of a slope sweep: a CSV table, an HDF5 table with provenance (docs/hdf5_schema.md, group
// /sweep) and PNG figures like Fig. 8 of Faug et al. (2009): (a) Fn and its three contributions
// against theta, (b) Fn/F0 against I, (c) R_y against I.
#include <filesystem>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "src/sweep/slope_sweep.hpp"

namespace wallforce {

struct SweepFiles {
  std::filesystem::path csv, hdf5;
  std::vector<std::filesystem::path> pngs;
  std::string plot_warning;  // non-empty when the plots could not be drawn
};

std::string sweep_csv(const SlopeSweep& sweep);

SweepFiles write_sweep_outputs(const SlopeSweep& sweep, const ControlVolumeScene& scene, const std::filesystem::path& folder,
                               const Provenance& provenance);

}  // namespace wallforce
