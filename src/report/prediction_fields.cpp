#include "src/report/prediction_fields.hpp"

#include <cmath>

#include "src/sweep/slope_sweep.hpp"

namespace wallforce {
namespace {
constexpr double kDeg = 180.0 / M_PI;
using F = const ApproachFlow&;
using P = const WallForcePrediction&;
}  // namespace

const std::vector<PredictionField>& prediction_fields() {
  static const std::vector<PredictionField> fields = {
      {"theta_deg", "deg", "bed slope theta", [](F f, P) { return degrees_as_written(f.theta); }},
      {"h1", "m", "incoming depth h1 at S1", [](F f, P) { return f.h1; }},
      {"u1", "m/s", "incoming depth-averaged velocity u1", [](F f, P) { return f.u1; }},
      {"rho1", "kg/m^3", "incoming bulk density phi rho_p", [](F f, P) { return f.rho1; }},
      {"H", "m", "wall height", [](F f, P) { return f.wall_height; }},
      {"I", "1", "incoming inertial number (scene's definition)", [](F, P p) { return p.I; }},
      {"Fr", "1", "Froude number u1 / sqrt(g h1 cos theta)", [](F, P p) { return p.Fr; }},
      {"h_S1", "m", "depth at S1, where Eqs. 14-15 are evaluated (h1, or above theta_max the accelerating flow upstream)",
       [](F, P p) { return p.S1.h; }},
      {"u_S1", "m/s", "velocity at S1 (u1, or above theta_max the accelerating flow upstream)", [](F, P p) { return p.S1.u; }},
      {"Fn", "N/m", "mean normal force on the wall, Eq. 12", [](F, P p) { return p.Fn; }},
      {"F_dyn", "N/m", "momentum contribution, Eq. 14", [](F, P p) { return p.F_dyn; }},
      {"F_pressure", "N/m", "pressure contribution, Eq. 15", [](F, P p) { return p.F_pressure; }},
      {"F_weight_friction", "N/m", "weight minus basal friction, Eq. 16", [](F, P p) { return p.F_weight_friction; }},
      {"Ft", "N/m", "tangential force (closure: Ft = 0, DEM finding)", [](F, P p) { return p.Ft; }},
      {"R_y", "N/m", "bed reaction normal to the bed, Eq. 13", [](F, P p) { return p.R_y; }},
      {"P_y", "N/m", "weight of V0 normal to the bed, -rho1 g V0 cos(theta)", [](F, P p) { return p.P_y; }},
      {"momentum_y", "N/m", "momentum term of Eq. 13, -beta rho1 u1^2 h1 delta_u sin(alpha)",
       [](F, P p) { return p.momentum_y; }},
      {"V0", "m^2", "control volume per unit width, Eq. 10", [](F, P p) { return p.V0; }},
      {"L", "m", "influence length upstream of the wall", [](F, P p) { return p.closure.L; }},
      {"alpha_sl_deg", "deg", "free-surface angle, Eqs. 17-18", [](F, P p) { return p.closure.alpha_sl * kDeg; }},
      {"alpha_zm_deg", "deg", "dead-zone angle", [](F, P p) { return p.closure.alpha_zm * kDeg; }},
      {"alpha_deg", "deg", "outgoing-flow angle, Eq. 19", [](F, P p) { return p.closure.alpha * kDeg; }},
      {"delta_u", "1", "u2/u1, Eq. 21", [](F, P p) { return p.closure.delta_u; }},
      {"delta_h", "1", "h2/h1, Eq. 22", [](F, P p) { return p.closure.delta_h; }},
      {"F0_hydro", "N/m", "rho1 g h1^2 cos(theta) / 2", [](F, P p) { return p.F0_hydro; }},
      {"F0_dyn", "N/m", "rho1 u1^2 h1 / 2", [](F, P p) { return p.F0_dyn; }},
      {"Fn_over_F0hydro", "1", "Fn / F0_hydro", [](F, P p) { return p.Fn / p.F0_hydro; }},
      {"Fn_over_F0dyn", "1", "Fn / F0_dyn", [](F, P p) { return p.Fn / p.F0_dyn; }},
  };
  return fields;
}

}  // namespace wallforce
