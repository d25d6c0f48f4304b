// Every HDF5 file kind the tool reads, damaged as files from someone else can be: bytes flipped, the
// file truncated, a 4 KiB page zeroed. Each damaged file must give either a correct run (the damage
// missed everything read) or exit 2 with the file named; never a crash, a hang, another exit code or a
// non-finite number. Issue 18: a flipped rheology file overflowed the heap in Hdf5Reader::read_dataset
// (the dataset's size was not checked against the buffer) and a zeroed page made H5Aread loop forever.
// The two checkpoint kinds (issue 18, item 4: a flipped checkpoint resumed with u = -336 m/s) carry a
// checksum and get a state check on load; a damaged one that still resumes must give the undamaged result.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/run_tool.hpp"

namespace wallforce {
namespace {

using test::run_tool;
namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Damage {
  std::string name;
  std::string bytes;
};

// Flips from several offsets (header, metadata, data), truncations, each 4 KiB page zeroed in turn (at
// most `max_pages` of them, evenly spread, where a command takes long).
std::vector<Damage> damaged_copies(const std::string& good, std::size_t max_pages) {
  std::vector<Damage> out;
  const std::size_t n = good.size();
  for (std::size_t from : {std::size_t{0}, std::size_t{512}, n / 5, n / 2, 4 * n / 5}) {
    std::string b = good;
    for (std::size_t i = from; i < n; i += 97) b[i] = static_cast<char>(b[i] ^ 0xFF);
    out.push_back({"flip_from_" + std::to_string(from), b});
  }
  for (std::size_t keep : {std::size_t{100}, n / 4, n / 2, n - 1})
    out.push_back({"truncated_" + std::to_string(keep), good.substr(0, keep)});
  const std::size_t pages = (n + 4095) / 4096, stride = std::max<std::size_t>(1, (pages + max_pages - 1) / max_pages);
  for (std::size_t page = 0; page < pages; page += stride) {
    std::string b = good;
    for (std::size_t i = page * 4096; i < std::min(n, page * 4096 + 4096); ++i) b[i] = 0;
    out.push_back({"zero_page_" + std::to_string(page), b});
  }
  return out;
}

// Where a damaged copy goes: FILE in the command is its path. A file the tool finds in a folder (a
// checkpoint) is written as `name_in_folder` in a folder of its own, which FOLDER in the command names.
struct Placement {
  std::string name_in_folder;  // empty: the copy is the command's FILE
  std::size_t max_pages = 1000;
  // Checks a run that exited 0 (the damage missed everything read): its output must be the correct one.
  std::function<void(const std::string& out)> check_success = [](const std::string&) {};
};

// Runs `command` with each damaged copy of `good_file` and checks the outcome.
void expect_refused_or_correct(const std::string& good_file, const std::string& command, const Placement& place = {}) {
#if defined(__SANITIZE_ADDRESS__)
  // The sanitized tool reads without its child check (core/hdf5_file.cpp), so HDF5's own crashes on
  // these files would end it; the reader's bounds are tested under ASan in tests/core/test_hdf5_file.cpp.
  GTEST_SKIP() << "needs the release build's child check";
#endif
  const fs::path dir = fs::temp_directory_path() / ("wallforce_damaged_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ::setenv("WALLFORCE_READ_DEADLINE_S", "2", 1);  // a library loop ends as exit 2 well within ctest's timeout
  const std::string good = bytes_of(fs::path(good_file).is_absolute() ? fs::path(good_file)
                                                                       : fs::path(WALLFORCE_SOURCE_DIR) / good_file);
  ASSERT_GT(good.size(), 1000u) << good_file;
  int refused = 0;
  for (const Damage& d : damaged_copies(good, place.max_pages)) {
    std::string c = command;
    fs::path file = dir / (d.name + ".h5");
    if (!place.name_in_folder.empty()) {
      fs::create_directories(dir / d.name);
      file = dir / d.name / place.name_in_folder;
      c.replace(c.find("FOLDER"), 6, (dir / d.name).string());
    } else {
      c.replace(c.find("FILE"), 4, file.string());
    }
    std::ofstream(file, std::ios::binary) << d.bytes;
    const auto run = run_tool(c);
    SCOPED_TRACE(good_file + " " + d.name);
    if (run.exit_code == 0) place.check_success(run.out);
    ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 2) << "exit " << run.exit_code << ": " << run.err;
    if (run.exit_code == 2) {
      ++refused;
      EXPECT_NE(run.err.find(file.string()), std::string::npos) << "the message does not name the file: " << run.err;
    }
    static const std::regex non_finite(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
    for (const std::string* text : {&run.out, &run.err})
      EXPECT_FALSE(std::regex_search(*text, non_finite)) << "a non-finite number: " << *text;
  }
  EXPECT_GT(refused, 5) << good_file << ": most damage must be noticed";
  fs::remove_all(dir);
}

TEST(DamagedFiles, RheologyFile) {
  expect_refused_or_correct("data/rheology_paper_material.h5",
                            "predict examples/calibrated_default.toml --set rheology.file='\"FILE\"'");
}

TEST(DamagedFiles, ClosureFile) {
  expect_refused_or_correct("data/closure_paper_material.h5",
                            "predict examples/paper_closure_file.toml --set closure.file='\"FILE\"'");
}

TEST(DamagedFiles, WallSweepFile) {
  expect_refused_or_correct("data/dem_wall_reference/wall_sweep.h5",
                            "calibrate-closure FILE --out " + (fs::temp_directory_path() /
                                                               ("wallforce_damaged_closure_" + std::to_string(::getpid()) + ".h5")).string());
}

TEST(DamagedFiles, ValidationSet) {
  expect_refused_or_correct("data/validation_set.h5",
                            "compare examples/calibrated_default.toml --set slope.theta_deg=26 --tolerance 0.05 "
                            "--set compare.validation_set='\"FILE\"'");
}

// A finished run's checkpoint resumed reproduces the run's result (bitwise restart), so a damaged copy
// that resumes must print the same numbers as the good one.
void expect_checkpoint_refused_or_correct(const std::string& kind, const std::string& scene, const std::string& file,
                                          const std::string& key) {
  const fs::path good_run = fs::temp_directory_path() / ("wallforce_damaged_" + kind + "_" + std::to_string(::getpid()));
  fs::remove_all(good_run);
  const auto good = run_tool("dem " + kind + " " + scene + " --out '" + good_run.string() + "' --json");
  ASSERT_EQ(good.exit_code, 0) << good.err;
  const double expected = nlohmann::json::parse(good.out)[key].get<double>();
  Placement place;
  place.name_in_folder = file;
  place.max_pages = 12;
  place.check_success = [&](const std::string& out) {
    EXPECT_EQ(nlohmann::json::parse(out)[key].get<double>(), expected) << "a damaged checkpoint resumed to another result";
  };
  expect_refused_or_correct((good_run / file).string(), "dem " + kind + " " + scene + " --out FOLDER --resume --json", place);
  fs::remove_all(good_run);
}

TEST(DamagedFiles, ChuteCheckpoint) {
  expect_checkpoint_refused_or_correct(
      "chute", "examples/dem_chute_small.toml --set chute.max_transient_s=0.05 --set chute.averaging_time_s=0.05",
      "chute.checkpoint.h5", "u_mean");
}

TEST(DamagedFiles, WallCheckpoint) {
  expect_checkpoint_refused_or_correct("wall", "examples/dem_wall_tiny.toml", "wall.checkpoint.h5", "Fn");
}

}  // namespace
}  // namespace wallforce
