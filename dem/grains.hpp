#pragma once
// Grains as a structure of arrays: what the hot loops stream over.
// Coordinates (x, z) form a right-handed plane frame, x along the flow (periodic), z normal to the bed;
// omega is the angular velocity counter-clockwise in that frame and torque its conjugate.
// A fixed grain (rough base) has inv_mass = inv_inertia = 0: it is never moved, but it receives forces,
// which is how the basal stresses are measured.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wallforce::dem {

struct Grains {
  std::vector<double> x, z;            // m
  std::vector<double> vx, vz;          // m/s
  std::vector<double> omega;           // rad/s
  std::vector<double> fx, fz, torque;  // N, N m (last force evaluation)
  std::vector<double> radius;          // m
  std::vector<double> mass;            // kg
  std::vector<double> inv_mass;        // 1/kg, 0 for fixed grains
  std::vector<double> inv_inertia;     // 1/(kg m^2), 0 for fixed grains (or rotation locked)
  std::vector<std::uint8_t> fixed;     // 1 for base grains

  std::size_t size() const { return x.size(); }

  /// Appends a grain at rest; a fixed grain gets inv_mass = inv_inertia = 0.
  std::size_t add(double x0, double z0, double r, double m, double inertia, bool is_fixed) {
    x.push_back(x0);
    z.push_back(z0);
    vx.push_back(0.0);
    vz.push_back(0.0);
    omega.push_back(0.0);
    fx.push_back(0.0);
    fz.push_back(0.0);
    torque.push_back(0.0);
    radius.push_back(r);
    mass.push_back(m);
    inv_mass.push_back(is_fixed ? 0.0 : 1.0 / m);
    inv_inertia.push_back(is_fixed ? 0.0 : 1.0 / inertia);
    fixed.push_back(is_fixed ? 1 : 0);
    return x.size() - 1;
  }

  bool operator==(const Grains&) const = default;
};

}  // namespace wallforce::dem
