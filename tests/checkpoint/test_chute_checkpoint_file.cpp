// A chute run checkpointed to an HDF5 file, read back and resumed ends bitwise where the
// uninterrupted run ends (fixed thread count), and damaged or foreign files are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"
#include "src/checkpoint/chute_checkpoint_file.hpp"
#include "tests/support/small_chute.hpp"

namespace wallforce {
namespace {

dem::ChuteConfig tiny_chute() {
  dem::ChuteConfig c = test::small_chute();
  c.length_over_d = 12.0;
  c.depth_over_d = 5.0;
  return c;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("wallforce_test_" + name + ".h5");
}

TEST(ChuteCheckpointFile, ResumeFromFileIsBitwise) {
  const dem::ChuteConfig c = tiny_chute();
  dem::ChuteRunner straight(dem::chute_build(c));
  straight.run();
  ASSERT_TRUE(straight.finished());

  for (std::uint64_t stop_after : {1000ULL, 7777ULL}) {  // in the transient and in the averaging phase
    dem::ChuteRunner first_leg(dem::chute_build(c));
    first_leg.run(stop_after);
    ASSERT_FALSE(first_leg.finished());
    const auto path = temp_file("chute_checkpoint");
    write_chute_checkpoint(path, first_leg.checkpoint(), make_provenance("test", "[slope]\ntheta_deg = 24.0\n"));
    std::string scene;
    dem::ChuteCheckpoint read = read_chute_checkpoint(path, scene);
    EXPECT_EQ(scene, "[slope]\ntheta_deg = 24.0\n");
    read.config = c;
    EXPECT_TRUE(read.dem == first_leg.checkpoint().dem);
    EXPECT_TRUE(read.progress == first_leg.checkpoint().progress);
    dem::ChuteRunner resumed(std::move(read));
    resumed.run();
    ASSERT_TRUE(resumed.finished());
    EXPECT_TRUE(resumed.engine().state() == straight.engine().state()) << "stopped after " << stop_after;
    const dem::ChuteResult a = straight.result(), b = resumed.result();
    EXPECT_EQ(a.mean_velocity.mean, b.mean_velocity.mean);
    EXPECT_EQ(a.phi_3d_bulk.mean, b.phi_3d_bulk.mean);
    EXPECT_EQ(a.bulk_stress_ratio.mean, b.bulk_stress_ratio.mean);
    EXPECT_TRUE(a.series == b.series);
  }
}

TEST(ChuteCheckpointFile, ForeignAndIncompleteFilesAreRefused) {
  const auto foreign = temp_file("not_checkpoint");
  {
    Hdf5Writer w(foreign);
    w.set_attribute("/", "schema", "wallforce.sweep");
    w.commit();
  }
  std::string scene;
  EXPECT_THROW(read_chute_checkpoint(foreign, scene), InputError);
  const auto partial = temp_file("partial_checkpoint");
  {
    Hdf5Writer w(partial);
    w.set_attribute("/", "schema", "wallforce.dem_checkpoint");
    w.write_dataset("/state/grains/x", std::vector<double>{0.0}, "m");
    w.commit();
  }
  try {
    read_chute_checkpoint(partial, scene);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lacks '/state/grains/z'"), std::string::npos) << e.what();
  }
}

// Issue 18, item 4. A checkpoint whose numbers were changed after writing fails its checksum; one whose
// checksum is right but whose state is inconsistent (a file crafted by someone else, or written by a
// bug) fails the state check, before an engine reads outside its arrays.
TEST(ChuteCheckpointFile, AlteredNumbersAndInconsistentStatesAreRefused) {
  const dem::ChuteConfig c = tiny_chute();
  dem::ChuteRunner leg(dem::chute_build(c));
  leg.run(500);
  const auto path = temp_file("altered_checkpoint");
  const Provenance prov = make_provenance("test", "[slope]\ntheta_deg = 24.0\n");
  std::string scene;
  const auto refusal = [&]() -> std::string {
    try {
      read_chute_checkpoint(path, scene);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };

  write_chute_checkpoint(path, leg.checkpoint(), prov);
  EXPECT_EQ(refusal(), "");
  {  // one velocity changed in place, as flipped bytes would (the u = -336 m/s): HDF5 stores the
     // array contiguously, so its value's eight bytes are found in the file and overwritten
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
    const double old_value = leg.checkpoint().dem.grains.vx[leg.checkpoint().dem.grains.size() - 1], new_value = -336.0;
    ASSERT_NE(old_value, 0.0);
    const std::size_t at = bytes.find(std::string(reinterpret_cast<const char*>(&old_value), sizeof(double)));
    ASSERT_NE(at, std::string::npos);
    f.seekp(static_cast<std::streamoff>(at));
    f.write(reinterpret_cast<const char*>(&new_value), sizeof(double));
  }
  EXPECT_NE(refusal().find("its checksum does not match its contents"), std::string::npos) << refusal();

  const auto inconsistent = [&](auto alter, const std::string& expected) {
    dem::ChuteCheckpoint cp = leg.checkpoint();
    alter(cp);
    write_chute_checkpoint(path, cp, prov);
    EXPECT_NE(refusal().find(expected), std::string::npos) << expected << " | got: " << refusal();
  };
  inconsistent([](dem::ChuteCheckpoint& cp) { cp.dem.neighbors.second[0] = 1u << 30; }, "does not belong to row");
  inconsistent([](dem::ChuteCheckpoint& cp) { cp.dem.neighbors.row_start.pop_back(); }, "neighbors/row_start has");
  inconsistent([](dem::ChuteCheckpoint& cp) { cp.dem.grains.mass.pop_back(); }, "grains/mass has");
  inconsistent([](dem::ChuteCheckpoint& cp) { cp.dem.grains.radius[3] = -1e-3; }, "grain 3 has radius");
  inconsistent([](dem::ChuteCheckpoint& cp) { cp.dem.grains.vz[2] = std::nan(""); }, "grains/vz holds a non-finite");
  inconsistent([](dem::ChuteCheckpoint& cp) { cp.progress.series.time.push_back(1.0); }, "time series differ in length");
  inconsistent([](dem::ChuteCheckpoint& cp) { cp.flowing_grains += 1; }, "grain counts do not add up");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wallforce
