#pragma once
// The wall scene: one case stated completely (material, slope, incoming flow, wall, rheology, closure,
// output), built once from a scene file against its declared keys (scene_keys.hpp).
// Units are SI; angles are degrees in files and radians here.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calib/dead_zone_closure.hpp"
#include "calib/rheology.hpp"
#include "core/scene_schema.hpp"
#include "control_volume/wall_force_model.hpp"

namespace wallforce {

/// How the incoming flow at S1 is determined (for one slope, or along a slope sweep).
enum class InflowRule {
  velocity,           // h1 and u1 given
  mass_flux,          // h1 and the mass flux q = rho1 u1 h1 given
  inertial_number,    // h1 and I given; u1 from the chosen definition of I
  uniform_flow,       // h1 given; I of steady uniform flow, mu*(I) = tan(theta)
  uniform_mass_flux,  // q given; h1 and I of steady uniform flow carrying q
  table,              // h1(theta), u1(theta) interpolated in a given table
};

struct ControlVolumeScene {
  std::string name;
  std::filesystem::path output_dir;
  double d = 1e-3;         // m
  double rho_p = 2450.0;   // kg/m^3
  double g = 9.81;         // m/s^2
  double restitution = 0.5;  // e of the grains (material.restitution): kappa_e of the closure, Eq. 21
  double theta = 0.0;      // rad
  InflowRule inflow_rule = InflowRule::velocity;
  double h1 = 0.0;                 // m (all rules but uniform_mass_flux, table)
  double u1 = 0.0;                 // m/s (velocity)
  double mass_flux = 0.0;          // kg/(m s) (mass_flux, uniform_mass_flux)
  double inertial_number = 0.0;    // (inertial_number)
  double phi = 0.55;               // 3D-equivalent volume fraction of the incoming flow
  bool phi_from_rheology = false;  // phi = phi(I) of the rheology instead
  std::vector<double> table_theta, table_h1, table_u1;  // rad, m, m/s (table)
  bool wall_height_given = false;
  double wall_height = 0.0;        // m; when not given, H = h1 (the paper's H/h1 = 1)
  calib::Rheology rheology = calib::Rheology::from_law({});
  std::filesystem::path rheology_file;  // empty: law parameters from the scene
  InertialNumberDefinition inertial_definition;
  ClosureParameters closure;
  std::filesystem::path closure_file;  // empty: the built-in (paper) closure
};

/// Declares the keys of the scene, material, slope, inflow, wall, rheology and closure tables.
void declare_control_volume_scene_keys(SceneSchema& schema);

/// What a comparison imposes on a scene after reading it: the same scene with a perturbed rheology
/// (prediction bands) or with the incoming flow measured by the DEM at S1 (cross-validation).
struct ControlVolumeSceneOverrides {
  std::optional<calib::Rheology> rheology;  // replaces the scene's; the closure follows it as usual
  struct Inflow {
    double h1 = 0, u1 = 0, phi = 0, wall_height = 0;  // m, m/s, 1, m
  };
  std::optional<Inflow> inflow;  // replaces the inflow rule by h1, u1, phi and H given
  std::optional<ClosureParameters> closure;  // replaces the closure the scene and its file give (bands)
};

/// Builds the typed scene; InputError names the key at fault.
ControlVolumeScene build_control_volume_scene(const Scene& scene, const ControlVolumeSceneOverrides& overrides = {});

/// The closure constants of a closure file in place of the scene's (theta_min and theta_max of
/// Eqs. 17-18 included); beta, k, the closure kind and Eq. 20's form stay the scene's.
void apply_closure_file(const calib::DeadZoneClosure& file, ClosureParameters& closure);

/// The incoming flow and wall at slope theta (rad) under the scene's inflow rule.
ApproachFlow approach_flow_at(const ControlVolumeScene& scene, double theta);

}  // namespace wallforce
