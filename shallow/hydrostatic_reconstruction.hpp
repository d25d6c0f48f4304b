#pragma once
// Hydrostatic reconstruction (Audusse, Bouchut, Bristeau, Klein & Perthame, SIAM J. Sci. Comput. 25,
// 2004) for the bed term -k g' h d_x b. At an interface with reconstructed depths h_L, h_R and free
// surfaces eta_L = h_L + b_L, eta_R = h_R + b_R:
//   b* = max(b_L, b_R),  h*_K = max(0, eta_K - b*),  U*_K = (h*_K, h*_K u_K)
// The numerical flux is evaluated on (U*_L, U*_R); the momentum flux seen by the left cell gets
// + 1/2 k g' (h_L^2 - h*_L^2) and the one seen by the right cell + 1/2 k g' (h_R^2 - h*_R^2). With the
// centred cell term -k g' (h^+_{i-1/2} + h^-_{i+1/2})/2 (b^-_{i+1/2} - b^+_{i-1/2}) the scheme is
// second order, keeps h >= 0 and preserves u = 0, h + b = const exactly (up to round-off).
#include <algorithm>

#include "shallow/model_params.hpp"
#include "shallow/state.hpp"

namespace wallforce::shallow {

struct HydrostaticInterface {
  PointState left;   // U*_L
  PointState right;  // U*_R
  double pressure_left = 0.0;   // 1/2 k g' (h_L^2 - h*_L^2), added to the left cell's momentum flux
  double pressure_right = 0.0;  // 1/2 k g' (h_R^2 - h*_R^2), added to the right cell's momentum flux
};

/// h, u and eta = h + b on each side of the interface.
inline HydrostaticInterface hydrostatic_reconstruction(double hL, double uL, double etaL, double hR,
                                                       double uR, double etaR, const FluxParams& p) {
  const double bL = etaL - hL, bR = etaR - hR;
  const double b_star = std::max(bL, bR);
  // From eta directly, so that a flat free surface gives bit-identical h* on both sides.
  const double hsL = std::max(0.0, etaL - b_star);
  const double hsR = std::max(0.0, etaR - b_star);
  HydrostaticInterface r;
  r.left = {hsL, hsL * uL};
  r.right = {hsR, hsR * uR};
  const double half_kg = 0.5 * p.k * p.g_cos;
  r.pressure_left = half_kg * (hL * hL - hsL * hsL);
  r.pressure_right = half_kg * (hR * hR - hsR * hsR);
  return r;
}

}  // namespace wallforce::shallow
