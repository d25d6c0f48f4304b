#pragma once
// The consistency of a DemState read from a file (a checkpoint), before an engine is made from it: every
// per-grain array has one entry per grain, every number is finite, masses and radii are positive, the
// neighbour list's rows and partners index existing grains and pairs. A state that passes cannot make
// the engine read or write outside its arrays; whether it is the state that was written is the
// checkpoint checksum's business (src/checkpoint/dem_state_archive.hpp).
#include <string>

#include "dem/dem_engine.hpp"

namespace wallforce::dem {

/// The first inconsistency found, in words naming the array; empty when the state is consistent.
std::string dem_state_defect(const DemState& state);

}  // namespace wallforce::dem
