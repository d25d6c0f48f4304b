#include "src/cli/progress_line.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace wallforce::cli {

ProgressLine::ProgressLine(std::string label, std::string rate_unit)
    : label_(std::move(label)), unit_(std::move(rate_unit)), active_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(double fraction, double rate) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string eta = fraction > 1e-6 ? fmt::format("{:.0f} s", elapsed * (1.0 - fraction) / fraction) : "?";
  std::fprintf(stderr, "\r%s", fmt::format("{}: {:5.1f} %  {:.3g} {}  ETA {}   ", label_, 100.0 * fraction, rate, unit_, eta).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (active_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
  active_ = false;
}

}  // namespace wallforce::cli
