#include "src/scene/control_volume_scene.hpp"

#include <fmt/format.h>

#include <cmath>

#include "calib/closure_file.hpp"
#include "calib/rheology_file.hpp"
#include "core/error.hpp"
#include "core/interpolation_1d.hpp"

namespace wallforce {
namespace {

constexpr double kDeg = M_PI / 180.0;

}  // namespace

void declare_control_volume_scene_keys(SceneSchema& s) {
  s.optional_text("scene.name", "case name; default: the scene file's name without .toml")
      .optional_text("scene.output_dir", "folder for outputs, relative to the working folder; default out/<name>");
  // material.* are the DEM's keys (dem::grain_material_parameters(), dem::contact_target_parameters()):
  // d, rho_p and e configure this model too and are read below.
  s.real("slope.theta_deg", "deg", std::nullopt, Range{0.0, 90.0, false, true}, "bed inclination theta")
      .real("slope.gravity_m_s2", "m/s^2", 9.81, Range::positive(), "gravitational acceleration g");
  s.text("inflow.rule", "velocity",
         {"velocity", "mass_flux", "inertial_number", "uniform_flow", "uniform_mass_flux", "table"},
         "how the incoming flow at S1 is set: h1 with u1 | h1 with mass flux | h1 with I | h1 with I of steady "
         "uniform flow (mu*(I) = tan theta) | mass flux of steady uniform flow | a table of h1(theta), u1(theta)")
      .optional_real("inflow.h1_m", "m", Range::positive(), "incoming flow depth h1, normal to the bed")
      .optional_real("inflow.u1_m_s", "m/s", Range::positive(), "incoming depth-averaged velocity u1 (rule velocity)")
      .optional_real("inflow.mass_flux_kg_m_s", "kg/(m s)", Range::positive(),
                     "incoming mass flux per unit width rho1 u1 h1 (rules mass_flux, uniform_mass_flux)")
      .optional_real("inflow.inertial_number", "1", Range::positive(), "incoming inertial number I (rule inertial_number)")
      .real("inflow.phi", "1", 0.55, Range::open(0.0, 1.0), "incoming volume fraction phi (3D-equivalent); rho1 = phi rho_p")
      .text("inflow.phi_source", "value", {"value", "rheology"},
            "phi from inflow.phi, or phi(I) of the rheology (Eq. 6 or the table)")
      .optional_real_list("inflow.table_theta_deg", "deg", Range::open(0.0, 90.0), "slopes of the inflow table (rule table)")
      .optional_real_list("inflow.table_h1_m", "m", Range::positive(), "h1 at each table slope (rule table)")
      .optional_real_list("inflow.table_u1_m_s", "m/s", Range::positive(), "u1 at each table slope (rule table)");
  s.optional_real("wall.height_m", "m", Range::positive(), "wall height H normal to the bed; default H = h1 (paper)");
  s.text("rheology.source", "law", {"law", "file"}, "rheology from the law keys below, or from a rheology file")
      .optional_text("rheology.file", "rheology HDF5 file (docs/hdf5_schema.md), relative to the scene file")
      .text("rheology.friction_law", "eq3", {"eq2", "eq3"}, "mu*(I): Eq. 2 (mu_min + b I) or Eq. 3 (saturating)")
      .real("rheology.theta_min_deg", "deg", 14.0, Range::open(0.0, 90.0), "theta_min, mu_min = tan(theta_min)")
      .real("rheology.theta_max_deg", "deg", 24.0, Range::open(0.0, 90.0), "theta_max, mu_max = tan(theta_max) (Eq. 3)")
      .real("rheology.b", "1", 0.5, Range::positive(), "slope b of Eq. 2")
      .real("rheology.I0", "1", 0.3, Range::positive(), "I0 of Eq. 3")
      .real("rheology.phi_max", "1", 0.55, Range::open(0.0, 1.0), "phi_max of Eq. 6 (3D-equivalent)")
      .real("rheology.phi_min", "1", 0.40, Range::open(0.0, 1.0), "phi_min of Eq. 6 (3D-equivalent)")
      .real("rheology.hstop_B", "1", 2.3, Range::positive(), "B of h_stop/d = B (theta_max - theta)/(theta - theta_min)")
      .text("rheology.inertial_number", "eq1", {"eq1", "bagnold_phi"},
            "definition of I: the paper's Eq. 1 (implies phi = 1/2) or the Bagnold form with phi "
            "(docs/inertial_number.md)");
  s.text("closure.source", "paper", {"paper", "file"},
         "closure constants: the paper's laws (Eqs. 23-24, theta - alpha_zm = theta_min, kappa_e, mu_zm = "
         "tan theta_min) with the rheology's theta_min, theta_max and the closure keys below, or a closure file "
         "calibrated from DEM wall runs (docs/closure.md)")
      .optional_text("closure.file", "closure HDF5 file (wallforce calibrate-closure), relative to the scene file")
      .text("closure.outside_range", "refuse", {"refuse", "extrapolate"},
            "a slope outside the closure file's calibrated slopes: refused, or computed and flagged as extrapolation");
  s.text("closure.kind", "final", {"final", "implicit", "influence_zone"},
         "final closure of Sec. IV (alpha_zm = theta - theta_min, L = H/tan(theta - theta_min)), the implicit "
         "closure of Sec. III (Eqs. 11, 20), or the influence-zone closure (the final closure's geometry, S1 in "
         "undisturbed flow: Eq. 16 times the closure file's influence factor Pi (one per regime, theta <= theta_max and above), friction on R_y; needs "
         "closure.source = 'file' with a file calibrated from a measured budget)")
      .real("closure.beta", "1", 1.25, Range::closed(1.0, 2.0), "momentum-flux profile factor beta (Bagnold: 5/4)")
      .real("closure.k", "1", 1.0, Range::left_open(0.0, 10.0), "earth-pressure coefficient k = sigma_xx/sigma_yy")
      .optional_real("closure.kappa", "1", Range{0.0, 1.0, false, true},
                     "velocity-reduction coefficient of Eq. 21; default kappa_e = (1 - e)/(pi/2), e = material.restitution")
      .optional_real("closure.mu_zm", "1", Range::closed(0.0, 5.0), "basal friction in the dead zone; default tan(theta_min)")
      .optional_real("closure.alpha_sl_c_deg", "deg", Range::open(0.0, 90.0),
                     "free-surface angle at theta_max (Eqs. 17-18); default theta_min (Eq. 23)")
      .real("closure.theta_c_deg", "deg", 90.0, Range::left_open(0.0, 90.0),
            "slope where the free-surface angle reaches 90 deg (Eq. 18); Eq. 24: 90")
      .text("closure.eq20_form", "geometric", {"geometric", "as_printed"},
            "implicit closure: Eq. 20 as implied by Eqs. 10-11, or with the sign printed in the paper");
}

namespace {

InflowRule parse_rule(const std::string& r) {
  if (r == "mass_flux") return InflowRule::mass_flux;
  if (r == "inertial_number") return InflowRule::inertial_number;
  if (r == "uniform_flow") return InflowRule::uniform_flow;
  if (r == "uniform_mass_flux") return InflowRule::uniform_mass_flux;
  if (r == "table") return InflowRule::table;
  return InflowRule::velocity;
}

double need(const Scene& scene, const std::string& key, const std::string& rule) {
  if (!scene.has(key)) scene.fail(key, "inflow.rule = '" + rule + "' needs this key");
  return scene.real(key);
}

std::vector<double> to_radians(std::vector<double> deg) {
  for (double& x : deg) x *= kDeg;
  return deg;
}

}  // namespace

ControlVolumeScene build_control_volume_scene(const Scene& scene, const ControlVolumeSceneOverrides& overrides) {
  ControlVolumeScene w;
  w.name = scene.has("scene.name") ? scene.text("scene.name")
           : scene.source() == "command line" ? "predict"
                                              : std::filesystem::path(scene.source()).stem().string();
  w.output_dir = scene.has("scene.output_dir") ? std::filesystem::path(scene.text("scene.output_dir"))
                                               : std::filesystem::path("out") / w.name;
  w.d = scene.real("material.d_m");
  w.rho_p = scene.real("material.rho_p_kg_m3");
  w.g = scene.real("slope.gravity_m_s2");
  w.restitution = scene.real("material.restitution");
  w.theta = scene.real("slope.theta_deg") * kDeg;

  const std::string rule = scene.text("inflow.rule");
  w.inflow_rule = parse_rule(rule);
  switch (w.inflow_rule) {
    case InflowRule::velocity:
      w.h1 = need(scene, "inflow.h1_m", rule);
      w.u1 = need(scene, "inflow.u1_m_s", rule);
      break;
    case InflowRule::mass_flux:
      w.h1 = need(scene, "inflow.h1_m", rule);
      w.mass_flux = need(scene, "inflow.mass_flux_kg_m_s", rule);
      break;
    case InflowRule::inertial_number:
      w.h1 = need(scene, "inflow.h1_m", rule);
      w.inertial_number = need(scene, "inflow.inertial_number", rule);
      break;
    case InflowRule::uniform_flow: w.h1 = need(scene, "inflow.h1_m", rule); break;
    case InflowRule::uniform_mass_flux: w.mass_flux = need(scene, "inflow.mass_flux_kg_m_s", rule); break;
    case InflowRule::table: {
      for (const char* key : {"inflow.table_theta_deg", "inflow.table_h1_m", "inflow.table_u1_m_s"})
        if (!scene.has(key)) scene.fail(key, "inflow.rule = 'table' needs this key");
      w.table_theta = to_radians(scene.real_list("inflow.table_theta_deg"));
      w.table_h1 = scene.real_list("inflow.table_h1_m");
      w.table_u1 = scene.real_list("inflow.table_u1_m_s");
      if (w.table_theta.size() < 2 || w.table_h1.size() != w.table_theta.size() ||
          w.table_u1.size() != w.table_theta.size())
        scene.fail("inflow.table_theta_deg", "the inflow table needs at least 2 slopes, with as many h1 and u1 values");
      for (std::size_t i = 1; i < w.table_theta.size(); ++i)
        if (!(w.table_theta[i] > w.table_theta[i - 1])) scene.fail("inflow.table_theta_deg", "slopes must increase");
      break;
    }
  }
  // Keys another rule would read are refused, so a scene never carries a silently ignored value.
  const std::pair<const char*, bool> used[] = {
      {"inflow.u1_m_s", w.inflow_rule == InflowRule::velocity},
      {"inflow.mass_flux_kg_m_s", w.inflow_rule == InflowRule::mass_flux || w.inflow_rule == InflowRule::uniform_mass_flux},
      {"inflow.inertial_number", w.inflow_rule == InflowRule::inertial_number},
      {"inflow.h1_m", w.inflow_rule != InflowRule::uniform_mass_flux && w.inflow_rule != InflowRule::table}};
  for (const auto& [key, is_used] : used)
    if (!is_used && scene.given(key)) scene.fail(key, "not used by inflow.rule = '" + rule + "'; remove it");
  w.phi = scene.real("inflow.phi");
  w.phi_from_rheology = scene.text("inflow.phi_source") == "rheology";
  if (w.phi_from_rheology && scene.given("inflow.phi"))
    scene.fail("inflow.phi", "not used with inflow.phi_source = 'rheology'; remove it");
  w.wall_height_given = scene.has("wall.height_m");
  if (w.wall_height_given) w.wall_height = scene.real("wall.height_m");
  if (overrides.inflow) {
    w.inflow_rule = InflowRule::velocity;
    w.h1 = overrides.inflow->h1;
    w.u1 = overrides.inflow->u1;
    w.phi = overrides.inflow->phi;
    w.phi_from_rheology = false;
    w.wall_height_given = true;
    w.wall_height = overrides.inflow->wall_height;
  }

  if (scene.text("rheology.source") == "file") {
    if (!scene.has("rheology.file")) scene.fail("rheology.file", "rheology.source = 'file' needs this key");
    for (const char* key : {"rheology.friction_law", "rheology.theta_min_deg", "rheology.theta_max_deg", "rheology.b",
                            "rheology.I0", "rheology.phi_max", "rheology.phi_min", "rheology.hstop_B"})
      if (scene.given(key)) scene.fail(key, "the rheology comes from rheology.file; remove this key");
    std::filesystem::path file = scene.text("rheology.file");
    if (file.is_relative()) file = scene.folder() / file;
    w.rheology_file = file;
    w.rheology = calib::read_rheology_file(file);
  } else {
    calib::RheologyLaw law;
    law.friction = scene.text("rheology.friction_law") == "eq2" ? calib::FrictionLaw::linear_eq2
                                                                 : calib::FrictionLaw::saturating_eq3;
    law.theta_min = scene.real("rheology.theta_min_deg") * kDeg;
    law.theta_max = scene.real("rheology.theta_max_deg") * kDeg;
    if (!(law.theta_max > law.theta_min))
      scene.fail("rheology.theta_max_deg", "must exceed rheology.theta_min_deg");
    law.b = scene.real("rheology.b");
    law.I0 = scene.real("rheology.I0");
    law.phi_max = scene.real("rheology.phi_max");
    law.phi_min = scene.real("rheology.phi_min");
    if (!(law.phi_min < law.phi_max))  // Eq. 6: the flow dilates as I grows
      scene.fail("rheology.phi_min", "must be below rheology.phi_max (Eq. 6: phi falls from phi_max as I grows)");
    law.B = scene.real("rheology.hstop_B");
    w.rheology = calib::Rheology::from_law(law);
  }
  if (overrides.rheology) w.rheology = *overrides.rheology;
  w.inertial_definition.form = scene.text("rheology.inertial_number") == "eq1" ? InertialNumberForm::paper_eq1
                                                                              : InertialNumberForm::bagnold_phi;
  w.inertial_definition.phi = w.phi;

  const calib::RheologyLaw& law = w.rheology.law();
  ClosureParameters& c = w.closure;
  const std::string kind = scene.text("closure.kind");
  c.kind = kind == "final" ? ClosureKind::final_sec4 : kind == "implicit" ? ClosureKind::implicit_sec3
                                                                           : ClosureKind::influence_zone;
  c.theta_min = law.theta_min;
  c.theta_max = law.theta_max;
  c.alpha_sl_c = scene.has("closure.alpha_sl_c_deg") ? scene.real("closure.alpha_sl_c_deg") * kDeg : law.theta_min;
  c.theta_c = scene.real("closure.theta_c_deg") * kDeg;
  if (!(c.theta_c > c.theta_max)) scene.fail("closure.theta_c_deg", "must exceed the rheology's theta_max");
  c.beta = scene.real("closure.beta");
  c.k = scene.real("closure.k");
  c.kappa = scene.has("closure.kappa") ? scene.real("closure.kappa") : kappa_from_restitution(w.restitution);
  c.mu_zm = scene.has("closure.mu_zm") ? scene.real("closure.mu_zm") : std::tan(law.theta_min);
  c.eq20_form = scene.text("closure.eq20_form") == "geometric" ? Eq20Form::geometric : Eq20Form::as_printed;
  if (scene.text("closure.source") == "file") {
    if (!scene.has("closure.file")) scene.fail("closure.file", "closure.source = 'file' needs this key");
    for (const char* key : {"closure.kappa", "closure.mu_zm", "closure.alpha_sl_c_deg", "closure.theta_c_deg"})
      if (scene.given(key)) scene.fail(key, "the closure comes from closure.file; remove this key");
    std::filesystem::path file = scene.text("closure.file");
    if (file.is_relative()) file = scene.folder() / file;
    w.closure_file = file;
    const calib::DeadZoneClosure constants = calib::read_closure_file(file);
    if (c.kind == ClosureKind::influence_zone && !constants.influence_zone_determined)
      scene.fail("closure.kind", "'influence_zone' needs a closure file with the influence-zone law (calibrate-closure "
                                 "of a sweep with a measured budget); " + file.string() + " has none");
    apply_closure_file(constants, c);
    c.extrapolate = scene.text("closure.outside_range") == "extrapolate";
  } else {
    if (c.kind == ClosureKind::influence_zone)
      scene.fail("closure.kind", "'influence_zone' takes its law from a calibrated closure file: set closure.source = 'file'");
    for (const char* key : {"closure.file", "closure.outside_range"})
      if (scene.given(key)) scene.fail(key, "used only with closure.source = 'file'; remove it");
  }
  if (overrides.closure) c = *overrides.closure;
  return w;
}

void apply_closure_file(const calib::DeadZoneClosure& file, ClosureParameters& c) {
  c.theta_min = file.theta_min;
  c.theta_max = file.theta_max;
  c.alpha_sl_c = file.alpha_sl_c;
  c.theta_c = file.theta_c;
  c.theta_dead_zone = file.dead_zone_angle;
  c.kappa = file.kappa;
  c.mu_zm = file.mu_zm;
  c.influence_factor = file.influence_factor;
  c.influence_factor_dilute = file.influence_factor_dilute;
  c.influence_length_factor = file.influence_length_factor;
  c.beta_law_0 = file.beta_0;
  c.beta_law_I = file.beta_I;
  c.theta_valid_min = file.theta_valid_min;
  c.theta_valid_max = file.theta_valid_max;
}

ApproachFlow approach_flow_at(const ControlVolumeScene& w, double theta) {
  ApproachFlow f;
  f.theta = theta;
  f.d = w.d;
  f.g = w.g;
  f.inertial_number = w.inertial_definition;
  const double g_cos = w.g * std::cos(theta);
  const auto uniform_I = [&] {
    const std::optional<double> I = w.rheology.uniform_flow_inertial_number(theta);
    if (!I)
      throw ModelDomainError(fmt::format(
          "no steady uniform flow at theta = {:.4g} deg for the rheology ({}): it needs mu*(I) = tan(theta) "
          "for some I, i.e. theta_min < theta{}; use another inflow.rule or rheology",
          theta / kDeg, w.rheology.describe(),
          w.rheology.law().friction == calib::FrictionLaw::saturating_eq3 && !w.rheology.is_table()
              ? " < theta_max (Eq. 3)" : ""));
    return *I;
  };

  // Given phi, the flow follows from the rule; when phi = phi(I) this is iterated to a fixed point
  // (a contraction: |d phi/d I| and the phi-dependence of I are both small).
  double phi = w.phi;
  for (int iteration = 0; iteration < 100; ++iteration) {
    f.rho1 = phi * w.rho_p;
    f.inertial_number.phi = phi;
    switch (w.inflow_rule) {
      case InflowRule::velocity: f.h1 = w.h1; f.u1 = w.u1; break;
      case InflowRule::mass_flux: f.h1 = w.h1; f.u1 = w.mass_flux / (f.rho1 * w.h1); break;
      case InflowRule::inertial_number:
        f.h1 = w.h1;
        f.u1 = velocity_from_inertial_number(w.inertial_number, f.h1, w.d, g_cos, f.inertial_number);
        break;
      case InflowRule::uniform_flow:
        f.h1 = w.h1;
        f.u1 = velocity_from_inertial_number(uniform_I(), f.h1, w.d, g_cos, f.inertial_number);
        break;
      case InflowRule::uniform_mass_flux: {
        // q = rho1 u1 h1 with u1 = I h1^{3/2} sqrt(g cos) / (c d)  =>  h1^{5/2} = q c d / (rho1 I sqrt(g cos)).
        const double I = uniform_I();
        const double c = inertial_number_factor(f.inertial_number);
        f.h1 = std::pow(w.mass_flux * c * w.d / (f.rho1 * I * std::sqrt(g_cos)), 0.4);
        f.u1 = w.mass_flux / (f.rho1 * f.h1);
        break;
      }
      case InflowRule::table: {
        if (theta < w.table_theta.front() - 1e-12 || theta > w.table_theta.back() + 1e-12)
          throw InputError(fmt::format("inflow.table_theta_deg covers [{:.4g}, {:.4g}] deg; theta = {:.4g} deg is outside",
                                       w.table_theta.front() / kDeg, w.table_theta.back() / kDeg, theta / kDeg));
        f.h1 = Interpolation1D(w.table_theta, w.table_h1, InterpolationKind::linear)(theta);
        f.u1 = Interpolation1D(w.table_theta, w.table_u1, InterpolationKind::linear)(theta);
        break;
      }
    }
    if (!w.phi_from_rheology) break;
    const double I = inertial_number(f.u1, f.h1, w.d, g_cos, f.inertial_number);
    const double next = w.rheology.phi(I);
    if (!(next > 0.0 && next < 1.0))
      throw ModelDomainError(fmt::format("phi(I) = {:.4g} at I = {:.4g} is not a volume fraction", next, I));
    if (std::abs(next - phi) < 1e-13) break;
    phi = next;
  }
  f.wall_height = w.wall_height_given ? w.wall_height : f.h1;
  f.mu1 = w.rheology.mu(inertial_number(f.u1, f.h1, w.d, g_cos, f.inertial_number));
  require_dense_approach_flow(f);
  return f;
}

}  // namespace wallforce
