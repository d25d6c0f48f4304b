#pragma once
// The time schemes of the hyperbolic part, a closed set chosen once at set-up (solver.cpp):
//   ssp_rk2, ssp_rk3  method of lines: the MUSCL semi-discretisation advanced by SSP Runge-Kutta
//                     (time_integrator_ssp.hpp); every stage is a forward-Euler step, positive for Courant
//                     numbers <= 1/2 (MUSCL + HLL), so two or three Riemann solves per face per step
//   muscl_hancock     one stage (van Leer 1984; Toro 2009, Sec. 14.4): the reconstructed face states of each
//                     cell are advanced half a step by that cell's own flux difference
//                     (time_integrator_hancock.hpp), then one Riemann solve per face with those time-centred
//                     states updates the cells; second order in space and time, linearly stable up to a
//                     Courant number of 1 and L1-stable (Berthon, Numer. Math. 104, 27, 2006), so one Riemann
//                     solve per face per step at about twice the SSP step
#include <cstddef>

namespace wallforce::shallow {

enum class TimeIntegrator { ssp_rk2, ssp_rk3, muscl_hancock };

/// The largest Courant number a step of the scheme may take (the default stage limit of the solver).
inline double time_integrator_cfl_bound(TimeIntegrator ti) { return ti == TimeIntegrator::muscl_hancock ? 1.0 : 0.5; }

/// Fraction of the step by which the face states are advanced before the fluxes (0: none).
inline double time_integrator_predictor_fraction(TimeIntegrator ti) {
  return ti == TimeIntegrator::muscl_hancock ? 0.5 : 0.0;
}

}  // namespace wallforce::shallow
