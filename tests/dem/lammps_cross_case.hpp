#pragma once
// The cross-code case shared by the LAMMPS cross-check test and the script that stores its LAMMPS
// reference (make_lammps_reference): a small periodic chute (L = 20 d, h ~ 10 d, theta = 21 deg) run to
// steady state by our engine, one realisation per seed (kCrossSeeds); from each start both codes run 4 s,
// sampled every 0.01 s, and u_bar and the bulk phi_3D are measured by our own code on each code's samples.
// Each start state has a checksum, stored with the LAMMPS reference, so that a reference made from
// another start (today's engine building it differently) is refused rather than compared.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dem/chute_scene.hpp"

namespace wallforce::dem {

struct CrossSamples {
  std::vector<double> u_bar, phi_3d;
};

/// The seeds of the ensemble: one realisation each (block SEs of one run understate the run-to-run spread
/// 2-3x, tests/cli/test_calibrate_lammps_long.cpp).
inline constexpr std::uint64_t kCrossSeeds[] = {1, 2, 3, 4};

struct CrossCase {
  ChuteConfig config;
  DemState start;
  ProfileGrid grid;
  double z_base = 0;
  std::uint64_t per_sample = 2500, samples = 400;
};

/// Runs our engine from the lattice to steady state; empty when it does not get there.
std::optional<CrossCase> make_cross_case(std::uint64_t seed = 1);
/// Checksum (core/checksum.hpp) of the start state: every grain's position, velocity, spin and radius.
std::string start_checksum(const CrossCase& c);
CrossSamples run_ours(const CrossCase& c);
/// Runs `lmp` on the exported deck in a scratch folder; empty (with the reason) when lmp is absent or fails.
std::optional<CrossSamples> run_lammps(const CrossCase& c, std::string& why_not);

/// One seed's LAMMPS run as stored: its samples and the checksum of the start state it ran from.
struct StoredLammpsRun {
  std::uint64_t seed = 0;
  std::string start_checksum;
  CrossSamples samples;
};

/// The stored reference (HDF5): /seed_<k>/u_bar, /seed_<k>/phi_3d with attribute start_checksum, and the
/// LAMMPS version that made them.
void write_lammps_reference(const std::filesystem::path& path, const std::vector<StoredLammpsRun>& runs,
                            const std::string& version);
std::vector<StoredLammpsRun> read_lammps_reference(const std::filesystem::path& path);

}  // namespace wallforce::dem
