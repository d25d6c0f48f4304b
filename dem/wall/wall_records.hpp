#pragma once
// What the wall scene records as it runs: the incoming flow, the wall force and grain-count series, and the
// time sums on the x-z grid and along the base from which the measures (wall_measures.hpp) are made.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace wallforce::dem {

/// The incoming flow (control flow) at S1, from the periodic cell's own averages.
struct IncomingFlow {
  bool steady_reached = false;
  double u1 = 0.0, u1_se = 0.0;    // m/s
  double h1 = 0.0, h1_se = 0.0;    // m
  double phi1 = 0.0, phi1_se = 0.0;
  double inertial_number = 0.0, inertial_number_se = 0.0;
  double averaging_time = 0.0;     // s
  bool operator==(const IncomingFlow&) const = default;
};

struct WallSeries {
  std::vector<double> time;          // s, end of each force interval
  std::vector<double> normal;        // Fn [N/m], mean over the interval
  std::vector<double> tangential;    // Ft [N/m], mean over the interval, + away from the bed
  std::vector<double> max_ratio;     // f_max / Fn(t) at the record instant (0 if Fn(t) <= 0)
  std::vector<double> contacts;      // wall contacts at the record instant
  bool operator==(const WallSeries&) const = default;
};

struct WallSamples {
  std::vector<double> time;          // s
  std::vector<double> held;          // free grains in the channel
  std::vector<double> kinetic_energy;  // J per held grain
  bool operator==(const WallSamples&) const = default;
};

/// Time sums on the x-z grid and along the base (averaging phase).
struct WallFieldSums {
  std::uint64_t samples = 0;
  std::size_t nx = 0, nz = 0;
  std::vector<double> area, mass, mom_x, mom_z;  // per cell, row-major [iz * nx + ix]
  std::size_t basal_bins = 0;
  std::vector<double> basal_fx, basal_fz;        // force of the flow on the base, per bin
  bool operator==(const WallFieldSums&) const = default;
};

}  // namespace wallforce::dem
