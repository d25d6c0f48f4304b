#pragma once
// One model's answer to a wall scene, in the terms every model shares (control-volume contributions,
// Eqs. 12-16), so answers can be set side by side. Fields a model does not produce stay empty.
#include <optional>
#include <string>
#include <vector>

#include "control_volume/wall_force_model.hpp"
#include "src/compare/dem_wall_data.hpp"
#include "src/compare/bed_profile.hpp"
#include "src/runners/shallow_runner.hpp"

namespace wallforce {

struct ModelAnswer {
  std::string model;                    // "analytic", "steady", "shallow", "dem"
  double Fn = 0.0;                      // N/m
  std::optional<double> Ft;             // N/m
  double F_dyn = 0.0, F_pressure = 0.0, F_weight_friction = 0.0;  // N/m
  double L = 0.0;                       // m
  // The control volume whose balance gives the contributions: its length along the bed from S1 to the wall
  // and its material (the analytic model's [-L, 0]; the shallow paths' [-L, 0] of their profile; the DEM's
  // measured budget from S1 in undisturbed flow, issue 15). Empty where not known.
  std::optional<double> cv_length;      // m
  std::optional<double> cv_mass;        // kg/m
  double alpha_zm_deg = 0.0;            // deg
  double F0_hydro = 0.0;                // N/m, of the scene's incoming flow
  double I = 0.0;                       // inertial number of the incoming flow the model saw
  std::optional<double> Fn_band;        // N/m, half-width at 95 %: DEM confidence interval, or the band
                                        // propagated from the rheology fit covariance (prediction_band.hpp)
  std::string band_note;                // how the band was obtained, or why there is none
  double wall_seconds = 0.0;
  bool recorded_cost = false;           // wall_seconds is what the recorded run cost (DEM read from disk)
  std::string source;                   // where a recorded answer was read from
  std::string note;                     // what the model found on the way (the steady path's regime and jump)
  std::optional<std::string> no_answer;  // why the model has no answer for this scene (then no figures)
  std::optional<BedProfile> profile;     // surface, dead zone and basal friction along the bed (figures)
};

ModelAnswer answer_from(const WallForcePrediction& prediction, double wall_seconds);
ModelAnswer answer_from(const ShallowCase& scene, const ShallowWallRun& run);
ModelAnswer answer_from(const ShallowCase& scene, const SteadyWallRun& run);
ModelAnswer answer_from(const ShallowCase& scene, const std::string& model, const shallow::WallForce& force,
                        double wall_seconds);
/// A recorded DEM wall run. Fn and Ft are measured; the contributions are the run's measured momentum budget
/// from S1 in undisturbed flow to the wall (issue 15): F_dyn = momentum fluxes in minus out (less the momentum
/// change), F_pressure = normal-stress forces in minus out, F_weight-friction = weight plus basal shear. A
/// record made before the budget (no budget_mass) gets the control-volume balance (Eqs. 12-16) evaluated with
/// its measured L, alpha, h2 and mu_zm instead. Either way each model's terms can be set against the DEM's.
ModelAnswer answer_from(const DemWallRecord& record, const ClosureParameters& closure, double g,
                        const std::string& source);

}  // namespace wallforce
