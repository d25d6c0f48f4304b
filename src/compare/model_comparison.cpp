#include "src/compare/model_comparison.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calib/rheology_file.hpp"
#include "core/error.hpp"
#include "src/compare/dem_wall_data.hpp"
#include "calib/closure_file.hpp"
#include "src/compare/prediction_band.hpp"
#include "src/compare/validation_set.hpp"
#include "src/runners/shallow_runner.hpp"
#include "src/runners/wall_runner.hpp"
#include "src/runners/wall_sweep.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/shallow_scene.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce {
namespace {

constexpr ModelKind kAllModels[] = {ModelKind::analytic, ModelKind::steady, ModelKind::shallow, ModelKind::dem};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// One continuum model run on the scene with the comparison's overrides.
/// With `profile`, also the model's flow along the bed (bed_profile.hpp; the nominal run's, not the bands').
ModelAnswer run_continuum(ModelKind kind, const Scene& scene, const ControlVolumeSceneOverrides& overrides,
                          bool profile = false) {
  if (kind == ModelKind::analytic) {
    const ControlVolumeScene wall = build_control_volume_scene(scene, overrides);  // not timed, as the shallow cases' set-up
    const auto start = std::chrono::steady_clock::now();
    const ApproachFlow flow = approach_flow_at(wall, wall.theta);
    const WallForcePrediction p = predict_wall_force(flow, wall.closure);
    ModelAnswer a = answer_from(p, seconds_since(start));
    if (profile) a.profile = analytic_bed_profile(flow, p, wall.closure.mu_zm);
    return a;
  }
  const ShallowCase c = build_shallow_case(scene, overrides);
  if (kind == ModelKind::shallow) {
    const ShallowWallRun run = run_shallow_case(c);
    ModelAnswer a = answer_from(c, run);
    if (profile) a.profile = shallow_bed_profile(c, run);
    return a;
  }
  const SteadyWallRun run = run_steady_case(c);
  ModelAnswer a = answer_from(c, run);
  if (profile) a.profile = steady_bed_profile(c, run);
  return a;
}

/// The DEM data set's record at the scene's slope, if the scene names a data set holding it.
struct DemLookup {
  std::optional<DemWallRecord> record;
  std::string source;
  std::string missing;  // why there is no record
  std::filesystem::path run_file;  // the record's own run (its fields: the profile figures)
};

/// The DEM wall scene run here, in the scene's output folder (resumed when a run is already there).
DemLookup run_dem_here(const Scene& scene, double theta_deg) {
  DemLookup out;
  WallRunOptions options;
  options.folder = build_control_volume_scene(scene).output_dir / "dem_wall" / fmt::format("theta_{:g}", theta_deg);
  options.checkpoint_interval = dem_checkpoint_interval(scene);
  options.resume = true;
  options.particles = false;
  options.provenance = make_provenance("wallforce compare (compare.run_dem)", scene.resolved_toml());
  out.record = run_wall_in_folder(build_wall_dem_config(scene), options).summary;
  out.source = (options.folder / "wall.h5").string();
  out.run_file = options.folder / "wall.h5";
  return out;
}

DemLookup look_up_dem(const CompareSettings& settings, double theta_deg) {
  DemLookup out;
  if (!settings.dem_data) {
    out.missing = "no DEM data set named (compare.dem_data); the DEM wall scene is `wallforce dem wall`";
    return out;
  }
  const DemWallData data = read_dem_wall_data(*settings.dem_data);
  out.source = data.file.string();
  out.record = data.at(theta_deg, settings.dem_theta_tolerance_deg);
  // the slope's first seed's run (the others are in seed_<s>/), the channel its growth stopped at: its fields
  // stand for the slope
  if (out.record) out.run_file = growth_result_file(wall_sweep_run_folder(data.file.parent_path(), out.record->theta_deg));
  if (!out.record) {
    std::string slopes;
    for (const DemWallRecord& r : data.records) slopes += fmt::format("{}{:g}", slopes.empty() ? "" : ", ", r.theta_deg);
    out.missing = fmt::format("no DEM result at {:g} deg in {} (slopes there: {}); run `wallforce dem wall` for it, or "
                              "set compare.run_dem = true",
                              theta_deg, out.source, slopes.empty() ? "none" : slopes);
  }
  return out;
}

// The influence-zone laws' band (the analytic model alone reads them), as a half-width; empty with the note
// where there is none.
std::optional<double> closure_law_band(ModelKind kind, const Scene& scene, const ControlVolumeSceneOverrides& overrides,
                                       const ControlVolumeScene& nominal, std::string& note) {
  if (kind != ModelKind::analytic || nominal.closure.kind != ClosureKind::influence_zone) return 0.0;
  const PredictionBand band = influence_zone_law_band(calib::read_closure_file(nominal.closure_file), nominal.closure,
                                                      [&](const ClosureParameters& c) {
                                                        ControlVolumeSceneOverrides perturbed = overrides;
                                                        perturbed.closure = c;
                                                        return run_continuum(kind, scene, perturbed).Fn;
                                                      });
  note = band.note;
  return band.half_width;
}

void add_band(ModelAnswer& answer, ModelKind kind, const Scene& scene, const ControlVolumeSceneOverrides& overrides,
              const ControlVolumeScene& nominal, const CompareSettings& settings, BandPolicy policy) {
  if (policy == BandPolicy::none) {
    answer.band_note = "bands not requested";
    return;
  }
  if (nominal.rheology_file.empty()) {
    answer.band_note = "no band: the rheology comes from the scene's law keys, without a fit covariance";
    return;
  }
  const std::optional<calib::RheologyUncertainty> u = calib::read_rheology_uncertainty(nominal.rheology_file);
  if (!u) {
    answer.band_note = "no band: the rheology file holds no fit covariance (/fits)";
    return;
  }
  const double cost = 2.0 * static_cast<double>(u->names.size()) * answer.wall_seconds;
  if (policy == BandPolicy::cheap && cost > settings.band_cost_limit) {
    answer.band_note = fmt::format("band not computed: {} more runs (about {:.2g} s); compare.bands = 'all' or --bands all",
                                   2 * u->names.size(), cost);
    return;
  }
  const PredictionBand band = prediction_band(*u, nominal.rheology, [&](const calib::Rheology& r) {
    ControlVolumeSceneOverrides perturbed = overrides;
    perturbed.rheology = r;
    return run_continuum(kind, scene, perturbed).Fn;
  });
  std::string closure_note;
  const std::optional<double> closure_band = closure_law_band(kind, scene, overrides, nominal, closure_note);
  if (band.half_width && closure_band) {
    answer.Fn_band = std::hypot(*band.half_width, *closure_band);  // independent fits: variances add
    answer.band_note = closure_note.empty() ? band.note : band.note + " and the " + closure_note;
  } else {
    answer.band_note = band.half_width ? closure_note : band.note;
  }
}

}  // namespace

const char* model_name(ModelKind k) {
  switch (k) {
    case ModelKind::analytic: return "analytic";
    case ModelKind::steady: return "steady";
    case ModelKind::shallow: return "shallow";
    case ModelKind::dem: return "dem";
  }
  return "";
}

double relative_difference(const ModelAnswer& a, const ModelAnswer& reference) {
  return (a.Fn - reference.Fn) / std::abs(reference.Fn);
}

std::vector<ModelKind> parse_model_list(const std::string& list) {
  std::vector<ModelKind> kinds;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    bool known = false;
    for (ModelKind k : kAllModels)
      if (name == model_name(k)) {
        kinds.push_back(k);
        known = true;
      }
    if (!known)
      throw InputError("--models '" + list + "': unknown model '" + name + "'; known: analytic, steady, shallow, dem");
  }
  if (kinds.empty()) throw InputError("--models: name at least one model (analytic, steady, shallow, dem)");
  return kinds;
}

ModelComparison compare_models(const Scene& scene, const CompareRequest& request) {
  const CompareSettings settings = build_compare_settings(scene);
  const BandPolicy policy = request.bands.value_or(settings.bands);
  ModelComparison out;
  out.theta_deg = scene.real("slope.theta_deg");

  bool wants_dem = false;
  for (ModelKind k : request.models) wants_dem = wants_dem || k == ModelKind::dem;
  DemLookup dem = (wants_dem || settings.inflow == InflowSource::dem) ? look_up_dem(settings, out.theta_deg)
                                                                       : DemLookup{};
  bool ran_dem = false;
  if (wants_dem && !dem.record && settings.run_dem) {
    dem = run_dem_here(scene, out.theta_deg);
    ran_dem = true;
  }
  ControlVolumeSceneOverrides overrides;
  if (settings.inflow == InflowSource::dem && dem.record) {
    const DemWallRecord& r = *dem.record;
    overrides.inflow = ControlVolumeSceneOverrides::Inflow{r.h1, r.u1, r.phi1, r.H};
    out.inflow = fmt::format("DEM control flow, undisturbed by the wall ({}): h1 = {:.4g} m, u1 = {:.4g} m/s, phi1 = {:.4g}, H = {:.4g} m",
                             dem.source, r.h1, r.u1, r.phi1, r.H);
  } else {
    out.inflow = "the scene's inflow rule (" + scene.text("inflow.rule") + ")" +
                 (settings.inflow == InflowSource::dem && settings.dem_data ? "; " + dem.missing : std::string());
  }

  std::optional<ControlVolumeScene> nominal;  // built once (it reads the rheology file), inside the try: it may refuse the slope
  for (ModelKind kind : request.models) {
    try {
      if (!nominal) nominal.emplace(build_control_volume_scene(scene, overrides));
      if (kind == ModelKind::dem) {
        if (!dem.record) throw ModelDomainError(dem.missing);
        ModelAnswer a = answer_from(*dem.record, nominal->closure, nominal->g, dem.source);
        a.recorded_cost = !ran_dem;
        std::string why;
        a.profile = read_dem_bed_profile(dem.run_file, why);
        out.answers.push_back(a);
      } else {
        ModelAnswer a = run_continuum(kind, scene, overrides, true);
        add_band(a, kind, scene, overrides, *nominal, settings, policy);
        out.answers.push_back(a);
      }
    } catch (const ModelDomainError& e) {  // one model without an answer does not stop the others
      ModelAnswer none;
      none.model = model_name(kind);
      none.no_answer = e.what();
      out.answers.push_back(none);
    }
  }
  bool any = false;
  for (const ModelAnswer& a : out.answers) any = any || !a.no_answer;
  if (!any)
    throw ModelDomainError("no model has an answer for this scene; first reason: " + *out.answers.front().no_answer);
  const std::string reference = request.reference.value_or("dem");
  for (std::size_t i = 0; i < out.answers.size(); ++i)
    if (out.answers[i].model == reference) out.reference = i;
  if (request.reference) {
    if (!out.reference) throw InputError("--reference '" + reference + "' is not among the models compared");
    if (out.answers[*out.reference].no_answer)
      throw ModelDomainError("the reference model " + reference + " has no answer: " + *out.answers[*out.reference].no_answer);
  } else if (out.reference && out.answers[*out.reference].no_answer) {
    out.reference.reset();
  }
  return out;
}

ModelComparison compare_within_tolerance(const Scene& scene, double tolerance, std::optional<BandPolicy> bands) {
  const CompareSettings settings = build_compare_settings(scene);
  if (!settings.validation_set)
    throw InputError("--tolerance needs a validation set: set compare.validation_set (made by `wallforce "
                     "cross-validate --record`)");
  const double theta = scene.real("slope.theta_deg");
  const DemLookup dem = settings.dem_data ? look_up_dem(settings, theta) : DemLookup{};
  const ModelChoice choice = choose_model(read_validation_set(*settings.validation_set), theta, tolerance,
                                          dem.record.has_value());
  if (!choice.model) throw ModelDomainError(choice.reason);
  CompareRequest request;
  request.models = parse_model_list(*choice.model);
  request.bands = bands;
  ModelComparison out = compare_models(scene, request);
  out.selection = choice.reason;
  return out;
}

std::string comparison_json(const ModelComparison& c) {
  nlohmann::ordered_json j;
  j["theta_deg"] = c.theta_deg;
  j["inflow"] = c.inflow;
  if (c.selection) j["selection"] = *c.selection;
  j["reference"] = c.reference ? nlohmann::json(c.answers[*c.reference].model) : nlohmann::json(nullptr);
  j["models"] = nlohmann::json::array();
  const auto optional = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  for (const ModelAnswer& a : c.answers) {
    nlohmann::ordered_json m;
    m["model"] = a.model;
    if (a.no_answer) {
      m["no_answer"] = *a.no_answer;
      j["models"].push_back(m);
      continue;
    }
    m["Fn"] = a.Fn;
    m["Fn_band"] = optional(a.Fn_band);
    m["band_note"] = a.band_note;
    m["Ft"] = optional(a.Ft);
    m["F_dyn"] = a.F_dyn;
    m["F_pressure"] = a.F_pressure;
    m["F_weight_friction"] = a.F_weight_friction;
    m["L"] = a.L;
    m["cv_length"] = optional(a.cv_length);
    m["cv_mass"] = optional(a.cv_mass);
    m["alpha_zm_deg"] = a.alpha_zm_deg;
    m["I"] = a.I;
    m["Fn_over_F0hydro"] = a.Fn / a.F0_hydro;
    m["relative_difference"] =
        c.reference ? nlohmann::json(relative_difference(a, c.answers[*c.reference])) : nlohmann::json(nullptr);
    m["wall_seconds"] = a.wall_seconds;
    m["recorded_cost"] = a.recorded_cost;
    if (!a.note.empty()) m["note"] = a.note;
    if (!a.source.empty()) m["source"] = a.source;
    j["models"].push_back(m);
  }
  return j.dump(2);
}

std::string comparison_table(const ModelComparison& c) {
  std::string s = fmt::format("theta = {:g} deg; incoming flow: {}\n", c.theta_deg, c.inflow);
  if (c.selection) s += "selected " + *c.selection + "\n";
  s += fmt::format("{:<9} {:>10} {:>9} {:>8} {:>10} {:>10} {:>10} {:>9} {:>7} {:>8} {:>9} {:>10}\n", "model", "Fn N/m",
                   "+- 95%", "Ft N/m", "F_dyn", "F_press", "F_w-f", "L m", "a_zm", "Fn/F0h",
                   c.reference ? "vs " + c.answers[*c.reference].model : std::string("diff"), "wall s");
  std::string notes;
  for (const ModelAnswer& a : c.answers) {
    if (a.no_answer) {
      s += fmt::format("{:<9} no answer: {}\n", a.model, *a.no_answer);
      continue;
    }
    s += fmt::format("{:<9} {:>10.4g} {:>9} {:>8} {:>10.4g} {:>10.4g} {:>10.4g} {:>9.4g} {:>7.3g} {:>8.3g} {:>9} {:>10}\n",
                     a.model, a.Fn, a.Fn_band ? fmt::format("{:.2g}", *a.Fn_band) : "-",
                     a.Ft ? fmt::format("{:.3g}", *a.Ft) : "-", a.F_dyn, a.F_pressure, a.F_weight_friction, a.L,
                     a.alpha_zm_deg, a.Fn / a.F0_hydro,
                     c.reference ? fmt::format("{:+.1f} %", 100 * relative_difference(a, c.answers[*c.reference])) : "-",
                     fmt::format("{:.3g}{}", a.wall_seconds, a.recorded_cost ? "*" : ""));
    if (!a.note.empty()) notes += fmt::format("  {}: {}\n", a.model, a.note);
    if (!a.band_note.empty()) notes += fmt::format("  {}: {}\n", a.model, a.band_note);
    if (a.recorded_cost)
      notes += fmt::format("  {}: read from {}; * = wall time the recorded run cost\n", a.model, a.source);
  }
  return s + notes;
}

}  // namespace wallforce
