#include "src/report/gnuplot_figure.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "core/atomic_file.hpp"

extern char** environ;

namespace wallforce {

// A scene file, and so every title and label, may come from someone else. gnuplot runs shell commands
// from a line starting with '!', from `system(...)` and from backquotes inside double-quoted strings, so
// nothing the user wrote may end a command or reach a double-quoted string: text goes into single-quoted
// strings (no escapes, no substitution; a quote is written twice) with every control character (a newline
// would end the command) replaced by a space. File names never enter the script at all: gnuplot draws to
// its standard output, which is a file this process opened.
std::string gnuplot_quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\'') q += "''";
    else if (u < 0x20 || u == 0x7f) q += ' ';
    else q += c;
  }
  return q + "'";
}

std::string gnuplot_plain_text(const std::string& text) {
  // gnuplot's enhanced-text markup (sub- and superscripts, fonts, overprint, phantom boxes) escaped with
  // one backslash inside single quotes, so a user's name prints as written.
  std::string out;
  for (char c : text) {
    if (std::strchr("_^@&~{}\\", c) != nullptr) out += '\\';
    out += c;
  }
  return out;
}

std::string gnuplot_script(const Figure& fig) {
  std::string s = "set terminal pngcairo size 900,640 enhanced font 'DejaVu Sans,12' linewidth 1.5\n";
  for (std::size_t k = 0; k < fig.series.size(); ++k) {
    s += fmt::format("$d{} << EOD\n", k);
    const FigureSeries& series = fig.series[k];
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      s += fmt::format("{:.10g} {:.10g}", series.x[i], series.y[i]);
      if (!series.x_error.empty()) s += fmt::format(" {:.10g}", series.x_error[i]);
      if (!series.y_error.empty()) s += fmt::format(" {:.10g}", series.y_error[i]);
      if (!series.y_low.empty()) s += fmt::format(" {:.10g} {:.10g}", series.y_low[i], series.y_high[i]);
      s += "\n";
    }
    s += "EOD\n";
  }
  s += "set output\nset grid\nset key " + fig.key + " box opaque\n";
  s += "set title " + gnuplot_quoted(fig.title) + "\nset xlabel " + gnuplot_quoted(fig.x_label) +
       "\nset ylabel " + gnuplot_quoted(fig.y_label) + "\n";
  if (fig.log_x) s += "set logscale x\nset format x '10^{%L}'\n";
  if (fig.log_y) s += "set logscale y\nset format y '10^{%L}'\n";
  int arrow = 1;
  for (double x : fig.vertical_lines)
    s += fmt::format("set arrow {} from first {:.10g}, graph 0 to first {:.10g}, graph 1 nohead dashtype 2 lc rgb 'gray40'\n",
                     arrow++, x, x);
  s += "plot ";
  for (std::size_t k = 0; k < fig.series.size(); ++k)
    s += fmt::format("{}$d{} using {} with {} title {}", k ? ", \\\n     " : "", k,
                     !fig.series[k].y_low.empty() ? "1:3:4"
                     : fig.series[k].x_error.empty() == fig.series[k].y_error.empty()
                         ? (fig.series[k].x_error.empty() ? "1:2" : "1:2:3:4")
                         : "1:2:3",
                     fig.series[k].style, gnuplot_quoted(fig.series[k].label));
  s += "\nunset output\n";
  return s;
}

namespace {

// A complete PNG ends with its IEND chunk; a full disk or a killed gnuplot leaves a file without it.
bool ends_with_png_trailer(int fd) {
  static constexpr std::array<unsigned char, 12> iend = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  struct stat st{};
  if (::fstat(fd, &st) != 0 || st.st_size < static_cast<off_t>(8 + iend.size())) return false;
  std::array<unsigned char, 12> tail{};
  if (::pread(fd, tail.data(), tail.size(), st.st_size - static_cast<off_t>(tail.size())) !=
      static_cast<ssize_t>(tail.size()))
    return false;
  return tail == iend;
}

// Runs gnuplot (found on PATH, no shell) with `script` on its standard input and its standard output
// written to `out_fd`; returns "" on success or what went wrong.
std::string run_gnuplot(const std::string& script, int out_fd) {
  int in[2];
  if (::pipe2(in, O_CLOEXEC) != 0) return std::string("cannot create a pipe: ") + std::strerror(errno);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  char name[] = "gnuplot";
  char* argv[] = {name, nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, name, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  if (spawned != 0) {
    ::close(in[1]);
    return spawned == ENOENT ? "gnuplot is not installed (apt-get install gnuplot-nox)"
                             : std::string("cannot start gnuplot: ") + std::strerror(spawned);
  }
  // gnuplot may exit early on an error: a write to its closed pipe must fail, not kill this process.
  struct sigaction ignore{}, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  bool written = true;
  for (std::size_t at = 0; at < script.size();) {
    const ssize_t n = ::write(in[1], script.data() + at, script.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) { written = false; break; }
    at += static_cast<std::size_t>(n);
  }
  ::close(in[1]);
  ::sigaction(SIGPIPE, &previous, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (!written || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return "gnuplot failed";
  return "";
}

}  // namespace

bool render_figures(const std::vector<Figure>& figures, std::string& error) {
  std::vector<std::filesystem::path> drawn;
  // On failure the earlier run's pictures go too: they would show other numbers than the data beside them.
  auto discard = [&](const std::string& why) {
    std::error_code ec;
    for (const auto& p : drawn) std::filesystem::remove(p, ec);
    for (const Figure& fig : figures) std::filesystem::remove(fig.png, ec);
    error = why + "; plots skipped (and earlier ones removed)";
    return false;
  };
  for (const Figure& fig : figures) {
    std::error_code ec;
    if (fig.png.has_parent_path()) std::filesystem::create_directories(fig.png.parent_path(), ec);
    const std::filesystem::path tmp = temporary_path_for(fig.png);
    const int fd = ::open(tmp.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return discard("cannot write '" + fig.png.string() + "': " + std::strerror(errno));
    drawn.push_back(tmp);
    std::string why = run_gnuplot(gnuplot_script(fig), fd);
    if (why.empty() && (::fsync(fd) != 0 || !ends_with_png_trailer(fd)))
      why = "cannot write '" + fig.png.string() + "': the picture is incomplete (disk full?)";
    if (::close(fd) != 0 && why.empty()) why = "cannot write '" + fig.png.string() + "': " + std::strerror(errno);
    if (!why.empty()) return discard(why);
  }
  try {
    for (const Figure& fig : figures) commit_file(temporary_path_for(fig.png), fig.png);
  } catch (const std::exception& e) {
    return discard(e.what());
  }
  return true;
}

}  // namespace wallforce
