#pragma once
// Runs the built wallforce tool as a user would and captures what it prints.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace wallforce::test {

struct ToolRun {
  int exit_code = -1;
  std::string out, err;
};

/// `shell_before`: shell commands run first in the tool's shell (e.g. a ulimit).
inline ToolRun run_tool(const std::string& arguments, const std::string& shell_before = "") {
  const auto err_path = std::filesystem::temp_directory_path() /
                        ("wallforce_test_stderr_" + std::to_string(::getpid()) + ".txt");
  const std::string command = std::string("cd '") + WALLFORCE_SOURCE_DIR + "' && " + shell_before + " '" +
                              WALLFORCE_EXE + "' " + arguments + " 2>'" + err_path.string() + "'";
  ToolRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  std::stringstream ss;
  ss << err.rdbuf();
  run.err = ss.str();
  std::filesystem::remove(err_path);
  return run;
}

}  // namespace wallforce::test
