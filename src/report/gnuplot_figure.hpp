#pragma once
// PNG figures drawn by gnuplot (Debian package gnuplot-nox, pngcairo terminal): each figure's data go
// inline into a gnuplot script fed to one gnuplot process (no shell), whose standard output is the PNG.
// Titles and labels may hold a scene's text and are quoted so that gnuplot can never run them.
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

/// `text` as a gnuplot single-quoted string: no escapes or substitutions, control characters as spaces.
std::string gnuplot_quoted(const std::string& text);

/// `text` with gnuplot's enhanced-text markup escaped, so that a user's name prints as written.
std::string gnuplot_plain_text(const std::string& text);

/// The gnuplot script drawing `fig` to standard output; it names no file.
std::string gnuplot_script(const Figure& fig);

/// Draws the figures, each written under a temporary name and renamed once complete; returns false (and
/// leaves no new file) when gnuplot is not installed or fails or a picture cannot be written whole.
bool render_figures(const std::vector<Figure>& figures, std::string& error);

}  // namespace wallforce
