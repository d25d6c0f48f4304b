// The wall scene: every inflow rule gives the incoming flow it promises.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce {
namespace {

constexpr double kDeg = M_PI / 180.0;

ControlVolumeScene scene_with(const std::vector<std::string>& overrides) {
  std::vector<std::string> all = {"slope.theta_deg=20"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return build_control_volume_scene(Scene::load(scene_keys(), std::nullopt, all));
}

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    scene_with(overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DemScene, CoulombNormalKeyChoosesTheCapOfTheContactLaw) {
  const auto chute = [](std::vector<std::string> overrides) {
    overrides.push_back("slope.theta_deg=22");
    return build_chute_config(Scene::load(scene_keys(), std::nullopt, overrides));
  };
  EXPECT_EQ(chute({}).contact.coulomb_normal, dem::CoulombNormal::elastic);  // the paper
  EXPECT_EQ(chute({"dem.coulomb_normal=total"}).contact.coulomb_normal, dem::CoulombNormal::total);
  EXPECT_THROW(chute({"dem.coulomb_normal=viscous"}), InputError);
}

TEST(ControlVolumeScene, PaperDefaults) {
  const ControlVolumeScene w = scene_with({"inflow.h1_m=0.02", "inflow.u1_m_s=0.3"});
  EXPECT_DOUBLE_EQ(w.d, 1e-3);
  EXPECT_DOUBLE_EQ(w.rho_p, 2450.0);
  EXPECT_NEAR(w.closure.theta_min, 14 * kDeg, 1e-15);
  EXPECT_NEAR(w.closure.alpha_sl_c, 14 * kDeg, 1e-15);  // Eq. 23
  EXPECT_NEAR(w.closure.theta_c, M_PI / 2, 1e-15);      // Eq. 24
  EXPECT_DOUBLE_EQ(w.closure.beta, 1.25);
  EXPECT_DOUBLE_EQ(w.closure.k, 1.0);
  EXPECT_DOUBLE_EQ(w.closure.kappa, (1 - 0.5) / (M_PI / 2));
  EXPECT_DOUBLE_EQ(w.closure.mu_zm, std::tan(14 * kDeg));
  const ApproachFlow f = approach_flow_at(w, w.theta);
  EXPECT_DOUBLE_EQ(f.rho1, 0.55 * 2450.0);
  EXPECT_DOUBLE_EQ(f.wall_height, f.h1);  // H = h1 unless given
}

TEST(ControlVolumeScene, KappaFollowsTheMaterialRestitution) {
  EXPECT_DOUBLE_EQ(scene_with({"inflow.h1_m=0.02", "inflow.u1_m_s=0.3", "material.restitution=0.8"}).closure.kappa,
                   0.2 / (M_PI / 2));
  EXPECT_DOUBLE_EQ(scene_with({"inflow.h1_m=0.02", "inflow.u1_m_s=0.3", "closure.kappa=0.1"}).closure.kappa, 0.1);
}

TEST(ControlVolumeScene, InflowRulesGiveTheFlowTheyPromise) {
  const double g_cos = 9.81 * std::cos(20 * kDeg);
  {
    const ControlVolumeScene w = scene_with({"inflow.rule=mass_flux", "inflow.h1_m=0.02", "inflow.mass_flux_kg_m_s=5.0"});
    const ApproachFlow f = approach_flow_at(w, w.theta);
    EXPECT_NEAR(f.rho1 * f.u1 * f.h1, 5.0, 1e-12);
  }
  {
    const ControlVolumeScene w = scene_with({"inflow.rule=inertial_number", "inflow.h1_m=0.02", "inflow.inertial_number=0.2"});
    const ApproachFlow f = approach_flow_at(w, w.theta);
    EXPECT_NEAR(inertial_number(f.u1, f.h1, w.d, g_cos, f.inertial_number), 0.2, 1e-14);
  }
  {
    const ControlVolumeScene w = scene_with({"inflow.rule=uniform_flow", "inflow.h1_m=0.02"});
    const ApproachFlow f = approach_flow_at(w, w.theta);
    const double I = inertial_number(f.u1, f.h1, w.d, g_cos, f.inertial_number);
    EXPECT_NEAR(w.rheology.mu(I), std::tan(20 * kDeg), 1e-13);
    EXPECT_THROW(approach_flow_at(w, 25 * kDeg), ModelDomainError);  // Eq. 3: no uniform flow above theta_max
  }
  {
    const ControlVolumeScene w = scene_with({"inflow.rule=uniform_mass_flux", "inflow.mass_flux_kg_m_s=3.0"});
    const ApproachFlow f = approach_flow_at(w, w.theta);
    EXPECT_NEAR(f.rho1 * f.u1 * f.h1, 3.0, 1e-12);
    EXPECT_NEAR(w.rheology.mu(inertial_number(f.u1, f.h1, w.d, g_cos, f.inertial_number)), std::tan(20 * kDeg),
                1e-12);
  }
  {
    const ControlVolumeScene w = scene_with({"inflow.rule=table", "inflow.table_theta_deg=[16, 24]",
                                    "inflow.table_h1_m=[0.02, 0.03]", "inflow.table_u1_m_s=[0.1, 0.5]"});
    const ApproachFlow f = approach_flow_at(w, 20 * kDeg);
    EXPECT_NEAR(f.h1, 0.025, 1e-15);
    EXPECT_NEAR(f.u1, 0.3, 1e-15);
    EXPECT_THROW(approach_flow_at(w, 30 * kDeg), InputError);
  }
}

TEST(ControlVolumeScene, VolumeFractionFromTheRheologyIsSelfConsistent) {
  const ControlVolumeScene w = scene_with({"inflow.h1_m=0.02", "inflow.u1_m_s=0.3", "inflow.phi_source=rheology",
                                  "rheology.inertial_number=bagnold_phi"});
  const ApproachFlow f = approach_flow_at(w, w.theta);
  const double phi = f.rho1 / w.rho_p;
  const double I = inertial_number(f.u1, f.h1, w.d, 9.81 * std::cos(w.theta), f.inertial_number);
  EXPECT_NEAR(phi, calib::volume_fraction_phi(I, w.rheology.law()), 1e-12);
  EXPECT_DOUBLE_EQ(f.inertial_number.phi, phi);
}

TEST(ControlVolumeScene, MissingAndUnusedInflowKeysAreNamed) {
  EXPECT_NE(error_of({"inflow.h1_m=0.02"}).find("key 'inflow.u1_m_s': inflow.rule = 'velocity' needs this key"),
            std::string::npos);
  EXPECT_NE(error_of({"inflow.rule=uniform_flow", "inflow.h1_m=0.02", "inflow.u1_m_s=0.3"})
                .find("key 'inflow.u1_m_s': not used by inflow.rule = 'uniform_flow'"),
            std::string::npos);
  EXPECT_NE(error_of({"inflow.h1_m=0.02", "inflow.u1_m_s=0.3", "rheology.theta_max_deg=10"}).find("must exceed"),
            std::string::npos);
  EXPECT_NE(error_of({"inflow.h1_m=0.02", "inflow.u1_m_s=0.3", "rheology.source=file"}).find("rheology.file"),
            std::string::npos);
}

}  // namespace
}  // namespace wallforce
