#pragma once
// The incoming flow of the accelerating regime (theta > theta_max, where no steady uniform flow exists) at the
// influence zone's upstream section S1, from the same flow given at the wall's place without the wall
// (issue 16, docs/control_volume_model.md). Upstream of the raised surface the flow is the wall-free flow, so
// between S1 and the wall's place it obeys the steady depth-averaged (Savage-Hutter) momentum balance with
// lithostatic pressure (k = 1), one shape factor beta and one basal friction mu:
//   d/dx (beta q u + g cos(theta) h^2 / 2) = g h (sin(theta) - mu cos(theta)),   q = u h constant,
// which integrates exactly (divide by q, use h' = -q u' / u^2) to
//   E(u) = beta u^2 / 2 + g cos(theta) q / u,   E(u_wall) - E(u_S1) = g (sin(theta) - mu cos(theta)) L_S1.
// E falls to its minimum at the critical velocity u_c^3 = g cos(theta) q / beta (beta Fr^2 = 1) and rises
// above it: a supercritical flow (the reference's Fr = 2.3-4.5 above theta_max) has one root u_S1 > u_c.
// Taking mu and beta constant over the zone is the approximation: mu*(I) is the rheology's at the wall's flow
// (above its calibrated range it is the table's last value), and I changes by under 10 % over the zone in the
// reference.

namespace wallforce {

/// A section of the flow: depth normal to the bed and depth-averaged velocity.
struct FlowSection {
  double h = 0;  // m
  double u = 0;  // m/s
};

/// The wall-free flow the distance `upstream` [m] above the section `at`, on slope theta [rad] with gravity g,
/// shape factor beta and basal friction mu (both constant). ModelDomainError where `at` is not supercritical
/// (beta Fr^2 <= 1: the integral's root is not unique) or where no supercritical flow upstream reaches `at`
/// (the flow would pass through the critical point within `upstream`).
FlowSection wall_free_flow_upstream(const FlowSection& at, double theta, double g, double beta, double mu,
                                    double upstream);

}  // namespace wallforce
