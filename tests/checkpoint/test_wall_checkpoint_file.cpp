// A DEM wall run checkpointed to an HDF5 file in its wall phase, read back and resumed, continues bitwise
// like the uninterrupted run; foreign files are refused.
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "src/checkpoint/chute_checkpoint_file.hpp"
#include "src/checkpoint/wall_checkpoint_file.hpp"

namespace wallforce {
namespace {

dem::WallConfig tiny_wall() {
  dem::WallConfig w;
  w.control.length_over_d = 16.0;
  w.control.depth_over_d = 5.0;
  w.control.slope_deg = 24.0;
  w.control.sample_interval = 0.002;
  w.control.steady_window = 0.01;
  w.control.max_transient = 0.03;
  w.control.averaging_time = 0.02;
  w.upstream_min_over_d = 15.0;
  w.upstream_max_over_d = 15.0;
  w.downstream_over_d = 4.0;
  w.sample_interval = 0.002;
  w.steady_window = 0.01;
  w.max_transient = 0.06;
  w.averaging_time = 0.02;
  return w;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("wallforce_test_" + name + "_" + std::to_string(::getpid()) + ".h5");
}

TEST(WallCheckpointFile, ResumeFromFileIsBitwise) {
  const dem::WallConfig w = tiny_wall();
  dem::WallRunner straight(w);
  while (straight.phase() == dem::WallPhase::control) straight.run(500);
  straight.run(3000);
  const auto path = temp_file("wall_checkpoint");
  write_wall_checkpoint(path, straight.checkpoint(), make_provenance("test", "[slope]\ntheta_deg = 24.0\n"));
  std::string scene;
  dem::WallCheckpoint read = read_wall_checkpoint(path, scene);
  std::filesystem::remove(path);
  EXPECT_EQ(scene, "[slope]\ntheta_deg = 24.0\n");
  read.config = w;
  const dem::WallCheckpoint original = straight.checkpoint();
  EXPECT_TRUE(read.geometry == original.geometry);
  EXPECT_TRUE(read.inflow == original.inflow);
  EXPECT_TRUE(read.channel == original.channel);
  EXPECT_TRUE(read.progress == original.progress);
  dem::WallRunner resumed(std::move(read));
  straight.run();
  resumed.run();
  ASSERT_TRUE(straight.finished() && resumed.finished());
  EXPECT_TRUE(straight.checkpoint().channel == resumed.checkpoint().channel);
  const dem::WallResult a = straight.result(), b = resumed.result();
  EXPECT_EQ(a.normal_force.mean, b.normal_force.mean);
  EXPECT_EQ(a.tangential_force.mean, b.tangential_force.mean);
  EXPECT_EQ(a.dead_zone_length, b.dead_zone_length);
  EXPECT_TRUE(a.series == b.series);
}

TEST(WallCheckpointFile, ChuteCheckpointIsRefused) {
  const dem::WallConfig w = tiny_wall();
  const auto path = temp_file("wall_foreign");
  write_chute_checkpoint(path, dem::chute_build(w.control), make_provenance("test", ""));
  std::string scene;
  EXPECT_THROW(read_wall_checkpoint(path, scene), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace wallforce
