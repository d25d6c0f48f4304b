// Derivation of kn, Cn, t_c and the stability limit from the physical targets, and bad input.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "dem/contact_parameters.hpp"
#include "dem/grain_shape.hpp"

using namespace wallforce::dem;

namespace {
// The message of the std::invalid_argument thrown by f, or "" when nothing is thrown.
template <class F>
std::string invalid_argument_message(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string fmt_limit(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}
}  // namespace

TEST(ContactParameters, TensileFormulaRoundTrip) {
  for (double e : {0.05, 0.3, 0.5, 0.9, 0.999}) EXPECT_NEAR(restitution_tensile(damping_ratio_tensile(e)), e, 1e-13);
  EXPECT_NEAR(damping_ratio_tensile(0.5), 0.215453, 1e-6);  // -ln 0.5 / sqrt(pi^2 + ln^2 0.5)
  EXPECT_EQ(damping_ratio_tensile(1.0), 0.0);
}

TEST(ContactParameters, NoTensionRestitutionMatchesSchwagerPoeschelForm) {
  // Schwager & Poeschel (2008) write e = exp(-(beta/omega) [pi - arctan(2 beta omega / (omega^2 - beta^2))])
  // for beta < omega0 / sqrt(2), with beta = Cn / (2 m_eff), omega^2 = omega0^2 - beta^2.
  const double kn = 1e4, m = 6.4e-7;
  for (double zeta : {0.05, 0.2, 0.5, 0.7}) {
    const double omega0 = std::sqrt(kn / m), beta = zeta * omega0;
    const double omega = std::sqrt(omega0 * omega0 - beta * beta);
    const double e_sp = std::exp(-(beta / omega) * (M_PI - std::atan(2.0 * beta * omega / (omega * omega - beta * beta))));
    EXPECT_NEAR(restitution_no_tension(zeta), e_sp, 1e-12) << zeta;
    const double t_sp = (M_PI - std::atan(2.0 * beta * omega / (omega * omega - beta * beta))) / omega;
    EXPECT_NEAR(collision_time_no_tension(kn, m, zeta), t_sp, 1e-12 * t_sp) << zeta;
  }
}

TEST(ContactParameters, NoTensionInverse) {
  for (double e : {0.14, 0.3, 0.5, 0.8, 0.99, 1.0})
    EXPECT_NEAR(restitution_no_tension(damping_ratio_no_tension(e)), e, 1e-12) << e;
  // The no-tension law returns more than the tensile formula promises (the contact ends early).
  EXPECT_GT(restitution_no_tension(damping_ratio_tensile(0.5)), 0.54);
}

TEST(ContactParameters, PaperMaterialCollisionTime) {
  // d = 1 mm, rho = 2450, kn = 1e4, e = 0.5 (tensile formula): t_c = pi / sqrt(kn/m_eff (1 - zeta^2)) and
  // t_c / dt = 6.44 at the paper's dt = 4e-6 s.
  ContactTargets t;
  t.damping = DampingCalibration::tensile_formula;
  const ContactLaw law = make_contact_law(t);
  const double m = grain_mass(1e-3, 2450.0, GrainShape::sphere);
  EXPECT_NEAR(m, 1.28282e-6, 1e-10);
  EXPECT_NEAR(collision_time_tensile(law.kn, 0.5 * m, law.zeta) / 4e-6, 6.44, 0.01);
  EXPECT_NEAR(law.kt, 5e3, 1e-9);
}

TEST(ContactParameters, StiffnessFromCollisionTime) {
  const double zeta = damping_ratio_no_tension(0.5), m = 1e-6;
  const double kn = normal_stiffness_for_collision_time(2e-5, m, zeta);
  EXPECT_NEAR(collision_time_no_tension(kn, m, zeta), 2e-5, 1e-17);
}

TEST(ContactParameters, StableTimeStepDerivation) {
  // kt = kn / 2, spheres: the tangential-rotational mode omega_t^2 = kt (2/m + 2 R^2 / (0.4 m R^2)) = 3.5 kn/m
  // beats the normal one 2 kn / m; dt_max = 2 / (sqrt(4) omega_t) = 1 / sqrt(3.5 kn / m).
  const ContactLaw law = make_contact_law(ContactTargets{});
  const double m = 0.729 * grain_mass(1e-3, 2450.0, GrainShape::sphere);
  EXPECT_NEAR(stable_time_step(law, m, 0.45e-3, GrainShape::sphere), 1.0 / std::sqrt(3.5e4 / m), 1e-18);
  EXPECT_GT(stable_time_step(law, m, 0.45e-3, GrainShape::sphere), 4e-6);  // the paper's dt passes
  // Without tangential stiffness the normal mode sets it: 1 / sqrt(2 kn / m).
  ContactTargets frictionless;
  frictionless.tangential_ratio = 0.0;
  EXPECT_NEAR(stable_time_step(make_contact_law(frictionless), m, 0.45e-3, GrainShape::sphere),
              1.0 / std::sqrt(2e4 / m), 1e-18);
}

TEST(ContactParameters, BadInputNamesParameterAndRange) {
  ContactTargets t;
  t.normal_stiffness = -1.0;
  std::string msg = invalid_argument_message([&] { make_contact_law(t); });
  // The message names the scene key a user sets (contact_target_parameters()) and its declared range.
  EXPECT_NE(msg.find("key 'material.kn_N_m' = -1.0 is outside the allowed range > 0.0 N/m"), std::string::npos) << msg;

  for (double e : {0.0, -0.2, 1.5}) {
    ContactTargets te;
    te.restitution = e;
    te.damping = DampingCalibration::tensile_formula;
    msg = invalid_argument_message([&] { make_contact_law(te); });
    EXPECT_NE(msg.find("key 'material.restitution'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(0.0, 1.0]"), std::string::npos) << msg;
  }
  ContactTargets low;
  low.restitution = 0.1;  // below exp(-2): out of reach of the exact no-tension calibration
  msg = invalid_argument_message([&] { make_contact_law(low); });
  EXPECT_NE(msg.find("key 'material.restitution' = 0.1 is outside (exp(-2)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("use dem.damping = \"tensile_formula\""), std::string::npos) << msg;

  ContactTargets tm;
  tm.friction = -0.1;
  msg = invalid_argument_message([&] { make_contact_law(tm); });
  EXPECT_NE(msg.find("friction"), std::string::npos) << msg;

  const ContactLaw law = make_contact_law(ContactTargets{});
  const double m = grain_mass(0.9e-3, 2450.0, GrainShape::sphere);
  const double dt_max = stable_time_step(law, m, 0.45e-3, GrainShape::sphere);
  EXPECT_NO_THROW(check_time_step(dt_max, law, m, 0.45e-3, GrainShape::sphere));
  msg = invalid_argument_message([&] { check_time_step(1.01 * dt_max, law, m, 0.45e-3, GrainShape::sphere); });
  EXPECT_NE(msg.find("time_step"), std::string::npos) << msg;
  EXPECT_NE(msg.find(fmt_limit(dt_max)), std::string::npos) << msg;
}
