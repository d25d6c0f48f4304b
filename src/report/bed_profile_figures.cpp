#include "src/report/bed_profile_figures.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace wallforce {

std::vector<double> running_mean(const std::vector<double>& v, std::size_t half_width) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t a = i >= half_width ? i - half_width : 0, b = std::min(v.size(), i + half_width + 1);
    double sum = 0.0;
    for (std::size_t j = a; j < b; ++j) sum += v[j];
    out[i] = sum / static_cast<double>(b - a);
  }
  return out;
}

namespace {

/// The points of (x, y) with x >= x_min.
FigureSeries cropped(const std::string& label, const std::vector<double>& x, const std::vector<double>& y,
                     double x_min, const std::string& style) {
  std::vector<double> cx, cy;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (x[i] >= x_min) {
      cx.push_back(x[i]);
      cy.push_back(y[i]);
    }
  return FigureSeries(label, cx, cy, style);
}

// The DEM's basal bins are 2 d wide; 5 bins each side average its friction over about 20 d.
constexpr std::size_t kFrictionHalfWidth = 5;

}  // namespace

std::vector<Figure> bed_profile_figures(const ComparisonSweep& sweep, const std::filesystem::path& folder) {
  const char* colors[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"};
  std::vector<Figure> figures;
  for (const ModelComparison& c : sweep.slopes) {
    const auto dem = std::find_if(c.answers.begin(), c.answers.end(),
                                  [](const ModelAnswer& a) { return a.model == "dem" && a.profile; });
    if (dem == c.answers.end()) continue;
    double span = 0.0;
    for (const ModelAnswer& a : c.answers)
      if (!a.no_answer) span = std::max({span, a.cv_length.value_or(0.0), a.L});
    const double x_min = -1.5 * span;
    const std::string slope = fmt::format("{:g}", c.theta_deg);
    Figure surface{folder / (kSurfaceFigurePrefix + slope + ".png"),
                   "Free surface and dead zone upstream of the wall, {/Symbol q} = " + slope + " deg",
                   "x from the wall (m)", "height above the bed (m)", false, false, {}, {}, "inside left top"};
    Figure friction{folder / (kFrictionFigurePrefix + slope + ".png"),
                    "Basal friction {/Symbol t}/{/Symbol s} along the bed, {/Symbol q} = " + slope + " deg",
                    "x from the wall (m)", "{/Symbol t} / {/Symbol s}", false, false, {}, {}, "inside left bottom"};
    if (dem->cv_length) {  // the DEM budget's S1, in undisturbed flow
      surface.vertical_lines.push_back(-*dem->cv_length);
      friction.vertical_lines.push_back(-*dem->cv_length);
    }
    const BedProfile& d = *dem->profile;
    surface.series.push_back(cropped("DEM surface", d.x, d.surface, x_min, "lines lw 2 lc rgb 'black'"));
    surface.series.push_back(cropped("DEM dead zone", d.x, d.dead_zone, x_min, "lines lw 2 dt 2 lc rgb 'black'"));
    friction.series.push_back(cropped("DEM (20 d running mean)", d.friction_x, running_mean(d.friction, kFrictionHalfWidth),
                                      x_min, "lines lw 2 lc rgb 'black'"));
    std::size_t color_index = 0;
    for (const ModelAnswer& a : c.answers) {
      if (a.model == "dem" || a.no_answer || !a.profile) continue;
      const std::string color = fmt::format("lc rgb '{}'", colors[color_index++ % std::size(colors)]);
      const BedProfile& p = *a.profile;
      surface.series.push_back(cropped(a.model + " surface", p.x, p.surface, x_min, "lines lw 1.5 " + color));
      surface.series.push_back(cropped(a.model + " dead zone", p.x, p.dead_zone, x_min, "lines lw 1.5 dt 2 " + color));
      friction.series.push_back(cropped(a.model, p.friction_x, p.friction, x_min, "lines lw 1.5 " + color));
    }
    figures.push_back(surface);
    figures.push_back(friction);
  }
  return figures;
}

}  // namespace wallforce
