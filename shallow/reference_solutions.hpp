#pragma once
// Exact reference solutions for verification (tests, work-precision benchmark); sources per function.
#include <algorithm>
#include <cmath>

namespace wallforce::shallow::reference {

struct HU {
  double h;
  double u;
};

/// Ritter (1892) dam break over a dry, flat, frictionless bed (Stoker 1957, Sec. 10.7; Delestre et al.,
/// Int. J. Numer. Meth. Fluids 72 (2013), SWASHES Sec. 4.1.2), with the pressure celerity
/// c0 = sqrt(k g cos(theta) h0) of the depth-averaged model (beta = 1): for xi = (x - x0)/t
///   h = h0                          xi <= -c0
///   h = (2 c0 - xi)^2 / (9 k g')    -c0 < xi < 2 c0,   u = 2 (xi + c0) / 3
///   h = 0                           xi >= 2 c0
inline HU ritter(double x, double t, double x0, double h0, double kg) {
  const double c0 = std::sqrt(kg * h0);
  const double xi = (x - x0) / t;
  if (xi <= -c0) return {h0, 0.0};
  if (xi >= 2.0 * c0) return {0.0, 0.0};
  return {(2.0 * c0 - xi) * (2.0 * c0 - xi) / (9.0 * kg), 2.0 * (xi + c0) / 3.0};
}

/// Mangeney, Heinrich & Roche, Pure Appl. Geophys. 157, 1081 (2000): dam break of an infinite
/// reservoir on a plane inclined at theta with Coulomb friction tan(delta) < tan(theta). In the frame
/// moving with the constant acceleration m = g cos(theta) (tan(theta) - tan(delta)) the flow is
/// Ritter's:  h = (2 c0 t - (x - x0) + m t^2 / 2)^2 / (9 g' t^2),
///            u = 2/3 ((x - x0 - m t^2/2)/t + c0) + m t   (Ritter velocity in the moving frame plus m t)
inline HU mangeney(double x, double t, double x0, double h0, double kg, double m) {
  const double shift = 0.5 * m * t * t;
  HU r = ritter(x - shift, t, x0, h0, kg);
  r.u += m * t;
  if (r.h == 0.0) r.u = 0.0;
  return r;
}

}  // namespace wallforce::shallow::reference
