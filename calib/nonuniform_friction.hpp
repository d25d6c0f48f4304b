#pragma once
// Effective friction from a gradually varied (accelerating) steady flow, Faug et al. 2009, Eq. (5):
// the depth-averaged momentum balance, Eq. (4),
//   beta d(h u^2)/dx = (tan theta - mu* - k dh/dx) g h cos theta,
// solved for mu* with centred differences over a window Delta x around x0:
//   mu*(x0) = tan theta - k [Delta h / Delta x] - beta / (g h cos theta) [Delta(h u^2) / Delta x],
// Delta = value at x0 + Delta x/2 minus value at x0 - Delta x/2 (x down-slope), which is the sign Eq. (4)
// implies. The paper prints Delta h = h(x0 - 100 d) - h(x0 + 100 d), which flips both difference terms;
// with that reading an accelerating flow (h falling, h u^2 rising down-slope) would get mu* > tan theta,
// against the paper's own remark that its basal friction is below tan theta (Sec. III D). The printed
// form is kept as an option to reproduce the paper's numbers. The paper used beta = 1 (inset of Fig. 2:
// beta = 5/4), k = 1 and Delta x = 200 d.
#include <vector>

#include "core/inertial_number.hpp"

namespace wallforce::calib {

enum class Eq5Differences { consistent_with_eq4, as_printed };

struct Eq5Parameters {
  double beta = 1.0;              // momentum-flux profile factor
  double k = 1.0;                 // sigma_xx / sigma_yy
  double window = 0.2;            // m, Delta x (the paper: 200 d)
  double g = 9.81;                // m/s^2
  Eq5Differences differences = Eq5Differences::consistent_with_eq4;
};

/// Eq. (5) from the depth and velocity at the window's ends and its centre depth (all SI).
double eq5_mu_star(double theta, double h_upstream, double u_upstream, double h_downstream, double u_downstream,
                   double h_centre, const Eq5Parameters& p);

/// A depth and velocity profile along a channel, x increasing down-slope (m, m, m/s).
struct ChannelProfile {
  std::vector<double> x, h, u;
};

struct NonuniformPoint {
  double x0 = 0;       // m
  double h = 0, u = 0;  // at x0
  double I = 0;        // Eq. 1 (or its general form) at x0
  double mu_star = 0;  // Eq. 5
};

/// Eq. (5) at x0, the profile interpolated linearly; InputError when the window leaves the profile.
NonuniformPoint nonuniform_point(const ChannelProfile& profile, double x0, double theta, double d,
                                 const InertialNumberDefinition& definition, const Eq5Parameters& p);

}  // namespace wallforce::calib
