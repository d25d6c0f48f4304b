#pragma once
// Grains entering and leaving a run (open boundaries: the wall scene's inflow and outflow).
// Removal keeps the order of the remaining grains, so the neighbour list's rows stay sorted after renumbering
// and every surviving contact keeps its tangential spring (pairs and walls); the list stays valid for the
// grains it knew, and the state is marked for a fresh force evaluation, which DemEngine::grains_changed() (or a
// new DemEngine made from it) performs. Grains are appended with Grains::add and start with no contact history.
#include <cstdint>
#include <vector>

#include "dem/dem_engine.hpp"

namespace wallforce::dem {

/// Removes the grains with keep[i] == 0; returns how many were removed.
std::size_t grains_remove(DemState& state, const std::vector<std::uint8_t>& keep);

}  // namespace wallforce::dem
