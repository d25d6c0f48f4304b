#include "control_volume/wall_free_inflow.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/root_bracketed.hpp"

namespace wallforce {

FlowSection wall_free_flow_upstream(const FlowSection& at, double theta, double g, double beta, double mu,
                                    double upstream) {
  const double g_cos = g * std::cos(theta), q = at.u * at.h;
  const double u_c = std::cbrt(g_cos * q / beta);
  const auto E = [&](double u) { return 0.5 * beta * u * u + g_cos * q / u; };
  const double Fr = at.u / std::sqrt(g_cos * at.h);
  if (!(at.u > u_c))
    throw ModelDomainError(fmt::format(
        "at theta = {:.4g} deg the incoming flow is not supercritical (Fr = {:.3g}, beta Fr^2 = {:.3g} <= 1): above "
        "theta_max the influence-zone closure brings it upstream to S1 along its wall-free acceleration, which "
        "needs beta Fr^2 > 1 (the DEM reference: Fr = 2.3-4.5)", theta * 180.0 / M_PI, Fr, beta * Fr * Fr));
  const double target = E(at.u) - g * (std::sin(theta) - mu * std::cos(theta)) * upstream;
  if (target == E(at.u)) return at;
  if (!(target > E(u_c)))
    throw ModelDomainError(fmt::format(
        "at theta = {:.4g} deg the wall-free flow (Fr = {:.3g}, mu = {:.4g}) would be critical within the {:.4g} m "
        "between S1 and the wall: no supercritical flow upstream reaches the incoming flow given",
        theta * 180.0 / M_PI, Fr, mu, upstream));
  // Accelerating towards the wall: u_S1 in (u_c, u); decelerating: above u, below sqrt(2 E / beta) where
  // E(u) > beta u^2 / 2 >= target.
  const bool slower = target < E(at.u);
  const double lo = slower ? u_c : at.u, hi = slower ? at.u : std::sqrt(2.0 * target / beta);
  const auto root = find_root_bracketed([&](double u) { return E(u) - target; }, lo, hi, 1e-14 * at.u);
  if (!root) throw ModelDomainError("wall-free flow upstream of the wall: the root of its momentum integral was not found");
  return {q / root->x, root->x};
}

}  // namespace wallforce
