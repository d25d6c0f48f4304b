#pragma once
// Export of an engine set-up and state as a LAMMPS input deck (text only; the caller writes the files),
// for the benchmark and the cross-code check. Mapping: our (x, z) plane is LAMMPS's (x, y) with
// `dimension 2` and `fix enforce2d`; our omega is LAMMPS's omega_z; base grains are type 2, excluded from
// time integration (nve/sphere on type 1 only) and from type 2-2 neighbour pairs.
//
// Contact law (default LammpsContactStyle::granular_tsuji): `pair_style granular` with
// `hooke kn e' tangential linear_history kt 0 mu damping tsuji limit_damping` and `fix freeze` on the base:
// the same linear spring-dashpot, no tension (limit_damping), tangential spring with Coulomb cap, no
// tangential damping. Tsuji damping is eta_n = alpha(e') sqrt(m_eff kn) per pair; e' is chosen so that
// alpha(e') = 2 zeta, which is exactly our Cn = 2 zeta sqrt(kn m_eff) for every pair, whatever its masses;
// fix freeze makes LAMMPS take m_eff = the mobile grain's mass against a base grain, as ours (base grains
// of infinite mass). Frozen base grains are still not integrated and are still excluded from 2-2 pairs.
// LammpsContactStyle::hooke_history (the deck before 2026-12-15; the benchmark's throughput reference):
// pair_style gran/hooke/history kn kt gamma_n 0 mu 0 limit_damping with one global gamma_n, set for two
// mean grains, and a finite base-grain mass: LAMMPS's m_eff against the base is then m m_b / (m + m_b), and
// the base contacts are under-damped (e = 0.60 instead of 0.50 for mean grains, measured; docs/dem.md).
// Difference left in both styles: LAMMPS caps the tangential force with the total normal force (ours: the
// elastic part, as the paper, unless dem.coulomb_normal = "total", ContactTargets::coulomb_normal).
// Masses: LAMMPS sets m = density (4/3) pi r^3 for atom_style sphere in 2D as well; the density written
// per atom reproduces our mass exactly; disks add the `disc` option of nve/sphere (I = m r^2 / 2).
#include <array>
#include <cstdint>
#include <string>

#include "dem/chute_scene.hpp"
#include "dem/dem_engine.hpp"

namespace wallforce::dem {

struct LammpsDeck {
  std::string data;   // read_data file
  std::string input;  // input script, reads `data_file_name`
};

enum class LammpsContactStyle {
  granular_tsuji,  // pair_style granular, tsuji damping, base frozen: our normal damping for every pair
  hooke_history,   // pair_style gran/hooke/history, one global gamma_n: faster, base contacts under-damped
};

/// mean_mass: the grain mass whose pair sets LAMMPS's global gamma_n (hooke_history only).
LammpsDeck lammps_deck(const DemSetup& setup, const DemState& state, std::uint64_t steps, double mean_mass,
                       const std::string& data_file_name,
                       LammpsContactStyle style = LammpsContactStyle::granular_tsuji);

// Pieces of a deck, shared by the chute deck and the wall deck (dem/wall/lammps_wall_deck.hpp).

/// The pair granular model text of our contact law, for `pair_coeff * *` and for fix wall/gran (a wall is an
/// infinitely heavy partner there, as ours): `hooke kn e' tangential linear_history kt 0 mu damping tsuji
/// limit_damping` (e' = lammps_tsuji_restitution(2 zeta); zeta = 0: `hooke kn 0 ... damping mass_velocity`).
std::string lammps_granular_model(const ContactLaw& law);
/// A read_data file: atom i + 1 of type 2 if fixed else 1, diameter, per-atom density that gives our mass
/// (m = density 4/3 pi r^3), our (x, z) as LAMMPS (x, y); velocities and omega_z. z extent +- r_max.
std::string lammps_data_file(const Grains& grains, std::array<double, 2> x_range, std::array<double, 2> z_range,
                             int atom_types);
/// units si, dimension 2, atom_style sphere, the boundary given, read_data, groups mobile (type 1), base (2).
std::string lammps_read_grains(const std::string& boundary, const std::string& data_file_name);
/// Neighbour skin, every-step check, no 2-2 pairs, time step.
std::string lammps_neighbors_and_step(const DemSetup& setup);
/// nve/sphere on mobile (disc for disks), enforce2d, gravity on mobile.
std::string lammps_motion_fixes(const DemSetup& setup);

/// The Tsuji et al. (1992) fit that pair granular's `damping tsuji` applies to its restitution argument e:
/// eta_n = alpha(e) sqrt(m_eff kn). Decreasing on [0, 1] from 1.2728 to 3e-4.
double lammps_tsuji_alpha(double e);
/// Its inverse on [0, 1]: the e' to write for a wanted alpha = 2 zeta; std::invalid_argument outside
/// [alpha(1), alpha(0)].
double lammps_tsuji_restitution(double alpha);

/// The deck's last lines replaced by a dump of the mobile grains every `every` steps in the columns that
/// lammps_dump_read needs (to dump.txt, sorted by id), then `run steps`.
std::string lammps_input_with_dump(const std::string& input, std::uint64_t every, std::uint64_t steps);

/// The deck of a periodic chute as built by chute_build (its initial state), running max_transient +
/// averaging_time and dumping every sample_interval: what `wallforce calibrate` exports with
/// calibrate.engine = "lammps". Reads the data file "chute.data".
LammpsDeck lammps_chute_deck(const ChuteCheckpoint& built);

/// Parses "Loop time of T on P procs for S steps with N atoms" from LAMMPS output; returns T or -1.
double lammps_loop_time(const std::string& log);
/// The sum of every run's "Loop time" in the output (0 without one): a deck of many runs, as the wall deck's.
double lammps_total_loop_time(const std::string& log);

}  // namespace wallforce::dem
