#pragma once
// The cross-code case shared by the LAMMPS cross-check test and the script that stores its LAMMPS
// reference (make_lammps_reference): a small periodic chute (L = 20 d, h ~ 10 d, theta = 21 deg) run to
// steady state by our engine; from that state both codes run 4 s, sampled every 0.01 s, and u_bar and the
// bulk phi_3D are measured by our own code on each code's samples.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dem/chute_scene.hpp"

namespace wallforce::dem {

struct CrossSamples {
  std::vector<double> u_bar, phi_3d;
};

struct CrossCase {
  ChuteConfig config;
  DemState start;
  ProfileGrid grid;
  double z_base = 0;
  std::uint64_t per_sample = 2500, samples = 400;
};

/// Runs our engine from the lattice to steady state; empty when it does not get there.
std::optional<CrossCase> make_cross_case();
CrossSamples run_ours(const CrossCase& c);
/// Runs `lmp` on the exported deck in a scratch folder; empty (with the reason) when lmp is absent or fails.
std::optional<CrossSamples> run_lammps(const CrossCase& c, std::string& why_not);

/// The stored reference (HDF5): /lammps/u_bar, /lammps/phi_3d and the LAMMPS version that made them.
void write_lammps_reference(const std::filesystem::path& path, const CrossSamples& samples, const std::string& version);
CrossSamples read_lammps_reference(const std::filesystem::path& path);

}  // namespace wallforce::dem
