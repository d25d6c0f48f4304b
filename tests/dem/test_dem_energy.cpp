// Energy conservation of the integrator (e = 1, mu = 0): a dense gas between two walls, periodic in x, no
// gravity. Total energy = kinetic + spring energy. Stated drift over 1e5 steps (docs/dem.md):
// |E - E0| / E0 < 1e-3 at t_c/dt = 50 (measured 0.8e-4 to 4.9e-4 over three seeds) and < 1.5e-2 at
// t_c/dt = 20 (measured up to 7.5e-3): a random walk of per-collision Verlet errors. At the paper's
// t_c/dt = 5.4 an elastic gas heats up (+24 % to +41 % over 1e5 steps), reported, asserted only as a gain over 3e4 steps.
// Also: an exploding overlap stops the run with a message naming the parameter and its range.
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dem/dem_engine.hpp"

using namespace wallforce::dem;

namespace {
constexpr double d = 1e-3, rho = 2450.0;

// n_x by n_z grains (+-10 % diameters) on a square lattice of pitch 1.15 d with random velocities.
DemState dense_gas(int n_x, int n_z, double speed, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  DemState s;
  const double pitch = 1.15 * d;
  for (int j = 0; j < n_z; ++j)
    for (int i = 0; i < n_x; ++i) {
      const double di = d * (0.9 + 0.2 * u01(rng));
      const double m = grain_mass(di, rho, GrainShape::sphere);
      const std::size_t k = s.grains.add((i + 0.5) * pitch, (j + 1.0) * pitch, 0.5 * di, m,
                                         grain_inertia(m, di, GrainShape::sphere), false);
      s.grains.vx[k] = speed * (2.0 * u01(rng) - 1.0);
      s.grains.vz[k] = speed * (2.0 * u01(rng) - 1.0);
    }
  PlaneWall floor;
  PlaneWall ceiling;
  ceiling.point = Eigen::Vector2d(0.0, (n_z + 1.0) * pitch);
  ceiling.normal = Eigen::Vector2d(0.0, -1.0);
  s.walls = {floor, ceiling};
  return s;
}

DemSetup elastic_setup(double tc_over_dt, int n_x) {
  ContactTargets t;
  t.restitution = 1.0;
  t.friction = 0.0;
  DemSetup setup;
  setup.law = make_contact_law(t);
  const double m_small = grain_mass(0.9 * d, rho, GrainShape::sphere);
  setup.time_step = collision_time_no_tension(setup.law.kn, 0.5 * m_small, 0.0) / tc_over_dt;
  setup.gravity.setZero();
  setup.length_x = n_x * 1.15 * d;
  setup.skin = 0.2 * d;
  return setup;
}

double total_energy(const DemEngine& e) { return kinetic_energy(e.state().grains) + elastic_energy(e); }
}  // namespace

TEST(EnergyConservation, DenseElasticGasOver1e5Steps) {
  for (double resolution : {50.0, 20.0}) {
    const double bound = resolution == 50.0 ? 1e-3 : 1.5e-2;
    for (unsigned seed : {7u, 8u}) {
      const DemSetup setup = elastic_setup(resolution, 10);
      DemEngine engine(setup, dense_gas(10, 10, 0.5, seed));
      const double e0 = total_energy(engine);
      double worst = 0.0;
      std::size_t contacts_seen = 0;
      for (int block = 0; block < 100; ++block) {
        engine.advance(1000);
        worst = std::max(worst, std::abs(total_energy(engine) - e0) / e0);
        contacts_seen += contact_count(engine);
      }
      EXPECT_GT(contacts_seen, 100u);  // a colliding gas, not free flight
      EXPECT_LT(worst, bound) << "t_c/dt = " << resolution << " seed " << seed;
      std::printf("t_c/dt = %.0f seed %u: drift after 1e5 steps %.3e, max excursion %.3e\n", resolution, seed,
                  (total_energy(engine) - e0) / e0, worst);
    }
  }
}

TEST(EnergyConservation, PaperResolutionHeatsElasticGas) {
  const DemSetup setup = elastic_setup(5.4, 10);  // the paper's dt for the smallest grains
  DemEngine engine(setup, dense_gas(10, 10, 0.5, 7));
  const double e0 = total_energy(engine);
  engine.advance(30000);
  const double drift = (total_energy(engine) - e0) / e0;
  EXPECT_GT(drift, 0.02);
  std::printf("relative energy drift after 3e4 steps at t_c/dt = 5.4: %.3e\n", drift);
}

TEST(InRunChecks, ExplodingOverlapNamesParameterAndRange) {
  // Two grains driven into each other far faster than kn can stop: the overlap check fires.
  DemSetup setup = elastic_setup(20.0, 10);
  DemState s = dense_gas(10, 1, 0.0, 3);
  s.grains.vx[3] = 300.0;
  s.grains.vx[4] = -300.0;
  DemEngine engine(setup, s);
  try {
    engine.advance(2000);
    FAIL() << "no error";
  } catch (const OverlapExploded& e) {  // typed, with the pair: the wall scene tells an inlet jam by it
    const std::string msg = e.what();
    EXPECT_NE(msg.find("max_overlap_ratio"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(0, 1)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("grains 3 and 4"), std::string::npos) << msg;
    EXPECT_EQ(e.a, 3u);
    EXPECT_EQ(e.b, 4u);
  }
}

TEST(InRunChecks, ExplodingOverlapOnTwoThreadsStopsWhereOneThreadStops) {
  // The threaded step learns of a deep overlap one barrier later than the serial one, after it has already
  // drifted into its spare buffer: it must still stop at the same step with the same pair and leave the
  // same state (the grains of the step that failed, not of the next).
  // Without walls the threaded step keeps no serial block and checks a step after the next one's barrier;
  // with the gas's floor and ceiling it checks in that block.
  for (const bool walls : {false, true})
  for (const std::uint64_t calls : {1u, 7u}) {  // the overlap at a call's last step, and inside a call
    std::vector<std::string> messages;
    std::vector<DemState> states;
    for (const int threads : {1, 2}) {
      DemSetup setup = elastic_setup(20.0, 10);
      setup.threads = threads;
      setup.min_grains_per_thread = 1;  // the small scene on a team
      DemState s = dense_gas(10, 1, 0.0, 3);
      if (!walls) s.walls.clear();
      s.grains.vx[3] = 300.0;
      s.grains.vx[4] = -300.0;
      DemEngine engine(setup, s);
      try {
        for (int k = 0; k < 4000; k += static_cast<int>(calls)) engine.advance(calls);
        FAIL() << "no error on " << threads << " threads";
      } catch (const OverlapExploded& e) {
        EXPECT_EQ(e.a, 3u);
        EXPECT_EQ(e.b, 4u);
        messages.push_back(e.what());
      }
      states.push_back(engine.state());
    }
    ASSERT_EQ(messages.size(), 2u);
    EXPECT_EQ(messages[0], messages[1]) << "calls of " << calls << " steps, walls " << walls;
    EXPECT_TRUE(states[0] == states[1]) << "calls of " << calls << " steps, walls " << walls;
  }
}

TEST(InRunChecks, TimeStepAboveStabilityLimitRefused) {
  DemSetup setup = elastic_setup(20.0, 10);
  setup.time_step = 1e-5;
  try {
    DemEngine engine(setup, dense_gas(10, 2, 0.0, 3));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("time_step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("must be in (0, "), std::string::npos) << msg;
  }
}
