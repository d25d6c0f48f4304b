// Head-on binary collisions through the whole engine against the analytic no-tension linear spring-dashpot
// (Schwager & Poeschel 2008): restitution and contact duration within 0.5 % at fine dt, for several mass
// ratios and against a fixed grain; oblique impacts on a wall never gain energy.
#include <cmath>

#include <gtest/gtest.h>

#include "dem/binary_collision.hpp"
#include "dem/dem_engine.hpp"

using namespace wallforce::dem;

namespace {
struct Case {
  double restitution;
  double mass_ratio;  // m_b / m_a; 0 = fixed b
};

class BinaryCollision : public ::testing::TestWithParam<Case> {};
}  // namespace

TEST_P(BinaryCollision, RestitutionAndDurationMatchAnalytic) {
  const Case c = GetParam();
  ContactTargets t;
  t.restitution = c.restitution;
  const ContactLaw law = make_contact_law(t);
  BinaryCollisionSetup s;
  s.mass_a = 1.28e-6;
  s.radius_a = 5e-4;
  s.mass_b = c.mass_ratio * s.mass_a;
  s.radius_b = c.mass_ratio > 0.0 ? s.radius_a * std::cbrt(c.mass_ratio) : s.radius_a;
  const double m_eff = c.mass_ratio > 0.0 ? s.mass_a * s.mass_b / (s.mass_a + s.mass_b) : s.mass_a;
  const CollisionFigures analytic = collision_figures(law, m_eff);
  s.time_step = analytic.collision_time / 2000.0;
  const BinaryCollisionResult r = binary_collision(law, s);
  // Independent of the calibration: the analytic value of the no-tension law at this zeta, and the target.
  EXPECT_NEAR(r.restitution, restitution_no_tension(law.zeta), 5e-3 * c.restitution);
  EXPECT_NEAR(r.restitution, c.restitution, 5e-3 * c.restitution);
  EXPECT_NEAR(r.contact_time, analytic.collision_time, 5e-3 * analytic.collision_time);
}

INSTANTIATE_TEST_SUITE_P(MassRatios, BinaryCollision,
                         ::testing::Values(Case{0.5, 1.0}, Case{0.5, 2.0}, Case{0.5, 8.0}, Case{0.5, 0.0},
                                           Case{0.9, 1.0}, Case{0.9, 0.0}, Case{0.2, 3.0}, Case{1.0, 1.0}));

TEST(BinaryCollisionCoarse, RestitutionAgainstResolution) {
  // Velocity Verlet with the mid-step dashpot: at coarse dt one collision's restitution depends on the
  // contact phase; its phase mean drifts below the target. Figures measured on this engine (docs/dem.md):
  // t_c/dt = 6.4: mean 0.487, range [0.43, 0.55]; t_c/dt = 50: mean 0.498. Pinned as a regression.
  const ContactLaw law = make_contact_law(ContactTargets{});
  BinaryCollisionSetup s;
  s.mass_a = s.mass_b = 1.28282e-6;
  const double t_c = collision_figures(law, 0.5 * s.mass_a).collision_time;
  s.time_step = t_c / 6.4;
  const RestitutionSpread coarse = binary_collision_restitution_spread(law, s, 32);
  EXPECT_NEAR(coarse.mean, 0.487, 0.003);
  EXPECT_GT(coarse.max - coarse.min, 0.08);
  s.time_step = t_c / 50.0;
  const RestitutionSpread medium = binary_collision_restitution_spread(law, s, 32);
  EXPECT_NEAR(medium.mean, 0.498, 0.002);
  EXPECT_LT(medium.max - medium.min, 0.02);
  s.time_step = t_c / 2000.0;
  const RestitutionSpread fine = binary_collision_restitution_spread(law, s, 4);
  EXPECT_NEAR(fine.mean, 0.5, 1e-3);
  EXPECT_LT(fine.max - fine.min, 1e-3);
}

TEST(WallImpact, ObliqueImpactsNeverGainEnergy) {
  for (double e : {0.3, 0.5, 0.9, 0.99, 1.0}) {
    ContactTargets t;
    t.restitution = e;
    const ContactLaw law = make_contact_law(t);
    for (double angle_deg : {5.0, 20.0, 45.0, 70.0, 89.0}) {
      for (double spin : {-300.0, 0.0, 500.0}) {
        DemSetup setup;
        setup.law = law;
        setup.gravity.setZero();
        setup.length_x = 0.1;
        setup.skin = 1e-4;
        setup.time_step = 5e-7;
        const double r = 5e-4, m = 1.28e-6;
        DemState st;
        st.grains.add(0.05, r + 1e-5, r, m, 0.4 * m * r * r, false);
        const double a = angle_deg * M_PI / 180.0;
        st.grains.vx[0] = 0.5 * std::cos(a);
        st.grains.vz[0] = -0.5 * std::sin(a);
        st.grains.omega[0] = spin;
        st.walls.push_back(PlaneWall{});
        DemEngine engine(setup, st);
        const double before = kinetic_energy(engine.state().grains);
        engine.advance(2000);
        ASSERT_GT(engine.state().grains.vz[0], 0.0) << "grain must have bounced";
        // Dissipative contacts: strictly no gain. e = 1: the Verlet energy error of one contact,
        // bounded by (omega0 dt)^2 with omega0 = sqrt(kn / m).
        const double omega_dt2 = law.kn / m * setup.time_step * setup.time_step;
        const double allowed = e < 1.0 ? 1e-12 : omega_dt2;
        EXPECT_LE(kinetic_energy(engine.state().grains), before * (1.0 + allowed))
            << "e=" << e << " angle=" << angle_deg << " spin=" << spin;
      }
    }
  }
}
