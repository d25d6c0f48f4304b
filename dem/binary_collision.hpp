#pragma once
// Numerical head-on binary collision through the full engine (neighbour list, contact law, Verlet), used
// by the validation tests and by the work-precision study: the restitution and contact duration actually
// produced at a given dt, to compare with the analytic no-tension values of contact_parameters.hpp.
#include "dem/contact_parameters.hpp"

namespace wallforce::dem {

struct BinaryCollisionSetup {
  double mass_a = 1e-6, radius_a = 5e-4;   // kg, m
  double mass_b = 1e-6, radius_b = 5e-4;   // kg, m; mass_b <= 0 makes b a fixed grain
  double approach_speed = 0.1;             // m/s, relative normal speed before contact
  double time_step = 1e-8;                 // s
  double contact_phase = 0.5;              // in [0, 1): when, within a step, the surfaces meet
};

struct BinaryCollisionResult {
  double restitution = 0.0;    // -(relative normal velocity after) / (before)
  double contact_time = 0.0;   // s, steps with a positive normal force times dt
  double max_overlap = 0.0;    // m
};

BinaryCollisionResult binary_collision(const ContactLaw& law, const BinaryCollisionSetup& setup);

}  // namespace wallforce::dem

namespace wallforce::dem {

/// Restitution over `phases` evenly spread contact phases: at coarse dt the outcome of one collision
/// depends on where in a step the surfaces meet, so the mean and spread are what characterise dt.
struct RestitutionSpread {
  double mean = 0.0, min = 0.0, max = 0.0;
};
RestitutionSpread binary_collision_restitution_spread(const ContactLaw& law, BinaryCollisionSetup setup,
                                                      int phases);

}  // namespace wallforce::dem
