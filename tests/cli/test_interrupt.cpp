// Issue 18, item 10: SIGINT/SIGTERM used to kill a DEM run with nothing saved since its last periodic
// checkpoint (up to 60 s of work). Now the run writes its checkpoint, says where, and exits 128 + the
// signal number; the resumed run ends bitwise where an uninterrupted one does, and reports the steps of
// the whole run (item 11: `steps` in --json counted only the resumed part).
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/cli/run_tool.hpp"

extern char** environ;

namespace wallforce {
namespace {

namespace fs = std::filesystem;
using test::run_tool;

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Stopped {
  int exit_code = -1;
  std::string err;
};

// Starts the tool on `arguments`, waits until its stderr shows `started` (the run is under way), then
// `delay` longer, sends `signal` and returns how it ended.
Stopped stop_mid_run(const std::string& arguments, const std::string& started, int signal, std::chrono::milliseconds delay) {
  const fs::path err = fs::temp_directory_path() / ("wallforce_interrupt_" + std::to_string(::getpid()) + ".txt");
  const std::string command = std::string("cd '") + WALLFORCE_SOURCE_DIR + "' && exec '" + WALLFORCE_EXE + "' " +
                              arguments + " >/dev/null 2>'" + err.string() + "'";
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  // The child must not inherit an ignored SIGINT (as a background job would): it would keep running.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = 0;
  Stopped out;
  if (posix_spawn(&pid, "/bin/sh", nullptr, &attr, const_cast<char* const*>(argv), environ) != 0) return out;
  posix_spawnattr_destroy(&attr);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (text_of(err).find(started) == std::string::npos && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(delay);
  ::kill(pid, signal);
  int status = 0;
  ::waitpid(pid, &status, 0);
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  out.err = text_of(err);
  fs::remove(err);
  return out;
}

TEST(Interrupt, ASignalledChuteRunCheckpointsAndResumesToTheUninterruptedResult) {
  const fs::path straight = fs::temp_directory_path() / ("wallforce_interrupt_straight_" + std::to_string(::getpid()));
  const fs::path stopped = fs::temp_directory_path() / ("wallforce_interrupt_stopped_" + std::to_string(::getpid()));
  fs::remove_all(straight), fs::remove_all(stopped);
  const std::string scene = "dem chute examples/dem_chute_small.toml --set chute.max_transient_s=0.05 "
                            "--set chute.averaging_time_s=1.0 --json --out ";
  const auto reference = run_tool(scene + "'" + straight.string() + "'");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const nlohmann::json r = nlohmann::json::parse(reference.out);

  for (int signal : {SIGTERM, SIGINT}) {
    fs::remove_all(stopped);
    const Stopped s = stop_mid_run(scene + "'" + stopped.string() + "'", "dem chute:", signal, std::chrono::milliseconds(150));
    ASSERT_EQ(s.exit_code, 128 + signal) << s.err;
    EXPECT_NE(s.err.find("checkpoint written to"), std::string::npos) << s.err;
    ASSERT_TRUE(fs::exists(stopped / "chute.checkpoint.h5"));
    EXPECT_FALSE(fs::exists(stopped / "chute.h5")) << "stopped before the end, so no result yet";
    const auto resumed = run_tool(scene + "'" + stopped.string() + "' --resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    const nlohmann::json j = nlohmann::json::parse(resumed.out);
    EXPECT_EQ(j["u_mean"], r["u_mean"]);
    EXPECT_EQ(j["phi_3d"], r["phi_3d"]);
    EXPECT_EQ(j["steps"], r["steps"]) << "steps of the whole run, the part before the signal included";
  }
  fs::remove_all(straight), fs::remove_all(stopped);
}

TEST(Interrupt, ASignalledWallRunCheckpointsAndResumesToTheUninterruptedResult) {
  const fs::path straight = fs::temp_directory_path() / ("wallforce_interrupt_wall_" + std::to_string(::getpid()));
  const fs::path stopped = fs::temp_directory_path() / ("wallforce_interrupt_wall_stopped_" + std::to_string(::getpid()));
  fs::remove_all(straight), fs::remove_all(stopped);
  const std::string scene = "dem wall examples/dem_wall_tiny.toml --json --out ";
  const auto reference = run_tool(scene + "'" + straight.string() + "'");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  // Stopped in the wall phase, after the control flow's notice.
  const Stopped s = stop_mid_run(scene + "'" + stopped.string() + "'", "control flow done", SIGTERM,
                                 std::chrono::milliseconds(50));
  ASSERT_EQ(s.exit_code, 128 + SIGTERM) << s.err;
  EXPECT_NE(s.err.find("checkpoint written in"), std::string::npos) << s.err;
  EXPECT_FALSE(fs::exists(stopped / "wall.h5"));
  const auto resumed = run_tool(scene + "'" + stopped.string() + "' --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(nlohmann::json::parse(resumed.out)["Fn"], nlohmann::json::parse(reference.out)["Fn"]);
  fs::remove_all(straight), fs::remove_all(stopped);
}

}  // namespace
}  // namespace wallforce
