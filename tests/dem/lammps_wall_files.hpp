#pragma once
// A run of our own wall scene written in the files a LAMMPS run of the wall deck writes
// (dem/wall/lammps_wall_frames.hpp), sample by sample through WallRunner's sample observer: the reference
// the replay is checked against (tests/dem/test_dem_lammps_wall_import.cpp, tests/cli). Ids are indices + 1
// (increasing, the base first); the force on a pair's first atom is minus ours on the second, all of it in
// the central column (the reader adds the tangential one).
#include <cmath>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "dem/wall/lammps_wall_frames.hpp"
#include "dem/wall/wall_runner.hpp"

namespace wallforce::dem::test {

inline const std::string kLammpsBox = "ITEM: BOX BOUNDS ff fm pp\n0 1\n0 1\n-1 1\n";

struct LammpsWallFiles {
  std::ostringstream frames, pairs, wall_grains, wall_force, wall_contacts;
  void add(const WallSampleView& v) {
    const Grains& g = v.grains;
    frames << fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n{}ITEM: ATOMS {}\n", v.step, g.size(), kLammpsBox,
                          kLammpsWallFrameColumns);
    for (std::size_t i = 0; i < g.size(); ++i)
      frames << fmt::format("{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, g.fixed[i] ? 2 : 1,
                            g.x[i], g.z[i], g.radius[i], g.mass[i], g.vx[i], g.vz[i], g.omega[i]);
    std::string rows;
    std::size_t n = 0;
    if (v.pairs_current) {
      for (std::size_t p = 0; p < v.neighbors.pair_count(); ++p) {
        if (!v.pairs.touching[p]) continue;
        rows += fmt::format("{} {} {:.17g} {:.17g} {:.17g} 0 0\n", v.neighbors.first[p] + 1, v.neighbors.second[p] + 1,
                            std::hypot(v.pairs.branch_x[p], v.pairs.branch_z[p]), -v.pairs.fx[p], -v.pairs.fz[p]);
        ++n;
      }
    }
    pairs << fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ENTRIES\n{}\n{}ITEM: ENTRIES {}\n{}", v.step, n, kLammpsBox,
                         kLammpsWallPairColumns, rows);
    if (!v.wall_contacts) return;
    wall_grains << fmt::format("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n{}ITEM: ATOMS {}\n", v.step,
                               v.wall_contacts->size(), kLammpsBox, kLammpsWallGrainColumns);
    for (const SegmentContactRecord& c : *v.wall_contacts)
      wall_grains << fmt::format("{} {:.17g} {:.17g}\n", c.grain + 1, -c.force_x, -c.force_z);
  }
  void add_records(const WallSeries& s, double dt, double thickness) {
    wall_force << "# Time-averaged data for fix wall_force\n# TimeStep c_wall_force[1] c_wall_force[2]\n";
    wall_contacts << "# Time-averaged data for fix wall_contacts\n# TimeStep v_largest v_sum v_contacts\n";
    for (std::size_t k = 0; k < s.time.size(); ++k) {
      const long long step = std::llround(s.time[k] / dt);
      wall_force << fmt::format("{} {:.17g} {:.17g}\n", step, s.normal[k] * thickness, s.tangential[k] * thickness);
      wall_contacts << fmt::format("{} {:.17g} {} {:.17g}\n", step, s.max_ratio[k], s.max_ratio[k] > 0.0 ? 1 : 0,
                                   s.contacts[k]);
    }
  }
};

}  // namespace wallforce::dem::test
