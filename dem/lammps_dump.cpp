#include "dem/lammps_dump.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace wallforce::dem {
namespace {

enum Column { kId, kX, kY, kRadius, kMass, kVx, kVy, kOmega, kColumns };
const std::array<const char*, kColumns> kNames = {"id", "x", "y", "radius", "mass", "vx", "vy", "omegaz"};

struct LineReader {
  std::istream& in;
  const std::string& source;
  std::size_t number = 0;
  std::string text;
  bool next() {
    if (!std::getline(in, text)) return false;
    ++number;
    return true;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument(fmt::format("LAMMPS dump '{}', line {}: {}", source, number, why));
  }
  std::string require(const std::string& what) {
    if (!next()) fail(fmt::format("the file ends inside a frame (expected {})", what));
    return text;
  }
};

std::array<int, kColumns> column_positions(LineReader& r) {
  std::istringstream words(r.text.substr(std::string("ITEM: ATOMS").size()));
  std::vector<std::string> names;
  for (std::string w; words >> w;) names.push_back(w);
  std::array<int, kColumns> at{};
  for (int c = 0; c < kColumns; ++c) {
    const auto it = std::find(names.begin(), names.end(), kNames[c]);
    if (it == names.end())
      r.fail(fmt::format("column '{}' missing; the deck must dump `{}`", kNames[c], kLammpsDumpColumns));
    at[c] = static_cast<int>(it - names.begin());
  }
  return at;
}

}  // namespace

std::vector<LammpsDumpFrame> lammps_dump_read(std::istream& in, const std::string& source, GrainShape shape) {
  LineReader r{in, source};
  std::vector<LammpsDumpFrame> frames;
  while (r.next()) {
    if (r.text.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (r.text.rfind("ITEM: TIMESTEP", 0) != 0) r.fail("expected 'ITEM: TIMESTEP', found '" + r.text + "'");
    LammpsDumpFrame frame;
    const std::string timestep = r.require("the timestep");
    try {
      frame.timestep = std::stoull(timestep);
    } catch (const std::logic_error&) {
      r.fail("the timestep is not a number");
    }
    if (r.require("'ITEM: NUMBER OF ATOMS'").rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      r.fail("expected 'ITEM: NUMBER OF ATOMS'");
    std::size_t atoms = 0;
    const std::string count = r.require("the atom count");
    try {
      atoms = std::stoull(count);
    } catch (const std::logic_error&) {
      r.fail("the atom count is not a number");
    }
    if (r.require("'ITEM: BOX BOUNDS'").rfind("ITEM: BOX BOUNDS", 0) != 0) r.fail("expected 'ITEM: BOX BOUNDS'");
    for (int k = 0; k < 3; ++k) r.require("a box bound");
    if (r.require("'ITEM: ATOMS'").rfind("ITEM: ATOMS", 0) != 0) r.fail("expected 'ITEM: ATOMS'");
    const std::array<int, kColumns> at = column_positions(r);
    const int needed = *std::max_element(at.begin(), at.end()) + 1;
    for (std::size_t k = 0; k < atoms; ++k) {
      std::istringstream words(r.require(fmt::format("atom {} of {}", k + 1, atoms)));
      std::vector<double> v;
      for (std::string w; words >> w;) {
        try {
          v.push_back(std::stod(w));
        } catch (const std::logic_error&) {
          r.fail("'" + w + "' is not a number");
        }
        if (!std::isfinite(v.back())) r.fail("value '" + w + "' is not finite");
      }
      if (static_cast<int>(v.size()) < needed)
        r.fail(fmt::format("{} values on an atom line, the header names at least {}", v.size(), needed));
      const double radius = v[at[kRadius]], mass = v[at[kMass]];
      if (radius <= 0.0 || mass <= 0.0) r.fail("radius and mass must be positive");
      const std::size_t i = frame.grains.add(v[at[kX]], v[at[kY]], radius, mass,
                                             grain_inertia(mass, 2.0 * radius, shape), false);
      frame.grains.vx[i] = v[at[kVx]];
      frame.grains.vz[i] = v[at[kVy]];
      frame.grains.omega[i] = v[at[kOmega]];
    }
    frames.push_back(std::move(frame));
  }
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
