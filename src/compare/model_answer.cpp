#include "src/compare/model_answer.hpp"

#include <cmath>

namespace wallforce {

ModelAnswer answer_from(const WallForcePrediction& p, double wall_seconds) {
  ModelAnswer a;
  a.model = "analytic";
  a.Fn = p.Fn;
  a.Ft = p.Ft;
  a.F_dyn = p.F_dyn;
  a.F_pressure = p.F_pressure;
  a.F_weight_friction = p.F_weight_friction;
  a.L = p.closure.L;
  a.alpha_zm_deg = p.closure.alpha_zm * 180.0 / M_PI;
  a.F0_hydro = p.F0_hydro;
  a.wall_seconds = wall_seconds;
  return a;
}

ModelAnswer answer_from(const ShallowCase& c, const ShallowWallRun& run) {
  return answer_from(c, "shallow", run.mean, run.wall_seconds);
}

ModelAnswer answer_from(const ShallowCase& c, const SteadyWallRun& run) {
  return answer_from(c, "steady", run.prediction.force, run.wall_seconds);
}

ModelAnswer answer_from(const ShallowCase& c, const std::string& model, const shallow::WallForce& f, double wall_seconds) {
  ModelAnswer a;
  a.model = model;
  a.Fn = f.total;
  a.F_dyn = f.dynamic;
  a.F_pressure = f.pressure;
  a.F_weight_friction = f.weight_friction;
  a.L = c.influence_length;
  a.alpha_zm_deg = (c.wall.theta - c.obstacle().theta_min) * 180.0 / M_PI;
  a.F0_hydro = 0.5 * c.inflow.rho1 * c.wall.g * c.inflow.h1 * c.inflow.h1 * std::cos(c.wall.theta);
  a.wall_seconds = wall_seconds;
  return a;
}

}  // namespace wallforce
