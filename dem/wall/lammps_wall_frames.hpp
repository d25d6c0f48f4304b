#pragma once
// What a LAMMPS run of the wall scene's deck (lammps_wall_deck.hpp) writes, read back as the instants the
// wall scene measures, so that WallRunner::replay_*() puts them through the scene's own phases, steady tests
// and measures (issue 19, item 3). Streams only (the dem library opens no file); one dump reader
// (lammps_dump.hpp) for the atom and the local dumps. The files and their columns are lammps_wall_deck.hpp's:
//   frames.txt       every sample: id type x y radius mass vx vy omegaz (all atoms, sorted by id; type 2 = base)
//   pairs.txt        every sample: each pair within reach, its two atom ids, distance, and the force on the
//                    first atom (central part and tangential part, added here)
//   wall_grains.txt  every sample of the wall phase: the grains touching the wall, id and the wall's force on them
//   wall_force.txt   every force record of the wall phase: step, the mean force of the grains on the wall (x, y)
//   wall_contacts.txt  the same steps: the largest per-contact x force, their sum, the number of contacts
// A frame's grains are in atom-id order: base grains first (ids 1..base, as the deck's data file), then the
// flowing ones, as the channel engine orders them. Pair forces become our convention (neighbor_list.hpp,
// grid_fields.hpp): first < second by index, the force on the second grain, branch = second - first.
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "dem/dem_engine.hpp"
#include "dem/grain_shape.hpp"
#include "dem/grains.hpp"
#include "dem/lammps_dump.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/segment_wall.hpp"

namespace wallforce::dem {

/// One sampled instant of the run.
struct WallFrame {
  std::uint64_t timestep = 0;
  Grains grains;                      // fx, fz: the sum of the frame's pair forces (and the wall's, on flowing grains)
  std::vector<std::uint64_t> ids;     // atom id of each grain, increasing
  std::size_t base_grains = 0;        // [0, base_grains) are fixed
  NeighborList pairs;                 // touching pairs only
  PairForces forces;                  // of `pairs`
  std::vector<SegmentContactRecord> wall_contacts;  // force of each touching grain on the wall
};

/// One wall-force record: the interval's mean force of the grains on the wall and the record instant's contacts.
struct WallForceRecord {
  std::uint64_t timestep = 0;
  double fx = 0.0, fz = 0.0;          // N, mean over the interval ending at `timestep`
  double largest = 0.0, sum = 0.0;    // N, per-contact x forces at `timestep`
  double contacts = 0.0;
};

/// The deck's column names (lammps_wall_deck.hpp writes them; the reader checks them).
inline const char* const kLammpsWallFrameColumns = "id type x y radius mass vx vy omegaz";
inline const char* const kLammpsWallPairColumns = "c_ids[1] c_ids[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4] c_pf[5]";
inline const char* const kLammpsWallGrainColumns = "id f_wall[2] f_wall[3]";

/// Reads frames.txt, pairs.txt and wall_grains.txt in step. std::invalid_argument naming the file and the
/// line for anything malformed, a pair naming an atom the frame lacks, or files out of step.
class LammpsWallFrameReader {
 public:
  LammpsWallFrameReader(std::istream& frames, std::istream& pairs, std::istream& wall_grains, const std::string& folder,
                        GrainShape shape);
  /// The next sampled instant; false after the last.
  bool next(WallFrame& frame);

 private:
  LammpsDumpReader frames_, pairs_, wall_grains_;
  GrainShape shape_;
  LammpsDumpTable table_, pair_table_, wall_table_;
  bool wall_pending_ = false, wall_done_ = false;
};

/// The force records of wall_force.txt and wall_contacts.txt (LAMMPS `fix ave/time` files: '#' comments,
/// then one line per record), matched by step (wall_contacts.txt may hold a line more: the insertion step).
std::vector<WallForceRecord> lammps_wall_force_records(std::istream& wall_force, std::istream& wall_contacts,
                                                       const std::string& folder);

}  // namespace wallforce::dem
