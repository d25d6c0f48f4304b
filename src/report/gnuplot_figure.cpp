#include "src/report/gnuplot_figure.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "src/base/atomic_file.hpp"

namespace wallforce {
namespace {
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}
}  // namespace

std::string gnuplot_script(const std::vector<Figure>& figures) {
  std::string s = "set terminal pngcairo size 900,640 enhanced font 'DejaVu Sans,12' linewidth 1.5\n";
  for (std::size_t f = 0; f < figures.size(); ++f) {
    const Figure& fig = figures[f];
    for (std::size_t k = 0; k < fig.series.size(); ++k) {
      s += fmt::format("$d{}_{} << EOD\n", f, k);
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
  }
  for (std::size_t f = 0; f < figures.size(); ++f) {
    const Figure& fig = figures[f];
    // Drawn under a temporary name; render_figures renames each PNG once gnuplot has finished.
    s += "reset\nset grid\nset key " + fig.key + " box opaque\n";
    s += "set output " + quoted(temporary_path_for(fig.png).string()) + "\n";
    s += "set title " + quoted(fig.title) + "\nset xlabel " + quoted(fig.x_label) + "\nset ylabel " +
         quoted(fig.y_label) + "\n";
    s += fig.log_x ? "set logscale x\nset format x '10^{%L}'\n" : "unset logscale x\n";
    s += fig.log_y ? "set logscale y\nset format y '10^{%L}'\n" : "unset logscale y\n";
    int arrow = 1;
    for (double x : fig.vertical_lines)
      s += fmt::format("set arrow {} from first {:.10g}, graph 0 to first {:.10g}, graph 1 nohead dashtype 2 lc rgb 'gray40'\n",
                       arrow++, x, x);
    s += "plot ";
    for (std::size_t k = 0; k < fig.series.size(); ++k)
      s += fmt::format("{}$d{}_{} using {} with {} title {}", k ? ", \\\n     " : "", f, k,
                       !fig.series[k].y_low.empty() ? "1:3:4"
                       : fig.series[k].x_error.empty() == fig.series[k].y_error.empty()
                           ? (fig.series[k].x_error.empty() ? "1:2" : "1:2:3:4")
                           : "1:2:3",
                       fig.series[k].style, quoted(fig.series[k].label));
    s += "\nunset output\n";
  }
  return s;
}

bool render_figures(const std::vector<Figure>& figures, std::string& error) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    error = "gnuplot is not installed (apt-get install gnuplot-nox); plots skipped";
    return false;
  }
  for (const Figure& fig : figures)
    if (fig.png.has_parent_path()) std::filesystem::create_directories(fig.png.parent_path());
  FILE* pipe = popen("gnuplot", "w");
  if (!pipe) {
    error = "cannot start gnuplot";
    return false;
  }
  const std::string script = gnuplot_script(figures);
  std::fwrite(script.data(), 1, script.size(), pipe);
  if (pclose(pipe) != 0) {
    error = "gnuplot failed; plots skipped";
    for (const Figure& fig : figures) std::filesystem::remove(temporary_path_for(fig.png));
    return false;
  }
  for (const Figure& fig : figures) commit_file(temporary_path_for(fig.png), fig.png);
  return true;
}

}  // namespace wallforce
