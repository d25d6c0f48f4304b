#pragma once
// Each model's flow along the bed near the wall, for the profile figures of `cross-validate` (issue 16,
// item 1): the free surface and the top of the dead zone (heights normal to the bed, the wall at x = 0,
// x < 0 upstream), and the basal friction tau/sigma on the true bed. The DEM's are its time-averaged
// fields (`/fields`, `/basal` of a run's wall.h5); the steady and shallow paths' are their depth and
// effective bed (the dead-zone triangle is the bed they flow over), with their rheology's mu(I) of the
// local depth and speed upstream of the dead zone and the closure's mu_zm under it (what their balance,
// Eq. 16, puts there); the analytic model's is its control volume (Eq. 10: the dead-zone triangle under a
// straight free surface from h1 at -L to H + h2 / cos(alpha) at the wall).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wallforce {

struct ApproachFlow;
struct WallForcePrediction;
struct ShallowCase;
struct SteadyWallRun;
struct ShallowWallRun;

struct BedProfile {
  std::vector<double> x;          // m, relative to the wall, < 0 upstream
  std::vector<double> surface;    // m above the bed: the free surface
  std::vector<double> dead_zone;  // m above the bed: the top of the static material (0 where there is none)
  std::vector<double> friction_x;  // m, where the basal friction is given
  std::vector<double> friction;    // tau / sigma on the bed
};

/// The analytic model's control volume of `p` for `flow`, with the closure's basal friction mu_zm under it.
BedProfile analytic_bed_profile(const ApproachFlow& flow, const WallForcePrediction& p, double mu_zm);
BedProfile steady_bed_profile(const ShallowCase& c, const SteadyWallRun& run);
/// From the run's last snapshot (the end of its averaging window).
BedProfile shallow_bed_profile(const ShallowCase& c, const ShallowWallRun& run);

/// Root-mean-square difference, m, of a model's free surface from the DEM's at the DEM's columns in
/// [x_from, 0): the model's surface linear between its points and held at its first point upstream of them
/// (the undisturbed flow a model assumes outside its own profile), at its last point downstream.
double surface_rms_difference(const BedProfile& model, const BedProfile& dem, double x_from);

/// The time-averaged surface, dead zone and basal friction of a DEM wall run's file; empty (with `why`) where
/// the file is missing or its fields are absent, of unequal lengths or not finite.
std::optional<BedProfile> read_dem_bed_profile(const std::filesystem::path& wall_h5, std::string& why);

}  // namespace wallforce
