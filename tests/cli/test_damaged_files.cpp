// Every HDF5 file kind the tool reads, damaged as files from someone else can be: bytes flipped, the
// file truncated, a 4 KiB page zeroed. Each damaged file must give either a correct run (the damage
// missed everything read) or exit 2 with the file named; never a crash, a hang, another exit code or a
// non-finite number. Issue 18: a flipped rheology file overflowed the heap in Hdf5Reader::read_dataset
// (the dataset's size was not checked against the buffer) and a zeroed page made H5Aread loop forever.
// The checkpoint kinds are not covered yet: they need an integrity check of their own (issue 18, item 4).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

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

// Flips from several offsets (header, metadata, data), truncations, each 4 KiB page zeroed in turn.
std::vector<Damage> damaged_copies(const std::string& good) {
  std::vector<Damage> out;
  const std::size_t n = good.size();
  for (std::size_t from : {std::size_t{0}, std::size_t{512}, n / 5, n / 2, 4 * n / 5}) {
    std::string b = good;
    for (std::size_t i = from; i < n; i += 97) b[i] = static_cast<char>(b[i] ^ 0xFF);
    out.push_back({"flip_from_" + std::to_string(from), b});
  }
  for (std::size_t keep : {std::size_t{100}, n / 4, n / 2, n - 1})
    out.push_back({"truncated_" + std::to_string(keep), good.substr(0, keep)});
  for (std::size_t page = 0; page * 4096 < n; ++page) {
    std::string b = good;
    for (std::size_t i = page * 4096; i < std::min(n, page * 4096 + 4096); ++i) b[i] = 0;
    out.push_back({"zero_page_" + std::to_string(page), b});
  }
  return out;
}

// Runs `command` (with FILE replaced by each damaged copy of `good_file`) and checks the outcome.
void expect_refused_or_correct(const std::string& good_file, const std::string& command) {
#if defined(__SANITIZE_ADDRESS__)
  // The sanitized tool reads without its child check (core/hdf5_file.cpp), so HDF5's own crashes on
  // these files would end it; the reader's bounds are tested under ASan in tests/core/test_hdf5_file.cpp.
  GTEST_SKIP() << "needs the release build's child check";
#endif
  const fs::path dir = fs::temp_directory_path() / ("wallforce_damaged_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ::setenv("WALLFORCE_READ_DEADLINE_S", "2", 1);  // a library loop ends as exit 2 well within ctest's timeout
  const std::string good = bytes_of(fs::path(WALLFORCE_SOURCE_DIR) / good_file);
  ASSERT_GT(good.size(), 1000u) << good_file;
  int refused = 0;
  for (const Damage& d : damaged_copies(good)) {
    const fs::path file = dir / (d.name + ".h5");
    std::ofstream(file, std::ios::binary) << d.bytes;
    std::string c = command;
    c.replace(c.find("FILE"), 4, file.string());
    const auto run = run_tool(c);
    SCOPED_TRACE(good_file + " " + d.name);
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
  expect_refused_or_correct("data/dem_wall/wall_sweep.h5",
                            "calibrate-closure FILE --out " + (fs::temp_directory_path() /
                                                               ("wallforce_damaged_closure_" + std::to_string(::getpid()) + ".h5")).string());
}

TEST(DamagedFiles, ValidationSet) {
  expect_refused_or_correct("data/validation_set.h5",
                            "compare examples/calibrated_default.toml --set slope.theta_deg=26 --tolerance 0.05 "
                            "--set compare.validation_set='\"FILE\"'");
}

}  // namespace
}  // namespace wallforce
