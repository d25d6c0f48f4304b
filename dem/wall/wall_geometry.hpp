#pragma once
// The wall scene's domain: its layout is sketched in dem/wall/wall_runner.hpp and docs/dem_wall.md.
#include <cstdint>

namespace wallforce::dem {

/// Lengths of the domain, in engine coordinates (m).
struct WallGeometry {
  double x0 = 0.0, x_inlet = 0.0, x_wall = 0.0, x_outlet = 0.0;
  double x_end = 0.0;             // grains beyond are removed (x_outlet for the periodic cell feed)
  double x_gate = 0.0;            // reservoir feed: the gate (= x_inlet); 0 otherwise
  double cell_length = 0.0;       // L_p
  double wall_height = 0.0;       // H
  double z_base = 0.0;            // bed level (tops of base grains)
  double upstream_estimate = 0.0; // H / tan(theta - theta_min)
  double thickness = 0.0;         // out-of-plane thickness (d for spheres)
  std::uint64_t reservoir_target = 0;  // reservoir feed: grains kept in the reservoir (the initial fill)
  std::uint64_t base_grains = 0, ghost_grains = 0;  // channel indices [0, base) base, [base, base+ghost) ghosts
  std::uint64_t inflow_base_grains = 0;              // periodic cell: base grains first
  bool operator==(const WallGeometry&) const = default;
};

}  // namespace wallforce::dem
