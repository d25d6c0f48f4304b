#pragma once
// Reader and writer of LAMMPS text dumps. One reader (LammpsDumpReader) for both kinds a deck writes:
// `dump custom` (per atom: ITEM: NUMBER OF ATOMS / ITEM: ATOMS cols) and `dump local` (per pair or contact:
// ITEM: NUMBER OF ENTRIES / ITEM: ENTRIES cols); it yields each frame as a table of finite numbers, and the
// callers turn tables into what they measure. The chute's frames, as written by the deck that
// `wallforce calibrate` exports with calibrate.engine = "lammps":
//     dump frames mobile custom N dump.txt id x y radius mass vx vy omegaz
//     dump_modify frames sort id
// LAMMPS's (x, y) is our (x, z) (lammps_deck.hpp). lammps_dump_read turns every frame into a Grains of
// flowing grains (none fixed, unless a `type` column says 2: a base grain), with the inertia of its shape
// (grain_shape.hpp), so that our own measuring code reads it as it reads our engine's state. The writer
// exists so that frames of our engine can be imported in tests.
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "dem/grain_shape.hpp"
#include "dem/grains.hpp"

namespace wallforce::dem {

/// One frame of a dump: its timestep and one row of values per atom or entry, in the header's column order.
struct LammpsDumpTable {
  std::uint64_t timestep = 0;
  std::vector<std::string> columns;
  std::vector<double> values;  // row-major: rows() x columns.size()
  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  double at(std::size_t row, int column) const { return values[row * columns.size() + static_cast<std::size_t>(column)]; }
};

/// Reads a dump frame by frame (a large run's dump never needs to be in memory at once). Every message
/// names the source and the line: a truncated frame, a header out of order, a value that is not a finite
/// number, a row with too few values.
class LammpsDumpReader {
 public:
  LammpsDumpReader(std::istream& in, std::string source);
  /// The next frame; false at the end of the dump.
  bool next(LammpsDumpTable& frame);
  /// The position of a column of the last frame read; std::invalid_argument naming its header's line and
  /// `hint` (what the deck must dump) if it is missing. -1 for a missing column when `optional`.
  int column(const LammpsDumpTable& frame, const std::string& name, const std::string& hint, bool optional = false) const;
  /// Throws std::invalid_argument naming the source and the current line (fail_at: a given line).
  [[noreturn]] void fail(const std::string& why) const;
  [[noreturn]] void fail_at(std::size_t line, const std::string& why) const;
  const std::string& source() const { return source_; }

 private:
  bool line();
  std::string require(const std::string& what);
  std::istream& in_;
  std::string source_;
  std::size_t number_ = 0, header_line_ = 0;  // the current line, the last frame's column header
  std::string text_;
};

struct LammpsDumpFrame {
  std::uint64_t timestep = 0;
  Grains grains;
};

/// The columns the chute reader needs, in any order (others are ignored).
inline const char* const kLammpsDumpColumns = "id x y radius mass vx vy omegaz";

/// The grains of one atom frame (columns kLammpsDumpColumns; an optional `type` column, 2 = a fixed base
/// grain), in the frame's row order. `ids` (if given) receives each grain's atom id.
Grains lammps_dump_grains(const LammpsDumpTable& frame, const LammpsDumpReader& reader, GrainShape shape,
                          std::vector<std::uint64_t>* ids = nullptr);

/// Every frame of a chute dump. Throws std::invalid_argument naming `source` and the line for a missing
/// column, a truncated frame, a value that is not a finite number, or no frame at all.
std::vector<LammpsDumpFrame> lammps_dump_read(std::istream& in, const std::string& source, GrainShape shape);

/// One frame in the reader's format (box bounds from the grains; only the flowing ones are written).
std::string lammps_dump_frame_text(std::uint64_t timestep, const Grains& grains, double length_x);

}  // namespace wallforce::dem
