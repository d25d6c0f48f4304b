#include "src/report/sweep_output.hpp"

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/hdf5_file.hpp"
#include "src/report/gnuplot_figure.hpp"
#include "src/report/prediction_fields.hpp"

namespace wallforce {
namespace {

std::vector<double> column(const SlopeSweep& sweep, const char* name) {
  for (const PredictionField& field : prediction_fields())
    if (std::string(field.name) == name) {
      std::vector<double> values;
      for (const SweepPoint& p : sweep.points) values.push_back(field.value(p.flow, p.prediction));
      return values;
    }
  throw std::logic_error(std::string("no prediction field ") + name);
}

std::vector<Figure> sweep_figures(const SlopeSweep& sweep, const ControlVolumeScene& scene, const std::filesystem::path& folder) {
  const std::vector<double> theta = column(sweep, "theta_deg");
  const std::vector<double> I = column(sweep, "I");
  const double theta_max_deg = scene.rheology.law().theta_max * 180.0 / M_PI;
  const std::string who = gnuplot_plain_text(scene.name) + ": control-volume model, closure " +
                          closure_kind_name(scene.closure.kind);
  Figure a{folder / "fn_vs_theta.png", "Normal force on the wall (cf. Fig. 8a) - " + who, "slope {/Symbol q} (deg)",
           "force per unit width (N/m)", false, false, {theta_max_deg}, {}, "inside left top"};
  a.series = {{"F_n", theta, column(sweep, "Fn"), "linespoints pt 7 ps 0.8"},
              {"F_{weight-friction}", theta, column(sweep, "F_weight_friction"), "lines dashtype 2"},
              {"F_{pressure}", theta, column(sweep, "F_pressure"), "lines dashtype 3"},
              {"F_{dyn}", theta, column(sweep, "F_dyn"), "lines dashtype 4"}};
  Figure b{folder / "fn_over_f0_vs_I.png", "Rescaled force (cf. Fig. 8b) - " + who, "inertial number I",
           "F_n / F_0", true, true, {}, {}, "inside right top"};
  b.series = {{"F_n / F_0^{hydro}", I, column(sweep, "Fn_over_F0hydro"), "linespoints pt 7 ps 0.8"},
              {"F_n / F_0^{dyn}", I, column(sweep, "Fn_over_F0dyn"), "linespoints pt 5 ps 0.8"}};
  Figure c{folder / "ry_vs_I.png", "Bed reaction (cf. Fig. 8c) - " + who, "inertial number I",
           "force per unit width (N/m)", true, false, {}, {}, "inside right top"};
  c.series = {{"R_y (Eq. 13, F_t = 0)", I, column(sweep, "R_y"), "linespoints pt 7 ps 0.8"},
              {"P_y", I, column(sweep, "P_y"), "lines dashtype 2"},
              {"-{/Symbol b}{/Symbol r}_1u_1^2h_1{/Symbol d}_u sin{/Symbol a}", I, column(sweep, "momentum_y"),
               "lines dashtype 3"}};
  return {a, b, c};
}

}  // namespace

std::string sweep_csv(const SlopeSweep& sweep) {
  std::string out;
  for (const PredictionField& field : prediction_fields())
    out += fmt::format("{}{}", out.empty() ? "" : ",", field.name);
  out += "\n";
  for (const SweepPoint& p : sweep.points) {
    std::string row;
    for (const PredictionField& field : prediction_fields())
      row += fmt::format("{}{:.10g}", row.empty() ? "" : ",", field.value(p.flow, p.prediction));
    out += row + "\n";
  }
  return out;
}

SweepFiles write_sweep_outputs(const SlopeSweep& sweep, const ControlVolumeScene& scene, const std::filesystem::path& folder,
                               const Provenance& provenance) {
  SweepFiles files;
  files.csv = folder / "sweep.csv";
  files.hdf5 = folder / "sweep.h5";
  OutputSet set;  // the table and the file appear together, or neither replaces its predecessor
  write_text_file_atomically(files.csv, sweep_csv(sweep), &set);

  Hdf5Writer h5(files.hdf5, &set);
  write_provenance(h5, provenance);
  h5.set_attribute("/", "schema", "wallforce.sweep");
  h5.set_attribute("/", "schema_version", 1.0);
  h5.set_attribute("/sweep", "model", "control_volume");
  h5.set_attribute("/sweep", "rheology", scene.rheology.describe());
  for (const PredictionField& field : prediction_fields())
    h5.write_dataset(std::string("/sweep/") + field.name, column(sweep, field.name), field.unit, field.doc);
  std::vector<double> skipped_theta;
  std::vector<std::string> skipped_reason;
  for (const SkippedSlope& s : sweep.skipped) {
    skipped_theta.push_back(s.theta * 180.0 / M_PI);
    skipped_reason.push_back(s.reason);
  }
  h5.write_dataset("/skipped/theta_deg", skipped_theta, "deg", "slopes outside the model's domain");
  h5.write_strings("/skipped/reason", skipped_reason);
  h5.commit();
  set.publish();

  if (!sweep.points.empty()) {
    const std::vector<Figure> figures = sweep_figures(sweep, scene, folder);
    if (render_figures(figures, files.plot_warning))
      for (const Figure& f : figures) files.pngs.push_back(f.png);
  }
  return files;
}

}  // namespace wallforce
