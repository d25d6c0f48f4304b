#pragma once
// Mass and moment of inertia of a grain of diameter d and density rho.
//   sphere (moving in a plane, the paper's PFC2D set-up): m = pi rho d^3 / 6, I = m d^2 / 10
//   disk per unit thickness:                               m = pi rho d^2 / 4, I = m d^2 / 8
// The out-of-plane thickness turns 2D sums into stresses: a monolayer of spheres of mean diameter d has
// thickness d (so phi_3D = (2/3) phi_2D, as in the paper); disks have unit thickness.
#include <cmath>

namespace wallforce::dem {

/// Grain shape: spheres moving in a plane (the paper, PFC2D) or disks per unit thickness.
enum class GrainShape { sphere, disk };

inline double grain_mass(double d, double rho, GrainShape shape) {
  return shape == GrainShape::sphere ? M_PI * rho * d * d * d / 6.0 : M_PI * rho * d * d / 4.0;
}

inline double grain_inertia(double m, double d, GrainShape shape) {
  return shape == GrainShape::sphere ? m * d * d / 10.0 : m * d * d / 8.0;
}

inline double out_of_plane_thickness(double d_mean, GrainShape shape) {
  return shape == GrainShape::sphere ? d_mean : 1.0;
}

}  // namespace wallforce::dem
