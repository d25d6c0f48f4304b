#include "src/report/prediction_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "src/report/prediction_fields.hpp"

namespace wallforce {
namespace {
const char* closure_name(const ClosureParameters& c) {
  switch (c.kind) {
    case ClosureKind::final_sec4: return "final (Sec. IV)";
    case ClosureKind::implicit_sec3: return "implicit (Sec. III, Eq. 20)";
    case ClosureKind::influence_zone: return "influence zone (final geometry, S1 in undisturbed flow, Pi per regime)";
  }
  return "";
}
}  // namespace

std::string prediction_json(const ApproachFlow& flow, const WallForcePrediction& p, const ClosureParameters& c,
                            double wall_seconds) {
  nlohmann::ordered_json j;
  j["model"] = "control_volume";
  j["closure"] = closure_kind_name(c.kind);
  nlohmann::ordered_json units;
  for (const PredictionField& field : prediction_fields()) {
    j[field.name] = field.value(flow, p);
    units[field.name] = field.unit;
  }
  j["beta"] = c.beta;
  j["k"] = c.k;
  j["kappa"] = c.kappa;
  j["mu_zm"] = c.mu_zm;
  j["closure_dead_zone_angle_deg"] = dead_zone_angle_to_horizontal(c) * 180.0 / M_PI;
  j["closure_extrapolated"] = p.closure.extrapolated;
  if (c.kind == ClosureKind::influence_zone) {
    j["influence_factor"] = influence_zone_factor(flow.theta, c);
    j["beta_used"] = momentum_flux_factor(p.I, c);
  }
  if (c.kind == ClosureKind::implicit_sec3) {
    j["eq20_residual"] = p.closure.eq20_residual;
    j["eq20_iterations"] = p.closure.iterations;
  }
  j["wall_seconds"] = wall_seconds;
  j["units"] = units;
  return j.dump(2);
}

std::string prediction_table(const ApproachFlow& flow, const WallForcePrediction& p, const ClosureParameters& c) {
  std::string out = fmt::format("control-volume model, closure {}  (beta = {:g}, k = {:g}, kappa = {:.4g}, mu_zm = {:.4g})\n",
                                closure_name(c), c.beta, c.k, c.kappa, c.mu_zm);
  for (const PredictionField& field : prediction_fields())
    out += fmt::format("  {:<18} {:>14.6g} {:<7} {}\n", field.name, field.value(flow, p), field.unit, field.doc);
  if (p.closure.extrapolated)
    out += fmt::format("  warning: theta is outside the slopes [{:.4g}, {:.4g}] deg the closure was calibrated on "
                       "(extrapolation)\n", c.theta_valid_min * 180.0 / M_PI, c.theta_valid_max * 180.0 / M_PI);
  return out;
}

}  // namespace wallforce
