#include "dem/wall/lammps_wall_frames.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace wallforce::dem {
namespace {

// The row of an atom id in a frame whose ids increase; npos if absent.
std::size_t row_of(const std::vector<std::uint64_t>& ids, double id) {
  const auto key = static_cast<std::uint64_t>(id);
  const auto it = std::lower_bound(ids.begin(), ids.end(), key);
  return it != ids.end() && *it == key ? static_cast<std::size_t>(it - ids.begin()) : std::string::npos;
}

}  // namespace

LammpsWallFrameReader::LammpsWallFrameReader(std::istream& frames, std::istream& pairs, std::istream& wall_grains,
                                             const std::string& folder, GrainShape shape)
    : frames_(frames, folder + "/frames.txt"),
      pairs_(pairs, folder + "/pairs.txt"),
      wall_grains_(wall_grains, folder + "/wall_grains.txt"),
      shape_(shape) {}

bool LammpsWallFrameReader::next(WallFrame& f) {
  if (!frames_.next(table_)) return false;
  f.timestep = table_.timestep;
  f.grains = lammps_dump_grains(table_, frames_, shape_, &f.ids);
  if (!std::is_sorted(f.ids.begin(), f.ids.end()) || std::adjacent_find(f.ids.begin(), f.ids.end()) != f.ids.end())
    frames_.fail(fmt::format("frame of timestep {}: atom ids not increasing (the deck sorts the dump by id)", f.timestep));
  Grains& g = f.grains;
  f.base_grains = static_cast<std::size_t>(std::find(g.fixed.begin(), g.fixed.end(), 0) - g.fixed.begin());
  if (std::find(g.fixed.begin() + static_cast<long>(f.base_grains), g.fixed.end(), 1) != g.fixed.end())
    frames_.fail(fmt::format("frame of timestep {}: a base grain (type 2) after a flowing one; the data file "
                             "numbers the base first", f.timestep));

  if (!pairs_.next(pair_table_) || pair_table_.timestep != f.timestep)
    pairs_.fail(fmt::format("no pair frame of timestep {} (the pairs must be dumped with the frames)", f.timestep));
  int col[7];
  {
    std::istringstream names(kLammpsWallPairColumns);
    std::string name;
    for (int& c : col) names >> name, c = pairs_.column(pair_table_, name, kLammpsWallPairColumns);
  }
  NeighborList& nl = f.pairs;
  PairForces& pf = f.forces;
  nl = NeighborList{};
  pf = PairForces{};
  for (std::size_t k = 0; k < pair_table_.rows(); ++k) {
    const std::size_t a = row_of(f.ids, pair_table_.at(k, col[0])), b = row_of(f.ids, pair_table_.at(k, col[1]));
    if (a == std::string::npos || b == std::string::npos || a == b)
      pairs_.fail(fmt::format("pair frame of timestep {}, entry {}: atom ids {:.0f}, {:.0f} are not two atoms of the "
                              "frame", f.timestep, k + 1, pair_table_.at(k, col[0]), pair_table_.at(k, col[1])));
    // pair/local lists every pair within the neighbour cutoff; the touching ones carry a force.
    if (!(pair_table_.at(k, col[2]) < g.radius[a] + g.radius[b])) continue;
    const double f1x = pair_table_.at(k, col[3]) + pair_table_.at(k, col[5]);
    const double f1z = pair_table_.at(k, col[4]) + pair_table_.at(k, col[6]);
    const std::size_t first = std::min(a, b), second = std::max(a, b);
    const double sign = second == a ? 1.0 : -1.0;  // the force on the second grain
    nl.first.push_back(static_cast<std::uint32_t>(first));
    nl.second.push_back(static_cast<std::uint32_t>(second));
    pf.fx.push_back(sign * f1x);
    pf.fz.push_back(sign * f1z);
    pf.branch_x.push_back(g.x[second] - g.x[first]);
    pf.branch_z.push_back(g.z[second] - g.z[first]);
    pf.touching.push_back(1);
    g.fx[second] += sign * f1x, g.fz[second] += sign * f1z;
    g.fx[first] -= sign * f1x, g.fz[first] -= sign * f1z;
  }
  nl.spring.assign(nl.first.size(), 0.0);

  // wall_grains.txt begins with the wall phase; its frames share the samples' steps.
  f.wall_contacts.clear();
  if (!wall_pending_ && !wall_done_) {
    wall_pending_ = wall_grains_.next(wall_table_);
    wall_done_ = !wall_pending_;
  }
  if (wall_pending_ && wall_table_.timestep < f.timestep)
    wall_grains_.fail(fmt::format("wall-contact frame of timestep {} has no atom frame", wall_table_.timestep));
  if (wall_pending_ && wall_table_.timestep == f.timestep) {
    int wc[3];
    std::istringstream names(kLammpsWallGrainColumns);
    std::string name;
    for (int& c : wc) names >> name, c = wall_grains_.column(wall_table_, name, kLammpsWallGrainColumns);
    for (std::size_t k = 0; k < wall_table_.rows(); ++k) {
      const std::size_t i = row_of(f.ids, wall_table_.at(k, wc[0]));
      if (i == std::string::npos || i < f.base_grains)
        wall_grains_.fail(fmt::format("wall-contact frame of timestep {}, atom {:.0f}: not a flowing grain of the frame",
                                      f.timestep, wall_table_.at(k, wc[0])));
      const double fx = wall_table_.at(k, wc[1]), fz = wall_table_.at(k, wc[2]);
      SegmentContactRecord c;
      c.grain = static_cast<std::uint32_t>(i);
      c.force_x = -fx;  // the grain's force on the wall
      c.force_z = -fz;
      c.normal = std::hypot(fx, fz);
      f.wall_contacts.push_back(c);
      g.fx[i] += fx, g.fz[i] += fz;
    }
    wall_pending_ = false;
  }
  return true;
}

std::vector<WallForceRecord> lammps_wall_force_records(std::istream& wall_force, std::istream& wall_contacts,
                                                       const std::string& folder) {
  // `fix ave/time` files: comment lines, then "step value ..." per record.
  auto read = [](std::istream& in, const std::string& source, std::size_t values) {
    std::vector<std::vector<double>> rows;
    std::string text;
    for (std::size_t line = 1; std::getline(in, text); ++line) {
      const std::size_t at = text.find_first_not_of(" \t\r");
      if (at == std::string::npos || text[at] == '#') continue;
      std::istringstream words(text);
      std::vector<double> row;
      for (std::string w; words >> w;) {
        double v = 0.0;
        try {
          v = std::stod(w);
        } catch (const std::logic_error&) {
          throw std::invalid_argument(fmt::format("LAMMPS output '{}', line {}: '{}' is not a number", source, line, w));
        }
        if (!std::isfinite(v))
          throw std::invalid_argument(fmt::format("LAMMPS output '{}', line {}: value '{}' is not finite", source, line, w));
        row.push_back(v);
      }
      if (row.size() != values + 1)
        throw std::invalid_argument(fmt::format("LAMMPS output '{}', line {}: {} values, expected the step and {}",
                                                source, line, row.size(), values));
      if (!rows.empty() && !(row[0] > rows.back()[0]))
        throw std::invalid_argument(fmt::format("LAMMPS output '{}', line {}: steps not increasing", source, line));
      rows.push_back(std::move(row));
    }
    return rows;
  };
  const auto force = read(wall_force, folder + "/wall_force.txt", 2);
  const auto contacts = read(wall_contacts, folder + "/wall_contacts.txt", 3);
  // The contacts are sampled at the same steps; `fix ave/time` with Nevery = Nfreq also writes the run's first
  // step (the insertion), which closes no force interval.
  std::vector<WallForceRecord> out(force.size());
  std::size_t c = 0;
  for (std::size_t k = 0; k < force.size(); ++k) {
    while (c < contacts.size() && contacts[c][0] < force[k][0]) ++c;
    if (c == contacts.size() || contacts[c][0] != force[k][0])
      throw std::invalid_argument(fmt::format("LAMMPS output '{}': the force record of step {:.0f} (wall_force.txt) has "
                                              "no line in wall_contacts.txt; a run that stopped early? Rerun the deck",
                                              folder, force[k][0]));
    out[k] = {static_cast<std::uint64_t>(force[k][0]), force[k][1], force[k][2], contacts[c][1], contacts[c][2],
              contacts[c][3]};
  }
  return out;
}

}  // namespace wallforce::dem
