#include "src/report/comparison_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/hdf5_file.hpp"
#include "src/report/bed_profile_figures.hpp"

namespace wallforce {
namespace {

struct AnswerField {
  const char* name;
  const char* unit;
  double (*value)(const ModelAnswer&, const ModelComparison&);
};

const std::vector<AnswerField>& answer_fields() {
  static const std::vector<AnswerField> fields = {
      {"theta_deg", "deg", [](const ModelAnswer&, const ModelComparison& c) { return c.theta_deg; }},
      {"I", "1", [](const ModelAnswer& a, const ModelComparison&) { return a.I; }},
      {"Fn", "N/m", [](const ModelAnswer& a, const ModelComparison&) { return a.Fn; }},
      {"Fn_band", "N/m", [](const ModelAnswer& a, const ModelComparison&) { return a.Fn_band.value_or(NAN); }},
      {"Ft", "N/m", [](const ModelAnswer& a, const ModelComparison&) { return a.Ft.value_or(NAN); }},
      {"F_dyn", "N/m", [](const ModelAnswer& a, const ModelComparison&) { return a.F_dyn; }},
      {"F_pressure", "N/m", [](const ModelAnswer& a, const ModelComparison&) { return a.F_pressure; }},
      {"F_weight_friction", "N/m", [](const ModelAnswer& a, const ModelComparison&) { return a.F_weight_friction; }},
      {"L", "m", [](const ModelAnswer& a, const ModelComparison&) { return a.L; }},
      {"cv_length", "m", [](const ModelAnswer& a, const ModelComparison&) { return a.cv_length.value_or(NAN); }},
      {"cv_mass", "kg/m", [](const ModelAnswer& a, const ModelComparison&) { return a.cv_mass.value_or(NAN); }},
      {"alpha_zm_deg", "deg", [](const ModelAnswer& a, const ModelComparison&) { return a.alpha_zm_deg; }},
      {"F0_hydro", "N/m", [](const ModelAnswer& a, const ModelComparison&) { return a.F0_hydro; }},
      {"Fn_over_F0hydro", "1", [](const ModelAnswer& a, const ModelComparison&) { return a.Fn / a.F0_hydro; }},
      {"relative_difference", "1",
       [](const ModelAnswer& a, const ModelComparison& c) {
         return c.reference ? relative_difference(a, c.answers[*c.reference]) : NAN;
       }},
      {"wall_seconds", "s", [](const ModelAnswer& a, const ModelComparison&) { return a.wall_seconds; }},
  };
  return fields;
}

std::vector<double> column(const ModelSeries& s, const AnswerField& f) {
  std::vector<double> v;
  for (std::size_t i = 0; i < s.answers.size(); ++i) v.push_back(f.value(*s.answers[i], *s.slopes[i]));
  return v;
}

std::vector<double> column(const ModelSeries& s, const char* name) {
  for (const AnswerField& f : answer_fields())
    if (std::string(f.name) == name) return column(s, f);
  throw std::logic_error(std::string("no comparison field ") + name);
}

}  // namespace

std::vector<Figure> comparison_figures(const ComparisonSweep& sweep, const std::filesystem::path& folder,
                                       const std::string& title) {
  Figure ratio{folder / "fn_over_f0_vs_I.png", "F_n / F_0^{hydro} against I (cf. Fig. 8b) - " + gnuplot_plain_text(title),
               "inertial number I", "F_n / F_0^{hydro}", true, false, {}, {}, "inside left top"};
  Figure force{folder / "fn_vs_theta.png", "Normal force on the wall - " + gnuplot_plain_text(title), "slope {/Symbol q} (deg)",
               "F_n (N/m)", false, false, {}, {}, "inside left top"};
  Figure speed{folder / "speed_vs_error.png", "Speed against error (reference: DEM) - " + gnuplot_plain_text(title),
               "wall time of one answer (s)", "|F_n - F_n^{DEM}| / F_n^{DEM}", true, true, {}, {}, "inside left bottom"};
  int point_type = 4;
  const char* colors[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"};
  std::size_t color_index = 0;
  for (const ModelSeries& s : series_by_model(sweep)) {
    const std::vector<double> I = column(s, "I"), theta = column(s, "theta_deg"), Fn = column(s, "Fn"),
                              F0 = column(s, "F0_hydro"), band = column(s, "Fn_band");
    std::vector<double> ratio_y, low, high, force_low, force_high;
    bool has_band = true;
    for (std::size_t i = 0; i < Fn.size(); ++i) {
      ratio_y.push_back(Fn[i] / F0[i]);
      has_band = has_band && std::isfinite(band[i]);
      low.push_back((Fn[i] - band[i]) / F0[i]);
      high.push_back((Fn[i] + band[i]) / F0[i]);
      force_low.push_back(Fn[i] - band[i]);
      force_high.push_back(Fn[i] + band[i]);
    }
    if (s.model == "dem") {
      std::vector<double> ratio_error, force_error;
      for (std::size_t i = 0; i < Fn.size(); ++i) {
        ratio_error.push_back(band[i] / F0[i]);
        force_error.push_back(band[i]);
      }
      FigureSeries points("DEM (95 % CI)", I, ratio_y, "yerrorbars pt 7 ps 1.2 lc rgb 'black'");
      points.y_error = ratio_error;
      ratio.series.push_back(points);
      FigureSeries forces("DEM (95 % CI)", theta, Fn, "yerrorbars pt 7 ps 1.2 lc rgb 'black'");
      forces.y_error = force_error;
      force.series.push_back(forces);
      continue;
    }
    const std::string color = fmt::format("lc rgb '{}'", colors[color_index++ % std::size(colors)]);
    const std::string fill = "filledcurves fs transparent solid 0.2 noborder " + color;
    if (has_band) {
      FigureSeries b(s.model + " 95 % band", I, ratio_y, fill);
      b.y_low = low;
      b.y_high = high;
      ratio.series.push_back(b);
      FigureSeries fb(s.model + " 95 % band", theta, Fn, fill);
      fb.y_low = force_low;
      fb.y_high = force_high;
      force.series.push_back(fb);
    }
    const std::string line = fmt::format("linespoints pt {} ps 0.9 {}", point_type, color);
    ratio.series.emplace_back(s.model, I, ratio_y, line);
    force.series.emplace_back(s.model, theta, Fn, line);
    std::vector<double> seconds, error;
    const std::vector<double> rel = column(s, "relative_difference"), t = column(s, "wall_seconds");
    for (std::size_t i = 0; i < rel.size(); ++i)
      if (std::isfinite(rel[i]) && s.slopes[i]->reference &&
          s.slopes[i]->answers[*s.slopes[i]->reference].model == "dem") {
        seconds.push_back(t[i]);
        error.push_back(std::max(std::abs(rel[i]), 1e-4));  // a log axis cannot show 0
      }
    if (!seconds.empty()) speed.series.emplace_back(s.model, seconds, error, fmt::format("points pt {} ps 1.3 {}", point_type, color));
    point_type += 2;
  }
  std::vector<Figure> figures = {ratio, force};
  if (!speed.series.empty()) figures.push_back(speed);
  for (Figure& f : bed_profile_figures(sweep, folder)) figures.push_back(std::move(f));
  return figures;
}

std::string comparison_sweep_csv(const ComparisonSweep& sweep) {
  std::string out = "model";
  for (const AnswerField& f : answer_fields()) out += std::string(",") + f.name;
  out += "\n";
  for (const ModelComparison& c : sweep.slopes)
    for (const ModelAnswer& a : c.answers) {
      if (a.no_answer) continue;
      out += a.model;
      for (const AnswerField& f : answer_fields()) out += fmt::format(",{:.10g}", f.value(a, c));
      out += "\n";
    }
  return out;
}

std::string comparison_sweep_json(const ComparisonSweep& sweep) {
  nlohmann::ordered_json j;
  j["slopes"] = nlohmann::json::array();
  for (const ModelComparison& c : sweep.slopes) j["slopes"].push_back(nlohmann::ordered_json::parse(comparison_json(c)));
  j["skipped"] = nlohmann::json::array();
  for (const auto& [theta, reason] : sweep.skipped) j["skipped"].push_back({{"theta_deg", theta}, {"reason", reason}});
  return j.dump(2);
}

ComparisonFiles write_comparison_outputs(const ComparisonSweep& sweep, const std::filesystem::path& folder,
                                         const std::string& title, const Provenance& provenance) {
  std::filesystem::create_directories(folder);
  ComparisonFiles files;
  files.h5 = folder / "comparison.h5";
  files.csv = folder / "comparison.csv";
  OutputSet set;  // the file and the table appear together
  Hdf5Writer file(files.h5, &set);
  write_provenance(file, provenance);
  file.set_attribute("/", "schema", "wallforce.comparison");
  file.set_attribute("/", "schema_version", 1.0);
  std::vector<std::string> names;
  for (const ModelSeries& s : series_by_model(sweep)) {
    names.push_back(s.model);
    for (const AnswerField& f : answer_fields())
      file.write_dataset("/models/" + s.model + "/" + f.name, column(s, f), f.unit, "");
  }
  file.write_strings("/models/names", names);
  std::vector<double> skipped_theta;
  std::vector<std::string> skipped_reason;
  for (const auto& [theta, reason] : sweep.skipped) {
    skipped_theta.push_back(theta);
    skipped_reason.push_back(reason);
  }
  file.write_dataset("/skipped/theta_deg", skipped_theta, "deg", "slopes where no model answered");
  file.write_strings("/skipped/reason", skipped_reason);
  file.commit();
  write_text_file_atomically(files.csv, comparison_sweep_csv(sweep), &set);
  set.publish();
  const std::vector<Figure> figures = comparison_figures(sweep, folder, title);
  if (render_figures(figures, files.figure_error))
    for (const Figure& f : figures) files.figures.push_back(f.png);
  return files;
}

}  // namespace wallforce
