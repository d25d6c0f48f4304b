// The LAMMPS deck of the reservoir-fed wall scene run by LAMMPS (skipped when `lmp` is not on PATH): the tiny
// reservoir scene with 20 ms phases, one rank, about 10 s. Every output file of dem/wall/lammps_wall_deck.hpp
// is written and parses in its documented columns.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/wall/lammps_wall_deck.hpp"
#include "tests/dem/tiny_wall_config.hpp"

using namespace wallforce::dem;

namespace {

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

// Rows of numbers of a fix ave/time file (lines not starting with '#').
std::vector<std::vector<double>> table_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::vector<double> values;
    for (double v; row >> v;) values.push_back(v);
    rows.push_back(values);
  }
  return rows;
}

// Timestep and the column count of every entry line of a LAMMPS text dump (custom or local).
struct DumpFrame {
  long step = -1;
  std::size_t rows = 0;
  std::vector<std::size_t> columns;
  std::vector<long> first;  // first column (the id in frames.txt)
};

std::vector<DumpFrame> dump_frames(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<DumpFrame> frames;
  std::string line;
  bool entries = false;
  while (std::getline(in, line)) {
    if (line == "ITEM: TIMESTEP") {
      std::getline(in, line);
      frames.push_back({std::stol(line), 0, {}, {}});
      entries = false;
    } else if (line.rfind("ITEM: ATOMS", 0) == 0 || line.rfind("ITEM: ENTRIES", 0) == 0) {
      entries = true;
    } else if (line.rfind("ITEM:", 0) == 0) {
      entries = false;
    } else if (entries && !frames.empty()) {
      std::istringstream row(line);
      std::size_t n = 0;
      for (double v; row >> v;) {
        if (n == 0) frames.back().first.push_back(static_cast<long>(v));
        ++n;
      }
      frames.back().columns.push_back(n);
      ++frames.back().rows;
    }
  }
  return frames;
}

// Rows of every frame of a LAMMPS text dump, by timestep.
std::map<long, std::vector<std::vector<double>>> dump_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::map<long, std::vector<std::vector<double>>> frames;
  long step = -1;
  bool entries = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "ITEM: TIMESTEP") {
      std::getline(in, line);
      step = std::stol(line);
      entries = false;
    } else if (line.rfind("ITEM: ATOMS", 0) == 0 || line.rfind("ITEM: ENTRIES", 0) == 0) {
      entries = true;
    } else if (line.rfind("ITEM:", 0) == 0) {
      entries = false;
    } else if (entries) {
      std::istringstream row(line);
      std::vector<double> values;
      for (double v; row >> v;) values.push_back(v);
      frames[step].push_back(values);
    }
  }
  return frames;
}

// Three grains with the deck's model text: base grain 1 (frozen), grain 2 on it, grain 3 touching grain 2 only.
// pairs.txt as the wall deck dumps it, the dumped forces of every grain and fix freeze's force on grain 1.
std::string three_grain_input(const ContactLaw& law) {
  std::string in = "units si\ndimension 2\natom_style sphere\natom_modify map array\nboundary f fm p\n";
  in += "comm_modify vel yes\nregion box block 0 0.01 -0.005 0.01 -0.001 0.001\ncreate_box 2 box\n";
  in += "create_atoms 2 single 0.003 0.0 0\ncreate_atoms 1 single 0.0035 0.0008 0\n";
  in += "create_atoms 1 single 0.0044 0.0012 0\nset atom * diameter 0.001 density 2450\n";
  in += "set atom 2 vx 0.1 vy -0.05 omega 0 0 30\nset atom 3 vx -0.2 vy -0.1\n";
  in += "group mobile type 1\ngroup base type 2\npair_style granular\n";
  in += "pair_coeff * * " + lammps_granular_model(law) + "\n";
  in += "neighbor 0.0002 bin\nneigh_modify delay 0 every 1 check yes exclude type 2 2\ntimestep 4e-6\n";
  in += "fix freeze base freeze\nfix integrate mobile nve/sphere\nfix plane all enforce2d\n";
  in += "compute pf all pair/local dist fx fy p1 p2 cutoff radius\n";
  in += "compute ids all property/local patom1 patom2 cutoff radius\n";
  in += "dump pairs all local 1 pairs.txt c_ids[1] c_ids[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4] c_pf[5]\n";
  in += "dump_modify pairs format float %.17g\n";
  in += "dump forces all custom 1 forces.txt id fx fy\ndump_modify forces sort id format float %.17g\n";
  in += "variable ffx equal f_freeze[1]\nvariable ffy equal f_freeze[2]\n";
  in += "fix freeze_out all print 1 \"$(step) $(v_ffx:%.17g) $(v_ffy:%.17g)\" file freeze.txt screen no\n";
  return in + "run 5\n";  // both contacts last at least 5 steps
}

}  // namespace

// What pairs.txt's columns mean (dem/wall/lammps_wall_deck.hpp): fx + p1, fy + p2 is the total force on
// atom 1 of the row. Exact without damping; with damping pair/local re-evaluates the dashpot at the
// full-step velocities after the step, so the rows differ from the force the step applied by a few percent.
// At step 0 (setup, the same velocities) the normal part is our contact_force's N, Cn included.
TEST(LammpsWallDeckLong, PairRowsAreTheTotalForceOnTheirFirstGrain) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH";
  for (const bool damped : {false, true}) {
    ContactLaw law;
    law.kn = 1.0e4;
    law.kt = 5.0e3;
    law.mu = 0.5;
    law.zeta = damped ? 0.2 : 0.0;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("wallforce_pair_rows_" + std::to_string(::getpid()) + (damped ? "_d" : ""));
    std::filesystem::create_directories(dir);
    write(dir / "in.pairs", three_grain_input(law));
    const std::string command = "cd '" + dir.string() + "' && lmp -in in.pairs -log none > lmp.out 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << "lmp failed; see " << dir;
    const auto pairs = dump_rows(dir / "pairs.txt");
    const auto forces = dump_rows(dir / "forces.txt");
    std::map<long, std::vector<double>> freeze;
    for (const auto& r : table_rows(dir / "freeze.txt")) freeze[static_cast<long>(r[0])] = r;
    const double tol = damped ? 0.1 : 1e-12;  // measured: up to 7 % with zeta = 0.2
    std::size_t checked = 0;
    for (long step = 1; step <= 5; ++step) {
      ASSERT_EQ(pairs.at(step).size(), 2u) << step;
      for (const auto& row : pairs.at(step)) {
        const double fx = row[3] + row[5], fy = row[4] + row[6];
        const double scale = std::hypot(fx, fy);
        if (row[0] == 1 && row[1] == 2) {  // on the frozen base grain: fix freeze's force
          EXPECT_NEAR(fx, freeze.at(step)[1], tol * scale) << "step " << step << " damped " << damped;
          EXPECT_NEAR(fy, freeze.at(step)[2], tol * scale) << "step " << step << " damped " << damped;
        } else {  // (2, 3): grain 3 touches grain 2 only and receives the opposite force
          ASSERT_TRUE(row[0] == 2 && row[1] == 3);
          EXPECT_NEAR(fx, -forces.at(step)[2][1], tol * scale) << "step " << step << " damped " << damped;
          EXPECT_NEAR(fy, -forces.at(step)[2][2], tol * scale) << "step " << step << " damped " << damped;
        }
        ++checked;
      }
    }
    EXPECT_EQ(checked, 10u);
    // Step 0 (the setup: the velocities as set, no spring yet): the normal part of pair (1, 2) is our law's N
    // for the same overlap and overlap rate, with Cn for m_eff = grain 2's mass (grain 1 frozen, fix freeze).
    const auto& first = pairs.at(0).front();
    const double nx = 0.0005 / first[2], nz = 0.0008 / first[2];
    const double mass = 2450.0 * 4.0 / 3.0 * M_PI * std::pow(0.0005, 3);
    ContactKinematics k;
    k.overlap = 1e-3 - first[2];
    k.overlap_rate = -(0.1 * nx - 0.05 * nz);
    k.damping = normal_damping(law, mass);
    EXPECT_NEAR(std::hypot(first[3], first[4]), contact_force(k, 0.0, law, 4e-6).normal, 1e-12) << damped;
    std::filesystem::remove_all(dir);
  }
}

TEST(LammpsWallDeckLong, RunsInLammpsAndWritesEveryFileInItsColumns) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH";
  WallConfig w = test::tiny_reservoir_config();
  w.wall_height_over_d = 5.0;
  w.reservoir.control_max_transient = 0.0;
  w.reservoir.control_averaging_time = 0.02;  // >= blocks (10) sample intervals
  w.max_transient = 0.0;
  w.averaging_time = 0.02;
  w.sample_interval = 0.002;  // 500 steps
  // The steady windows, which each phase runs beyond its caps, as short as a sample: 0.022 s a phase = 5500 steps.
  w.reservoir.control_steady_window = 0.002;
  w.steady_window = 0.002;
  const LammpsWallDeck deck = lammps_wall_deck(w, WallRunner(w).checkpoint());
  ASSERT_EQ(deck.insertion_step, 5500u);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wallforce_wall_lammps_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write(dir / "wall.data", deck.deck.data);
  write(dir / "in.wall", deck.deck.input);
  const std::string command = "cd '" + dir.string() + "' && lmp -in in.wall -log log.lammps > lmp.out 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "lmp failed; see " << dir;
  std::ifstream log(dir / "log.lammps");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("wallforce: wall inserted at step 5500"), std::string::npos);
  EXPECT_NE(text.find("wallforce: run finished at step 11000"), std::string::npos);

  const std::vector<DumpFrame> frames = dump_frames(dir / "frames.txt");
  ASSERT_EQ(frames.size(), 23u);  // steps 0, 500, ..., 11000
  EXPECT_EQ(frames.front().step, 0);
  EXPECT_EQ(frames.back().step, 11000);
  EXPECT_GT(frames.front().rows, 400u);
  for (const DumpFrame& f : frames)
    for (std::size_t n : f.columns) ASSERT_EQ(n, 9u) << "frames.txt step " << f.step;
  // A grain keeps its id to the end (the wall's cut and the losses renumber nothing); refilled grains get ids
  // above every earlier one.
  std::set<long> seen(frames.front().first.begin(), frames.front().first.end());
  EXPECT_EQ(*seen.rbegin(), static_cast<long>(frames.front().rows));
  for (const DumpFrame& f : frames) {
    const long earlier_max = *seen.rbegin();
    for (long id : f.first) EXPECT_TRUE(seen.count(id) || id > earlier_max) << "id " << id << " at step " << f.step;
    seen.insert(f.first.begin(), f.first.end());
  }
  const std::vector<DumpFrame> pairs = dump_frames(dir / "pairs.txt");
  ASSERT_EQ(pairs.size(), 23u);
  EXPECT_GT(pairs.back().rows, 100u);
  for (const DumpFrame& f : pairs)
    for (std::size_t n : f.columns) ASSERT_EQ(n, 7u) << "pairs.txt step " << f.step;
  const std::vector<DumpFrame> grains = dump_frames(dir / "wall_grains.txt");
  ASSERT_EQ(grains.size(), 12u);  // from the insertion
  EXPECT_EQ(grains.front().step, 5500);
  for (const DumpFrame& f : grains)
    for (std::size_t n : f.columns) ASSERT_EQ(n, 3u) << "wall_grains.txt step " << f.step;

  const auto force = table_rows(dir / "wall_force.txt");
  ASSERT_EQ(force.size(), 110u);  // every 50 steps after the insertion
  EXPECT_EQ(force.front()[0], 5550.0);
  EXPECT_EQ(force.back()[0], 11000.0);
  for (const auto& r : force) ASSERT_EQ(r.size(), 3u);
  const auto contacts = table_rows(dir / "wall_contacts.txt");
  ASSERT_EQ(contacts.size(), 111u);  // from the insertion step itself
  for (const auto& r : contacts) {
    ASSERT_EQ(r.size(), 4u);
    EXPECT_GE(r[1], 0.0);  // the maximum over every flowing grain, those without contact (0) included
    EXPECT_GE(r[3], 0.0);
  }
  std::filesystem::remove_all(dir);
}
