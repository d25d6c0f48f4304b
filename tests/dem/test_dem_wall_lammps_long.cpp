// The LAMMPS deck of the reservoir-fed wall scene run by LAMMPS (skipped when `lmp` is not on PATH): the tiny
// reservoir scene with 20 ms phases, one rank, about 10 s. Every output file of dem/wall/lammps_wall_deck.hpp
// is written and parses in its documented columns.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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

}  // namespace

TEST(LammpsWallDeckLong, RunsInLammpsAndWritesEveryFileInItsColumns) {
  if (std::system("command -v lmp > /dev/null 2>&1") != 0) GTEST_SKIP() << "lmp (LAMMPS) is not on PATH";
  WallConfig w = test::tiny_reservoir_config();
  w.wall_height_over_d = 5.0;
  w.reservoir.control_max_transient = 0.0;
  w.reservoir.control_averaging_time = 0.02;  // >= blocks (10) sample intervals
  w.max_transient = 0.0;
  w.averaging_time = 0.02;
  w.sample_interval = 0.002;  // 500 steps; 0.02 s a phase = 5000 steps
  const LammpsWallDeck deck = lammps_wall_deck(w, WallRunner(w).checkpoint());
  ASSERT_EQ(deck.insertion_step, 5000u);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("wallforce_wall_lammps_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write(dir / "wall.data", deck.deck.data);
  write(dir / "in.wall", deck.deck.input);
  const std::string command = "cd '" + dir.string() + "' && lmp -in in.wall -log log.lammps > lmp.out 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << "lmp failed; see " << dir;
  std::ifstream log(dir / "log.lammps");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("wallforce: wall inserted at step 5000"), std::string::npos);
  EXPECT_NE(text.find("wallforce: run finished at step 10000"), std::string::npos);

  const std::vector<DumpFrame> frames = dump_frames(dir / "frames.txt");
  ASSERT_EQ(frames.size(), 21u);  // steps 0, 500, ..., 10000
  EXPECT_EQ(frames.front().step, 0);
  EXPECT_EQ(frames.back().step, 10000);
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
  ASSERT_EQ(pairs.size(), 21u);
  EXPECT_GT(pairs.back().rows, 100u);
  for (const DumpFrame& f : pairs)
    for (std::size_t n : f.columns) ASSERT_EQ(n, 7u) << "pairs.txt step " << f.step;
  const std::vector<DumpFrame> grains = dump_frames(dir / "wall_grains.txt");
  ASSERT_EQ(grains.size(), 11u);  // from the insertion
  EXPECT_EQ(grains.front().step, 5000);
  for (const DumpFrame& f : grains)
    for (std::size_t n : f.columns) ASSERT_EQ(n, 3u) << "wall_grains.txt step " << f.step;

  const auto force = table_rows(dir / "wall_force.txt");
  ASSERT_EQ(force.size(), 100u);  // every 50 steps after the insertion
  EXPECT_EQ(force.front()[0], 5050.0);
  EXPECT_EQ(force.back()[0], 10000.0);
  for (const auto& r : force) ASSERT_EQ(r.size(), 3u);
  const auto contacts = table_rows(dir / "wall_contacts.txt");
  ASSERT_EQ(contacts.size(), 101u);  // from the insertion step itself
  for (const auto& r : contacts) {
    ASSERT_EQ(r.size(), 4u);
    EXPECT_GE(r[1], 0.0);  // the maximum over every flowing grain, those without contact (0) included
    EXPECT_GE(r[3], 0.0);
  }
  std::filesystem::remove_all(dir);
}
