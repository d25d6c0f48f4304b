#pragma once
// PNG figures drawn by gnuplot (Debian package gnuplot-nox, pngcairo terminal): the tool writes each
// figure's data inline into one gnuplot script and runs gnuplot once for all figures.
#include <filesystem>
#include <string>
#include <vector>

namespace wallforce {

struct FigureSeries {
  FigureSeries(std::string label_, std::vector<double> x_, std::vector<double> y_, std::string style_ = "linespoints")
      : label(std::move(label_)), x(std::move(x_)), y(std::move(y_)), style(std::move(style_)) {}
  std::string label;
  std::vector<double> x, y;
  std::string style = "linespoints";  // gnuplot "with" clause
  std::vector<double> x_error, y_error;  // optional error bars (style xerrorbars, yerrorbars or xyerrorbars)
  std::vector<double> y_low, y_high;     // optional band (style filledcurves): drawn between them
};

struct Figure {
  std::filesystem::path png;
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<double> vertical_lines;  // x positions of dashed reference lines
  std::vector<FigureSeries> series;
  std::string key = "inside left top";  // gnuplot legend placement
};

/// The gnuplot script drawing all figures.
std::string gnuplot_script(const std::vector<Figure>& figures);

/// Draws the figures; returns false (and draws nothing) when gnuplot is not installed or fails.
bool render_figures(const std::vector<Figure>& figures, std::string& error);

}  // namespace wallforce
