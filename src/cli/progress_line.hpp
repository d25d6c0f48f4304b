#pragma once
// A progress line for long runs: fraction done, rate and ETA, redrawn in place at most ten times a
// second, and only when standard error is a terminal (quiet in CI and pipes).
#include <chrono>
#include <string>

namespace wallforce::cli {

class ProgressLine {
 public:
  ProgressLine(std::string label, std::string rate_unit);
  ~ProgressLine();
  void update(double fraction_done, double rate);
  void finish();

 private:
  std::string label_, unit_;
  bool active_ = false;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace wallforce::cli
