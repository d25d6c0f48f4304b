#pragma once
// Export of an engine set-up and state as a LAMMPS input deck (text only; the caller writes the files),
// for the benchmark and the cross-code check. Mapping: our (x, z) plane is LAMMPS's (x, y) with
// `dimension 2` and `fix enforce2d`; our omega is LAMMPS's omega_z; base grains are type 2, excluded from
// time integration (nve/sphere on type 1 only) and from type 2-2 neighbour pairs.
//
// Contact law: pair_style gran/hooke/history kn kt gamma_n 0 mu 0 limit_damping, i.e. the same linear
// spring-dashpot, no tension (limit_damping), tangential spring with Coulomb cap, no tangential damping.
// Known differences, documented in docs/dem.md: LAMMPS's damping is m_eff gamma_n with one global gamma_n,
// set here for two mean grains (ours scales with sqrt(m_eff) per pair so that every pair has the same e);
// LAMMPS caps the tangential force with the total normal force (ours: the elastic part, as the paper).
// Masses: LAMMPS sets m = density (4/3) pi r^3 for atom_style sphere in 2D as well; the density written
// per atom reproduces our mass exactly; disks add the `disc` option of nve/sphere (I = m r^2 / 2).
#include <cstdint>
#include <string>

#include "dem/chute_scene.hpp"
#include "dem/dem_engine.hpp"

namespace wallforce::dem {

struct LammpsDeck {
  std::string data;   // read_data file
  std::string input;  // input script, reads `data_file_name`
};

/// mean_mass: the grain mass whose pair sets LAMMPS's global gamma_n.
LammpsDeck lammps_deck(const DemSetup& setup, const DemState& state, std::uint64_t steps, double mean_mass,
                       const std::string& data_file_name);

/// The deck's last lines replaced by a dump of the mobile grains every `every` steps in the columns that
/// lammps_dump_read needs (to dump.txt, sorted by id), then `run steps`.
std::string lammps_input_with_dump(const std::string& input, std::uint64_t every, std::uint64_t steps);

/// The deck of a periodic chute as built by chute_build (its initial state), running max_transient +
/// averaging_time and dumping every sample_interval: what `wallforce calibrate` exports with
/// calibrate.engine = "lammps". Reads the data file "chute.data".
LammpsDeck lammps_chute_deck(const ChuteCheckpoint& built);

/// Parses "Loop time of T on P procs for S steps with N atoms" from LAMMPS output; returns T or -1.
double lammps_loop_time(const std::string& log);

}  // namespace wallforce::dem
