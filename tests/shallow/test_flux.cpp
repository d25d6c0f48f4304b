// Numerical fluxes: consistency F(U, U) = F(U) (the defining property of a conservative flux), the
// limiter values, and the hydrostatic reconstruction on a flat free surface.
#include <gtest/gtest.h>

#include <cmath>

#include "shallow/flux_hll.hpp"
#include "shallow/flux_hllc.hpp"
#include "shallow/flux_rusanov.hpp"
#include "shallow/hydrostatic_reconstruction.hpp"
#include "shallow/reconstruction_muscl.hpp"

using namespace wallforce::shallow;

namespace {
FluxParams params(double beta) { return {9.81 * std::cos(0.3), beta, 0.8, 1e-10}; }
}  // namespace

TEST(FluxConsistency, AllFluxesReduceToPhysicalFlux) {
  for (double beta : {1.0, 1.25}) {
    const FluxParams p = params(beta);
    for (const PointState U : {PointState{0.3, 0.9}, PointState{0.1, -0.05}, PointState{2.0, 0.0},
                               PointState{0.05, 1.5}}) {
      const FluxResult exact = flux_physical(U, p);
      for (const FluxResult f : {flux_hll(U, U, p), flux_hll(U, U, p, wave_speeds_einfeldt{}),
                                 flux_hllc(U, U, p), flux_rusanov(U, U, p)}) {
        EXPECT_NEAR(f.mass, exact.mass, 1e-14 * (1 + std::abs(exact.mass)));
        EXPECT_NEAR(f.momentum, exact.momentum, 1e-13 * (1 + std::abs(exact.momentum)));
      }
    }
  }
}

TEST(FluxConsistency, PhysicalFluxFormula) {
  const FluxParams p = params(1.25);
  const FluxResult f = flux_physical({0.4, 0.8}, p);
  EXPECT_DOUBLE_EQ(f.mass, 0.8);
  EXPECT_DOUBLE_EQ(f.momentum, 1.25 * 0.8 * 2.0 + 0.5 * 0.8 * p.g_cos * 0.16);
  // eigenvalues of the Jacobian [[0, 1], [-beta u^2 + k g' h, 2 beta u]]
  const double u = 2.0, tr = 2 * 1.25 * u, det = -(-1.25 * u * u + 0.8 * p.g_cos * 0.4);
  EXPECT_NEAR(f.s_right, 0.5 * (tr + std::sqrt(tr * tr - 4 * det)), 1e-12);
  EXPECT_NEAR(f.s_left, 0.5 * (tr - std::sqrt(tr * tr - 4 * det)), 1e-12);
}

TEST(FluxConsistency, WaveSpeedsAreJacobianEigenvaluesWithDepthDependentBeta) {
  FluxParams p = params(1.25);
  p.h_beta = 0.01;
  const PointState U{0.012, 0.03};
  const double e = 1e-7;
  // finite-difference Jacobian of the physical flux
  const double dF2dh = (flux_physical({U.h + e, U.q}, p).momentum - flux_physical({U.h - e, U.q}, p).momentum) / (2 * e);
  const double dF2dq = (flux_physical({U.h, U.q + e}, p).momentum - flux_physical({U.h, U.q - e}, p).momentum) / (2 * e);
  const double disc = std::sqrt(dF2dq * dF2dq + 4 * dF2dh);
  const FluxResult f = flux_physical(U, p);
  EXPECT_NEAR(f.s_left, 0.5 * (dF2dq - disc), 1e-6);
  EXPECT_NEAR(f.s_right, 0.5 * (dF2dq + disc), 1e-6);
  EXPECT_NEAR(beta_effective(1e3, 1.25, 0.01).value, 1.25, 1e-9);
  EXPECT_NEAR(beta_effective(1e-6, 1.25, 0.01).value, 1.0, 1e-8);
}

TEST(FluxConsistency, DryNeighbourGivesDryFrontSpeedAndNoFluxBetweenDryCells) {
  const FluxParams p = params(1.0);
  const PointState wet{0.5, 0.0}, dry{0.0, 0.0};
  const WaveSpeeds s = wave_speeds_davis{}(wet, dry, p);
  EXPECT_NEAR(s.s_right, 2.0 * std::sqrt(p.k * p.g_cos * 0.5), 1e-14);  // u + 2c (Toro 2001)
  const FluxResult f = flux_hll(dry, dry, p);
  EXPECT_EQ(f.mass, 0.0);
  EXPECT_EQ(f.momentum, 0.0);
  EXPECT_GT(flux_hll(wet, dry, p).mass, 0.0);
  EXPECT_GT(flux_hllc(wet, dry, p).mass, 0.0);
  EXPECT_GT(flux_rusanov(wet, dry, p).mass, 0.0);
}

TEST(FluxConsistency, HllUpwindsSupersonicStates) {
  const FluxParams p = params(1.0);
  const PointState L{0.1, 2.0}, R{0.12, 2.1};  // u >> c: all waves to the right
  EXPECT_DOUBLE_EQ(flux_hll(L, R, p).mass, flux_physical(L, p).mass);
  EXPECT_DOUBLE_EQ(flux_hllc(L, R, p).momentum, flux_physical(L, p).momentum);
}

TEST(Limiters, KnownValues) {
  EXPECT_EQ(limited_slope(Limiter::minmod, 1.0, 3.0), 1.0);
  EXPECT_EQ(limited_slope(Limiter::minmod, -1.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::van_leer, 1.0, 3.0), 1.5);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::mc, 1.0, 3.0), 2.0);
  EXPECT_DOUBLE_EQ(limited_slope(Limiter::mc, 1.0, 1.2), 1.1);
  EXPECT_EQ(limited_slope(Limiter::first_order, 1.0, 1.0), 0.0);
  for (Limiter l : {Limiter::minmod, Limiter::van_leer, Limiter::mc})
    EXPECT_LE(std::abs(limited_slope(l, 0.3, 5.0)), 2 * 0.3);
}

TEST(HydrostaticReconstruction, FlatSurfaceOverStepGivesEqualStarDepths) {
  const FluxParams p = params(1.0);
  // eta = 1.0 on both sides, bed 0.2 left and 0.7 right
  const HydrostaticInterface r = hydrostatic_reconstruction(0.8, 0.0, 1.0, 0.3, 0.0, 1.0, p);
  EXPECT_EQ(r.left.h, r.right.h);
  EXPECT_DOUBLE_EQ(r.left.h, 0.3);
  EXPECT_DOUBLE_EQ(r.pressure_left, 0.5 * p.k * p.g_cos * (0.64 - 0.09));
  EXPECT_NEAR(r.pressure_right, 0.0, 1e-15);
  // a bed step higher than the free surface: the left side sees a wall (h* = 0)
  const HydrostaticInterface w = hydrostatic_reconstruction(0.5, 1.0, 0.5, 0.0, 0.0, 2.0, p);
  EXPECT_EQ(w.left.h, 0.0);
  EXPECT_EQ(w.right.h, 0.0);
}
