#include <fmt/format.h>

#include <iostream>
#include <toml.hpp>

#include "core/error.hpp"
#include "core/folder_lock.hpp"
#include "src/cli/commands.hpp"
#include "src/cli/progress_line.hpp"
#include "src/compare/comparison_sweep.hpp"
#include "src/compare/dem_wall_data.hpp"
#include "src/report/comparison_output.hpp"
#include "src/report/bed_profile_figures.hpp"
#include "src/report/cross_validation_report.hpp"
#include "core/atomic_file.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce::cli {
namespace {

std::optional<BandPolicy> parse_bands(const std::optional<std::string>& bands) {
  if (!bands) return std::nullopt;
  if (*bands == "none") return BandPolicy::none;
  if (*bands == "cheap") return BandPolicy::cheap;
  if (*bands == "all") return BandPolicy::all;
  throw InputError("--bands '" + *bands + "': allowed none, cheap, all");
}

CompareRequest make_request(const Scene& scene, const std::optional<std::string>& models,
                            const std::optional<std::string>& reference, const std::optional<std::string>& bands) {
  CompareRequest request;
  request.models = parse_model_list(models.value_or(scene.has("compare.dem_data") ? "analytic,steady,shallow,dem"
                                                                                   : "analytic,steady,shallow"));
  request.reference = reference;
  request.bands = parse_bands(bands);
  return request;
}

std::function<Scene(double)> scene_at(const SceneInput& input) {
  return [input](double theta_deg) {
    std::vector<std::string> overrides = input.overrides;
    overrides.push_back(fmt::format("slope.theta_deg={:.17g}", theta_deg));
    return Scene::load(scene_keys(), input.file, overrides);
  };
}

}  // namespace

int run_compare(const SceneInput& input, const CompareOptions& o, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  if (o.tolerance && o.models)
    throw InputError("--tolerance chooses the model from the validation set; drop --models (or --tolerance)");
  if (o.tolerance && !(*o.tolerance > 0.0)) throw InputError("--tolerance: allowed > 0 (a relative error, e.g. 0.1)");
  std::function<ModelComparison(const Scene&)> compare;
  if (o.tolerance) {
    const std::optional<BandPolicy> bands = parse_bands(o.bands);
    compare = [tolerance = *o.tolerance, bands](const Scene& s) { return compare_within_tolerance(s, tolerance, bands); };
  } else {
    const CompareRequest request = make_request(scene, o.models, o.reference, o.bands);
    compare = [request](const Scene& s) { return compare_models(s, request); };
  }
  if (!o.sweep) {
    const ModelComparison comparison = compare(scene);
    std::cout << (json ? comparison_json(comparison) + "\n" : comparison_table(comparison));
    return 0;
  }
  const std::filesystem::path folder =
      o.out_dir ? std::filesystem::path(*o.out_dir) : build_control_volume_scene(scene).output_dir / "compare";
  const FolderLock lock(folder);  // one run per output folder, refused before the sweep
  ProgressLine progress("compare", "");
  const ComparisonSweep sweep =
      compare_sweep(scene_at(input), parse_sweep_spec(*o.sweep), compare, [&](double f) { progress.update(f, 0.0); });
  progress.finish();
  if (sweep.slopes.empty())
    throw ModelDomainError("no slope of " + *o.sweep + " has an answer; first reason: " + sweep.skipped.front().second);
  const ControlVolumeScene wall = build_control_volume_scene(scene);
  const ComparisonFiles files =
      write_comparison_outputs(sweep, folder, wall.name, make_provenance(input.command_line, scene.resolved_toml()));
  for (const auto& [theta, reason] : sweep.skipped)
    std::cerr << fmt::format("warning: theta = {:g} deg skipped: {}\n", theta, reason);
  if (!files.figure_error.empty()) std::cerr << "warning: " << files.figure_error << "\n";
  if (json) {
    std::cout << comparison_sweep_json(sweep) << "\n";
    return 0;
  }
  for (const ModelComparison& c : sweep.slopes) std::cout << comparison_table(c) << "\n";
  std::cout << "  " << files.csv.string() << "\n  " << files.h5.string() << "\n";
  for (const auto& p : files.figures) std::cout << "  " << p.string() << "\n";
  return 0;
}

int run_cross_validate(const SceneInput& input, const CrossValidateOptions& o, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  if (!scene.has("compare.dem_data"))
    scene.fail("compare.dem_data", "cross-validation measures every model against the DEM: name its data set");
  CompareRequest request = make_request(scene, o.models, std::string("dem"), o.bands.value_or("all"));
  bool has_dem = false;
  for (ModelKind k : request.models) has_dem = has_dem || k == ModelKind::dem;
  if (!has_dem) request.models.push_back(ModelKind::dem);
  const std::filesystem::path report = o.report;
  const std::filesystem::path figures_dir = report.parent_path() / report.stem();
  const FolderLock lock(figures_dir);  // one run per report, refused before the sweep
  ProgressLine progress("cross-validate", "");
  const ComparisonSweep sweep = compare_sweep(
      scene_at(input), parse_sweep_spec(o.sweep), [&](const Scene& s) { return compare_models(s, request); },
      [&](double f) { progress.update(f, 0.0); });
  progress.finish();
  if (sweep.slopes.empty())
    throw ModelDomainError("no slope of " + o.sweep + " has an answer; first reason: " + sweep.skipped.front().second);
  ComparisonSweep heldout;
  if (const std::optional<std::filesystem::path> held = build_compare_settings(scene).dem_heldout) {
    // Every slope of the held-out set, each compared with its own record: the scene re-read with
    // compare.dem_data naming the held-out set (as written, so it resolves against the same scene file).
    std::vector<double> thetas;
    for (const DemWallRecord& r : read_dem_wall_data(*held).records) thetas.push_back(r.theta_deg);
    SceneInput held_input = input;
    held_input.overrides.push_back("compare.dem_data=" + toml::format(toml::value(scene.text("compare.dem_heldout"))));
    heldout = compare_sweep(scene_at(held_input), thetas, [&](const Scene& s) { return compare_models(s, request); });
  }
  const ControlVolumeScene wall = build_control_volume_scene(scene);
  const Provenance provenance = make_provenance(input.command_line, scene.resolved_toml());
  const ComparisonFiles files = write_comparison_outputs(sweep, figures_dir, wall.name, provenance);
  if (!files.figure_error.empty()) std::cerr << "warning: " << files.figure_error << "\n";
  std::vector<std::filesystem::path> drawn = files.figures;
  std::string held_error;  // the held-out slopes' profiles beside the reference slopes'
  const std::vector<Figure> held_figures = bed_profile_figures(heldout, figures_dir);
  if (!held_figures.empty()) {
    if (render_figures(held_figures, held_error))
      for (const Figure& f : held_figures) drawn.push_back(f.png);
    else
      std::cerr << "warning: " << held_error << "\n";
  }
  std::vector<std::string> figures;
  for (const auto& p : drawn) figures.push_back((report.stem() / p.filename()).string());
  const std::string rheology = wall.rheology.describe() + (wall.rheology_file.empty() ? "" : " from " + wall.rheology_file.string());
  write_text_file_atomically(report, cross_validation_markdown(sweep, heldout, wall.name, input.command_line, figures));
  std::vector<std::string> written = {report.string(), files.h5.string()};
  for (const auto& p : drawn) written.push_back(p.string());
  if (o.record) {
    write_validation_set(*o.record, validation_set_from(sweep, rheology, scene.text("compare.dem_data")), provenance);
    written.push_back(*o.record);
  }
  if (json) {
    std::cout << cross_validation_json(sweep, heldout, written) << "\n";
  } else {
    for (const std::string& w : written) std::cout << "  " << w << "\n";
  }
  return 0;
}

}  // namespace wallforce::cli
