#pragma once
// Reader and writer of LAMMPS text dumps of the flowing grains of a chute, as written by the deck that
// `wallforce calibrate` exports with calibrate.engine = "lammps":
//     dump frames mobile custom N dump.txt id x y radius mass vx vy omegaz
//     dump_modify frames sort id
// LAMMPS's (x, y) is our (x, z) (lammps_deck.hpp). Every frame becomes a Grains of flowing grains (none
// fixed), with the inertia of its shape (grain_shape.hpp), so that our own measuring code reads it as it
// reads our engine's state. The writer exists so that frames of our engine can be imported in tests.
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "dem/grain_shape.hpp"
#include "dem/grains.hpp"

namespace wallforce::dem {

struct LammpsDumpFrame {
  std::uint64_t timestep = 0;
  Grains grains;
};

/// The columns the reader needs, in any order (others are ignored).
inline const char* const kLammpsDumpColumns = "id x y radius mass vx vy omegaz";

/// Throws std::invalid_argument naming `source` and the line for a missing column, a truncated frame, a
/// value that is not a finite number, or no frame at all.
std::vector<LammpsDumpFrame> lammps_dump_read(std::istream& in, const std::string& source, GrainShape shape);

/// One frame in the reader's format (box bounds from the grains; only the flowing ones are written).
std::string lammps_dump_frame_text(std::uint64_t timestep, const Grains& grains, double length_x);

}  // namespace wallforce::dem
