#pragma once
// The DEM cases of a scene: the [dem] table (time step, threads, seed, neighbour skin, checkpoints)
// and the [chute] table (periodic steady uniform flow), with the grain material and slope shared by
// every model ([material], [slope]).
#include "dem/chute_scene.hpp"
#include "dem/hstop_scene.hpp"
#include "dem/wall/wall_runner.hpp"
#include "core/scene_schema.hpp"

namespace wallforce {

void declare_dem_scene_keys(SceneSchema& schema);

/// InputError names the key at fault.
dem::ChuteConfig build_chute_config(const Scene& scene);

/// The h_stop measurement at one slope (degrees): the chute's keys plus the [hstop] bracket.
dem::HstopConfig build_hstop_config(const Scene& scene, double theta_deg);
std::vector<double> hstop_slopes(const Scene& scene);

/// The DEM wall scene (wallforce dem wall): the control flow from the [chute] keys (its periodic cell is the
/// inflow) plus the [wall_dem] table.
dem::WallConfig build_wall_dem_config(const Scene& scene);

/// Wall-clock seconds between checkpoints of a long DEM run (dem.checkpoint_interval_s).
double dem_checkpoint_interval(const Scene& scene);

}  // namespace wallforce
