#include "src/compare/bed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control_volume/wall_force_model.hpp"
#include "core/hdf5_file.hpp"
#include "core/inertial_number.hpp"
#include "dem/depth_profiles.hpp"
#include "shallow/bed_dead_zone.hpp"
#include "shallow/friction_law.hpp"
#include "src/runners/shallow_runner.hpp"
#include "src/scene/shallow_scene.hpp"

namespace wallforce {

BedProfile analytic_bed_profile(const ApproachFlow& flow, const WallForcePrediction& p, double mu_zm) {
  const double L = p.closure.L, H = flow.wall_height;
  const double top = H + p.closure.delta_h * flow.h1 / std::cos(p.closure.alpha);
  BedProfile out;
  out.x = {-L, 0.0};
  out.surface = {flow.h1, top};
  out.dead_zone = {0.0, H};
  out.friction_x = {-L, 0.0};
  out.friction = {mu_zm, mu_zm};
  return out;
}

namespace {

/// Depth h and discharge q on the scene's grid over its effective bed (the dead-zone triangle): the surface,
/// and mu(I) of the local flow upstream of the dead zone, mu_zm under it.
BedProfile profile_on_grid(const ShallowCase& c, const std::vector<double>& h, const std::vector<double>& q) {
  const shallow::SceneConfig& s = c.scene;
  const shallow::ObstacleConfig& o = c.obstacle();
  const std::vector<double> bed = shallow::bed_dead_zone(s.grid, o.x_wall, o.height, s.model.theta - o.theta_min);
  const double g_cos = s.model.g_cos();
  BedProfile out;
  for (std::size_t i = 0; i < s.grid.n && i < h.size() && i < q.size(); ++i) {
    const double x = s.grid.x_center(i) - o.x_wall;
    out.x.push_back(x);
    out.dead_zone.push_back(bed[i]);
    out.surface.push_back(bed[i] + h[i]);
    out.friction_x.push_back(x);
    if (bed[i] > 0.0 || !(h[i] > s.model.h_dry)) {
      out.friction.push_back(s.wall.mu_zm);
    } else {
      const double I = inertial_number(std::abs(q[i] / h[i]), h[i], s.friction.grain_diameter, g_cos,
                                       s.friction.inertial);
      out.friction.push_back(shallow::friction_mu(I, s.friction));
    }
  }
  return out;
}

}  // namespace

BedProfile steady_bed_profile(const ShallowCase& c, const SteadyWallRun& run) {
  const auto& p = run.prediction;
  return profile_on_grid(c, p.h, std::vector<double>(p.h.size(), p.q));
}

BedProfile shallow_bed_profile(const ShallowCase& c, const ShallowWallRun& run) {
  const auto& snapshots = run.result.run.snapshots;
  if (snapshots.empty()) return {};
  return profile_on_grid(c, snapshots.back().h, snapshots.back().q);
}

double surface_rms_difference(const BedProfile& model, const BedProfile& dem, double x_from) {
  if (model.x.empty() || model.surface.size() != model.x.size()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < dem.x.size() && i < dem.surface.size(); ++i)
    if (dem.x[i] >= x_from && dem.x[i] < 0.0) {
      const double e = dem::profile_at(model.x, model.surface, dem.x[i]) - dem.surface[i];
      sum += e * e;
      ++count;
    }
  return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : std::numeric_limits<double>::quiet_NaN();
}

std::optional<BedProfile> read_dem_bed_profile(const std::filesystem::path& wall_h5, std::string& why) {
  if (!std::filesystem::is_regular_file(wall_h5)) {
    why = "no run file " + wall_h5.string();
    return std::nullopt;
  }
  try {
    const Hdf5Reader r(wall_h5);
    for (const char* name : {"/fields/x", "/fields/surface_height", "/fields/dead_height", "/basal/x", "/basal/friction"})
      if (!r.exists(name)) {
        why = wall_h5.string() + " has no " + name;
        return std::nullopt;
      }
    BedProfile out;
    out.x = r.read_dataset("/fields/x");
    out.surface = r.read_dataset("/fields/surface_height");
    out.dead_zone = r.read_dataset("/fields/dead_height");
    out.friction_x = r.read_dataset("/basal/x");
    out.friction = r.read_dataset("/basal/friction");
    const auto finite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
    };
    if (out.x.empty() || out.surface.size() != out.x.size() || out.dead_zone.size() != out.x.size() ||
        out.friction.size() != out.friction_x.size() || !finite(out.x) || !finite(out.surface) ||
        !finite(out.dead_zone) || !finite(out.friction_x)) {
      why = wall_h5.string() + ": /fields or /basal columns of unequal lengths or not finite";
      return std::nullopt;
    }
    // bins with no load have no friction (NaN): leave them out
    std::vector<double> fx, f;
    for (std::size_t i = 0; i < out.friction.size(); ++i)
      if (std::isfinite(out.friction[i])) {
        fx.push_back(out.friction_x[i]);
        f.push_back(out.friction[i]);
      }
    out.friction_x = std::move(fx);
    out.friction = std::move(f);
    return out;
  } catch (const std::exception& e) {
    why = e.what();
    return std::nullopt;
  }
}

}  // namespace wallforce
