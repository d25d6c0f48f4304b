#include "dem/lammps_dump.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace wallforce::dem {

LammpsDumpReader::LammpsDumpReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

bool LammpsDumpReader::line() {
  if (!std::getline(in_, text_)) return false;
  ++number_;
  return true;
}

void LammpsDumpReader::fail(const std::string& why) const { fail_at(number_, why); }

void LammpsDumpReader::fail_at(std::size_t line, const std::string& why) const {
  throw std::invalid_argument(fmt::format("LAMMPS dump '{}', line {}: {}", source_, line, why));
}

std::string LammpsDumpReader::require(const std::string& what) {
  if (!line()) fail(fmt::format("the file ends inside a frame (expected {})", what));
  return text_;
}

bool LammpsDumpReader::next(LammpsDumpTable& frame) {
  do {
    if (!line()) return false;
  } while (text_.find_first_not_of(" \t\r") == std::string::npos);
  if (text_.rfind("ITEM: TIMESTEP", 0) != 0) fail("expected 'ITEM: TIMESTEP', found '" + text_ + "'");
  const std::string timestep = require("the timestep");
  try {
    frame.timestep = std::stoull(timestep);
  } catch (const std::logic_error&) {
    fail("the timestep is not a number");
  }
  // Atom dumps count atoms, local dumps entries; the rest of the frame is the same.
  const std::string count_item = require("'ITEM: NUMBER OF ATOMS' or 'ITEM: NUMBER OF ENTRIES'");
  const bool local = count_item.rfind("ITEM: NUMBER OF ENTRIES", 0) == 0;
  if (!local && count_item.rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
    fail("expected 'ITEM: NUMBER OF ATOMS' or 'ITEM: NUMBER OF ENTRIES'");
  std::size_t rows = 0;
  const std::string count = require(local ? "the entry count" : "the atom count");
  try {
    rows = std::stoull(count);
  } catch (const std::logic_error&) {
    fail(local ? "the entry count is not a number" : "the atom count is not a number");
  }
  if (require("'ITEM: BOX BOUNDS'").rfind("ITEM: BOX BOUNDS", 0) != 0) fail("expected 'ITEM: BOX BOUNDS'");
  for (int k = 0; k < 3; ++k) require("a box bound");
  const std::string item = local ? "ITEM: ENTRIES" : "ITEM: ATOMS";
  if (require("'" + item + "'").rfind(item, 0) != 0) fail("expected '" + item + "'");
  header_line_ = number_;
  frame.columns.clear();
  {
    std::istringstream words(text_.substr(item.size()));
    for (std::string w; words >> w;) frame.columns.push_back(w);
  }
  if (frame.columns.empty()) fail("the header names no column");
  const std::size_t width = frame.columns.size();
  frame.values.assign(rows * width, 0.0);
  for (std::size_t k = 0; k < rows; ++k) {
    std::istringstream words(require(fmt::format("{} {} of {}", local ? "entry" : "atom", k + 1, rows)));
    std::size_t c = 0;
    for (std::string w; c < width && words >> w; ++c) {
      double v = 0.0;
      try {
        v = std::stod(w);
      } catch (const std::logic_error&) {
        fail("'" + w + "' is not a number");
      }
      if (!std::isfinite(v)) fail("value '" + w + "' is not finite");
      frame.values[k * width + c] = v;
    }
    if (c < width) fail(fmt::format("{} values on {} line, the header names {}", c, local ? "an entry" : "an atom", width));
  }
  return true;
}

int LammpsDumpReader::column(const LammpsDumpTable& frame, const std::string& name, const std::string& hint,
                             bool optional) const {
  const auto it = std::find(frame.columns.begin(), frame.columns.end(), name);
  if (it != frame.columns.end()) return static_cast<int>(it - frame.columns.begin());
  if (optional) return -1;
  fail_at(header_line_, fmt::format("column '{}' missing; the deck must dump `{}`", name, hint));
}

Grains lammps_dump_grains(const LammpsDumpTable& frame, const LammpsDumpReader& reader, GrainShape shape,
                          std::vector<std::uint64_t>* ids) {
  enum Column { kId, kX, kY, kRadius, kMass, kVx, kVy, kOmega, kColumns };
  static const std::array<const char*, kColumns> names = {"id", "x", "y", "radius", "mass", "vx", "vy", "omegaz"};
  std::array<int, kColumns> at{};
  for (int c = 0; c < kColumns; ++c) at[c] = reader.column(frame, names[c], kLammpsDumpColumns);
  const int type = reader.column(frame, "type", "", true);
  Grains g;
  if (ids) ids->clear();
  for (std::size_t k = 0; k < frame.rows(); ++k) {
    const double radius = frame.at(k, at[kRadius]), mass = frame.at(k, at[kMass]);
    if (radius <= 0.0 || mass <= 0.0)
      reader.fail(fmt::format("frame of timestep {}, atom row {}: radius and mass must be positive", frame.timestep, k + 1));
    const bool fixed = type >= 0 && frame.at(k, type) == 2.0;
    const std::size_t i = g.add(frame.at(k, at[kX]), frame.at(k, at[kY]), radius, mass,
                                grain_inertia(mass, 2.0 * radius, shape), fixed);
    if (!fixed) {
      g.vx[i] = frame.at(k, at[kVx]);
      g.vz[i] = frame.at(k, at[kVy]);
      g.omega[i] = frame.at(k, at[kOmega]);
    }
    if (ids) ids->push_back(static_cast<std::uint64_t>(frame.at(k, at[kId])));
  }
  return g;
}

std::vector<LammpsDumpFrame> lammps_dump_read(std::istream& in, const std::string& source, GrainShape shape) {
  LammpsDumpReader reader(in, source);
  std::vector<LammpsDumpFrame> frames;
  for (LammpsDumpTable table; reader.next(table);)
    frames.push_back({table.timestep, lammps_dump_grains(table, reader, shape)});
  if (frames.empty()) throw std::invalid_argument("LAMMPS dump '" + source + "' holds no frame");
  return frames;
}

std::string lammps_dump_frame_text(std::uint64_t timestep, const Grains& g, double length_x) {
  std::size_t flowing = 0;
  double z_lo = 0.0, z_hi = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    z_lo = flowing == 0 ? g.z[i] : std::min(z_lo, g.z[i]);
    z_hi = flowing == 0 ? g.z[i] : std::max(z_hi, g.z[i]);
    ++flowing;
  }
  std::string out = fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp fm pp\n", timestep,
                                flowing);
  out += fmt::format("0 {:.17g}\n{:.17g} {:.17g}\n-1 1\nITEM: ATOMS {}\n", length_x, z_lo, z_hi, kLammpsDumpColumns);
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (g.fixed[i]) continue;
    out += fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, g.x[i], g.z[i],
                       g.radius[i], g.mass[i], g.vx[i], g.vz[i], g.omega[i]);
  }
  return out;
}

}  // namespace wallforce::dem
