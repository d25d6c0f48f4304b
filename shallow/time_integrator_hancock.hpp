#pragma once
// MUSCL-Hancock predictor (van Leer 1984; Toro 2009, Sec. 14.4.2, conservative form): the two face states
// U^-, U^+ of a cell's limited reconstruction are advanced by half a step with the cell's own flux
// difference and its centred bed term,
//   U^{-+} <- U^{-+} + dt/(2 dx) [F(U^-) - F(U^+) - (0, k g' (h^- + h^+)/2 (b^+ - b^-))],
// F the physical flux (flux_physical.hpp, beta_eff included). Both states move by the same amount, so the
// cell's mean (h^- + h^+)/2 is the time-centred depth and the slope is kept. The bed term is the one of the
// update (solver.cpp), so a lake at rest (u = 0, h + b flat) gives F(U^-) - F(U^+) = (0, k g' (h^-2 - h^+2)/2)
// = the bed term, and no change: the scheme stays well balanced with the hydrostatic reconstruction.
// Positivity: where a predicted depth would fall below zero (a cell at a dry front or a steep thin layer)
// the cell keeps its unpredicted states, which is the forward-Euler MUSCL step there; the solver redoes a
// step that still leaves a negative depth with half the dt (solver.cpp). At CFL 0.9 that happens only on
// edges thinning to a dry threshold far below the model's default (docs/shallow.md).
#include "shallow/flux_physical.hpp"

namespace wallforce::shallow {

/// Face depths, velocities and free surfaces (eta = h + b) of one cell, at its left (m) and right (p) face.
struct CellFaces {
  double hm, hp, um, up, em, ep;
};

/// `faces` advanced by half_dt_over_dx = dt / (2 dx); false (faces untouched) where a depth would turn negative.
[[gnu::always_inline]] inline bool hancock_predict(CellFaces& faces, double half_dt_over_dx, const FluxParams& p) {
  CellFaces& c = faces;
  const double bm = c.em - c.hm, bp = c.ep - c.hp;
  // from h and u directly (q = h u, u kept where wet): no division for a velocity already known
  const double um = c.hm > p.h_dry ? c.um : 0.0, up = c.hp > p.h_dry ? c.up : 0.0;
  const PhysicalFlux fm = flux_physical_only(c.hm, c.hm * um, um, p), fp = flux_physical_only(c.hp, c.hp * up, up, p);
  const double dh = half_dt_over_dx * (fm.mass - fp.mass);
  const double dq = half_dt_over_dx * (fm.momentum - fp.momentum - p.k * p.g_cos * 0.5 * (c.hm + c.hp) * (bp - bm));
  const double hm = c.hm + dh, hp = c.hp + dh;
  if (!(hm >= 0.0 && hp >= 0.0)) return false;
  const double qm = fm.mass + dq, qp = fp.mass + dq;  // fm.mass = h^- u^- (0 where dry)
  c.um = hm > p.h_dry ? qm / hm : 0.0;
  c.up = hp > p.h_dry ? qp / hp : 0.0;
  c.hm = hm;
  c.hp = hp;
  c.em += dh;  // not hm + bm: a flat surface must stay bit-flat for the hydrostatic reconstruction
  c.ep += dh;
  return true;
}

}  // namespace wallforce::shallow
