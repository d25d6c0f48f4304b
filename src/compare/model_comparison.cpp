#include "src/compare/model_comparison.hpp"

#include <fmt/format.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>

#include "src/base/error.hpp"
#include "src/runners/shallow_runner.hpp"
#include "src/scene/shallow_scene.hpp"
#include "src/scene/wall_scene.hpp"

namespace wallforce {
namespace {

const char* model_name(ModelKind k) {
  switch (k) {
    case ModelKind::analytic:
      return "analytic";
    case ModelKind::shallow:
      return "shallow";
    case ModelKind::steady:
      return "steady";
  }
  return "";
}

double relative_difference(const ModelAnswer& a, const ModelAnswer& reference) {
  return (a.Fn - reference.Fn) / std::abs(reference.Fn);
}

}  // namespace

std::vector<ModelKind> parse_model_list(const std::string& list) {
  std::vector<ModelKind> kinds;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name == "analytic")
      kinds.push_back(ModelKind::analytic);
    else if (name == "shallow")
      kinds.push_back(ModelKind::shallow);
    else if (name == "steady")
      kinds.push_back(ModelKind::steady);
    else
      throw InputError("--models '" + list + "': unknown model '" + name + "'; known: analytic, shallow, steady");
  }
  if (kinds.empty()) throw InputError("--models: name at least one model (analytic, shallow, steady)");
  return kinds;
}

ModelComparison compare_models(const Scene& scene, const std::vector<ModelKind>& models,
                               const std::optional<std::string>& reference) {
  ModelComparison out;
  for (ModelKind kind : models) {
    try {
      if (kind == ModelKind::analytic) {
        const WallScene wall = build_wall_scene(scene);
        const auto start = std::chrono::steady_clock::now();
        const IncomingFlow flow = incoming_flow_at(wall, wall.theta);
        const WallForcePrediction p = predict_wall_force(flow, wall.closure);
        out.answers.push_back(
            answer_from(p, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
      } else if (kind == ModelKind::shallow) {
        const ShallowCase c = build_shallow_case(scene);
        out.answers.push_back(answer_from(c, run_shallow_case(c)));
      } else {
        const ShallowCase c = build_shallow_case(scene);
        out.answers.push_back(answer_from(c, run_steady_case(c)));
      }
    } catch (const ModelDomainError& e) {  // one model without an answer does not stop the others
      ModelAnswer none;
      none.model = model_name(kind);
      none.no_answer = e.what();
      out.answers.push_back(none);
    }
    if (reference && *reference == model_name(kind)) out.reference = out.answers.size() - 1;
  }
  bool any = false;
  for (const ModelAnswer& a : out.answers) any = any || !a.no_answer;
  if (!any)
    throw ModelDomainError("no model has an answer for this scene; first reason: " + *out.answers.front().no_answer);
  if (out.reference && out.answers[*out.reference].no_answer)
    throw ModelDomainError("the reference model " + *reference +
                           " has no answer: " + *out.answers[*out.reference].no_answer);
  if (reference && !out.reference)
    throw InputError("--reference '" + *reference + "' is not among the models compared");
  return out;
}

std::string comparison_json(const ModelComparison& c) {
  nlohmann::ordered_json j;
  j["reference"] = c.reference ? nlohmann::json(c.answers[*c.reference].model) : nlohmann::json(nullptr);
  j["models"] = nlohmann::json::array();
  for (const ModelAnswer& a : c.answers) {
    nlohmann::ordered_json m;
    m["model"] = a.model;
    if (a.no_answer) {
      m["no_answer"] = *a.no_answer;
      j["models"].push_back(m);
      continue;
    }
    m["Fn"] = a.Fn;
    m["Ft"] = a.Ft ? nlohmann::json(*a.Ft) : nlohmann::json(nullptr);
    m["F_dyn"] = a.F_dyn;
    m["F_pressure"] = a.F_pressure;
    m["F_weight_friction"] = a.F_weight_friction;
    m["L"] = a.L;
    m["alpha_zm_deg"] = a.alpha_zm_deg;
    m["Fn_over_F0hydro"] = a.Fn / a.F0_hydro;
    m["relative_difference"] =
        c.reference ? nlohmann::json(relative_difference(a, c.answers[*c.reference])) : nlohmann::json(nullptr);
    m["wall_seconds"] = a.wall_seconds;
    j["models"].push_back(m);
  }
  return j.dump(2);
}

std::string comparison_table(const ModelComparison& c) {
  std::string s = fmt::format("{:<9} {:>10} {:>8} {:>10} {:>10} {:>10} {:>9} {:>7} {:>8} {:>9} {:>9}\n", "model",
                              "Fn N/m", "Ft N/m", "F_dyn", "F_press", "F_w-f", "L m", "a_zm", "Fn/F0h",
                              c.reference ? "vs " + c.answers[*c.reference].model : std::string("diff"), "wall s");
  for (const ModelAnswer& a : c.answers)
    s += a.no_answer
             ? fmt::format("{:<9} no answer: {}\n", a.model, *a.no_answer)
             : fmt::format(
                   "{:<9} {:>10.4g} {:>8} {:>10.4g} {:>10.4g} {:>10.4g} {:>9.4g} {:>7.3g} {:>8.3g} {:>9} {:>9.3g}\n",
                   a.model, a.Fn, a.Ft ? fmt::format("{:.3g}", *a.Ft) : "-", a.F_dyn, a.F_pressure, a.F_weight_friction,
                   a.L, a.alpha_zm_deg, a.Fn / a.F0_hydro,
                   c.reference ? fmt::format("{:+.1f} %", 100 * relative_difference(a, c.answers[*c.reference])) : "-",
                   a.wall_seconds);
  return s;
}

}  // namespace wallforce
