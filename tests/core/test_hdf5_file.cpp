// The HDF5 module: round trips, provenance, and atomic writes (nothing under the final name until commit).
#include <gtest/gtest.h>

#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"
#include "core/provenance.hpp"

namespace wallforce {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("wallforce_test_" + name + ".h5");
  std::filesystem::remove(p);
  return p;
}

TEST(Hdf5File, RoundTripOfDatasetsAttributesAndStrings) {
  const auto path = temp_file("roundtrip");
  {
    Hdf5Writer w(path);
    const std::vector<double> x = {1.0, 2.5, -3.0};
    w.write_dataset("/group/sub/x", x, "m", "positions");
    w.write_matrix("/m", 2, 3, std::vector<double>{1, 2, 3, 4, 5, 6}, "1");
    w.write_strings("/names", {"alpha", "", "gamma"});
    w.set_attribute("/group", "count", 3LL);
    w.set_attribute("/", "theta_deg", 20.5);
    w.set_attribute("/group/sub", "note", "hello");
    w.commit();
  }
  const Hdf5Reader r(path);
  EXPECT_EQ(r.read_dataset("/group/sub/x"), (std::vector<double>{1.0, 2.5, -3.0}));
  EXPECT_EQ(r.dataset_shape("/m"), (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(r.read_dataset("/m")[5], 6.0);
  EXPECT_EQ(r.read_strings("/names"), (std::vector<std::string>{"alpha", "", "gamma"}));
  EXPECT_EQ(*r.read_string_attribute("/group/sub/x", "unit"), "m");
  EXPECT_EQ(*r.read_double_attribute("/group", "count"), 3.0);
  EXPECT_EQ(*r.read_double_attribute("/", "theta_deg"), 20.5);
  EXPECT_EQ(*r.read_string_attribute("/group/sub", "note"), "hello");
  EXPECT_FALSE(r.read_double_attribute("/group", "absent").has_value());
  EXPECT_FALSE(r.exists("/group/nothing/here"));
  EXPECT_THROW(r.read_dataset("/missing"), InputError);
}

TEST(Hdf5File, NothingUnderTheFinalNameUntilCommit) {
  const auto path = temp_file("atomic");
  {
    Hdf5Writer w(path);
    w.write_dataset("/x", std::vector<double>{1.0}, "1");
    EXPECT_FALSE(std::filesystem::exists(path));
    // Destroyed without commit, as when a run is interrupted by an exception.
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
    EXPECT_EQ(entry.path().string().find(path.string() + ".tmp."), std::string::npos) << entry.path();
  {
    Hdf5Writer w(path);
    w.write_dataset("/x", std::vector<double>{2.0}, "1");
    w.commit();
  }
  EXPECT_EQ(Hdf5Reader(path).read_dataset("/x")[0], 2.0);
}

TEST(Hdf5File, ProvenanceAttributesOnTheRoot) {
  const auto path = temp_file("provenance");
  {
    Hdf5Writer w(path);
    write_provenance(w, make_provenance("wallforce sweep x.toml", "[slope]\ntheta_deg = 20.0\n"));
    w.commit();
  }
  const Hdf5Reader r(path);
  EXPECT_EQ(*r.read_string_attribute("/", "tool_version"), build_version());
  EXPECT_EQ(*r.read_string_attribute("/", "git_commit"), build_git_commit());
  EXPECT_EQ(*r.read_string_attribute("/", "command_line"), "wallforce sweep x.toml");
  EXPECT_EQ(*r.read_string_attribute("/", "scene_toml"), "[slope]\ntheta_deg = 20.0\n");
  EXPECT_EQ(r.read_string_attribute("/", "created_utc")->size(), 20u);  // 2026-12-15T01:02:03Z
}

TEST(Hdf5File, ReaderRejectsMissingAndNonHdf5Files) {
  EXPECT_THROW(Hdf5Reader(temp_file("absent")), InputError);
  const auto text = std::filesystem::temp_directory_path() / "wallforce_test_not_hdf5.h5";
  std::ofstream(text) << "plain text";
  try {
    Hdf5Reader r(text);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not an HDF5 file"), std::string::npos);
  }
}

}  // namespace

// Issue 18's reproducer: every 97th byte from offset 8000 of the shipped rheology file flipped. The reader
// took the element count from a second opening of the dataset and let HDF5 write a whole dataset into a
// one-element buffer (ASan: a 1608-byte write into 8 bytes). Every read must now fail cleanly or return
// what the dataspace holds; run under ASan too.
TEST(Hdf5File, AFlippedFileIsRefusedWithoutWritingPastABuffer) {
  const std::string good = std::string(WALLFORCE_SOURCE_DIR) + "/data/rheology_paper_material.h5";
  const std::vector<const char*> datasets = {"/table/I", "/table/mu", "/table/phi", "/fits/eq3/parameters",
                                             "/fits/eq3/covariance"};
  {
    const Hdf5Reader intact(good);  // so that a refusal below is the damage, not a wrong name
    for (const char* d : datasets) ASSERT_TRUE(intact.exists(d)) << d;
  }
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 8000u);
  for (std::size_t i = 8000; i < bytes.size(); i += 97) bytes[i] = static_cast<char>(bytes[i] ^ 0xFF);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "wallforce_flipped_rheology.h5";
  std::ofstream(path, std::ios::binary) << bytes;
  // Read in a child: under ASan a bad access ends it with a report and a non-zero status, and HDF5
  // 1.10.8's own 56-byte leak on this file's error path (inside libhdf5) does not fail the suite, since
  // the child leaves with _exit. The reads and checks are the same in a release build.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int refused = 0, wrong = 0;
    try {
      const Hdf5Reader h5(path);
      for (const char* dataset : datasets) {
        try {
          const std::vector<double> v = h5.read_dataset(dataset);
          std::size_t n = 1;
          for (std::size_t d : h5.dataset_shape(dataset)) n *= d;
          wrong += v.size() != n;
        } catch (const InputError& e) {
          ++refused;
          wrong += std::string(e.what()).find(path.string()) == std::string::npos;  // names the file
        }
      }
      (void)h5.read_string_attribute("/", "schema");
    } catch (const InputError&) {
      ++refused;  // refused whole (release builds: the child read found the damage)
    }
    ::_exit(wrong > 0 ? 2 : refused > 0 ? 0 : 3);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the reader crashed (signal " << WTERMSIG(status) << ")";
  EXPECT_NE(WEXITSTATUS(status), 2) << "a read returned the wrong size or a message without the file";
  EXPECT_NE(WEXITSTATUS(status), 3) << "the damage at /table/I went unnoticed";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "an AddressSanitizer report (exit 1) or another failure";
  std::filesystem::remove(path);
}

}  // namespace wallforce

