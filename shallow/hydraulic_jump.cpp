// Conjugate depths of a standing granular jump; see hydraulic_jump.hpp.
#include "shallow/hydraulic_jump.hpp"

#include <cmath>

#include "shallow/steady_profile_cvode.hpp"
#include "core/root_bracketed.hpp"

namespace wallforce::shallow {

std::optional<double> jump_conjugate_depth(double h, double q, const ModelParams& m) {
  const double hc = critical_depth(q, m);
  if (!(h > 0.0) || !(q > 0.0) || std::abs(h - hc) <= 1e-9 * hc) return std::nullopt;
  const double target = jump_momentum_function(h, q, m);
  const auto f = [&](double y) { return jump_momentum_function(y, q, m) - target; };
  // M decreases from infinity to its minimum at h_c and grows again: widen the far end of the bracket
  // until M exceeds the target there.
  const bool subcritical = h > hc;
  double far = hc;
  for (int it = 0; it < 200 && f(far) <= 0.0; ++it) far *= subcritical ? 0.5 : 2.0;
  const double lo = subcritical ? far : hc, hi = subcritical ? hc : far;
  const auto root = find_root_bracketed(f, lo, hi, 1e-14 * hc);
  if (!root) return std::nullopt;
  return root->x;
}

}  // namespace wallforce::shallow
