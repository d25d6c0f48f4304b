#include "src/compare/dem_wall_data.hpp"

#include <algorithm>
#include <cmath>

#include "calib/wall_sweep_file.hpp"
#include "core/error.hpp"

namespace wallforce {

std::optional<DemWallRecord> DemWallData::at(double theta_deg, double tolerance_deg) const {
  for (const DemWallRecord& r : records)
    if (std::abs(r.theta_deg - theta_deg) <= tolerance_deg) return r;
  return std::nullopt;
}

DemWallData read_dem_wall_data(const std::filesystem::path& path) {
  DemWallData data;
  data.file = std::filesystem::is_directory(path) ? path / "wall_sweep.h5" : path;
  if (!std::filesystem::exists(data.file))
    throw InputError("DEM wall data set '" + data.file.string() +
                     "' does not exist (made by `wallforce dem wall-sweep`, see docs/dem_wall.md)");
  // The one reader of the file kind (schema, shapes, ranges); here its columns become per-slope records
  // in the units of a run's own summary (degrees, 95 % half-widths).
  // The summary's fields that came after the reader's own columns (the measured budget and geometry, issue
  // 15) are read by name, as WallSummary lists them.
  std::vector<std::string> later;
  for (const WallSummaryField& f : wall_summary_fields())
    if (!f.required) later.push_back(f.name);
  const calib::WallSweep s = calib::read_wall_sweep_file(data.file, later);
  constexpr double kDeg = M_PI / 180.0;
  const auto ci = [](double se) { return calib::ci95_from_standard_error(se); };
  for (std::size_t i = 0; i < s.size(); ++i) {
    DemWallRecord r;
    r.theta_deg = s.theta[i] / kDeg;
    r.H = s.H[i];
    r.h1 = s.h1[i];
    r.u1 = s.u1[i];
    r.phi1 = s.phi1[i];
    r.rho1 = s.rho1[i];
    r.I = s.I[i];
    r.Fr = s.Fr[i];
    r.Fn = s.Fn[i];
    r.Fn_ci = ci(s.Fn_se[i]);
    r.Ft = s.Ft[i];
    r.Ft_ci = ci(s.Ft_se[i]);
    r.L = s.L[i];
    r.alpha_zm_deg = s.alpha_zm[i] / kDeg;
    r.alpha_sl_deg = s.alpha_sl[i] / kDeg;
    r.alpha_deg = s.alpha[i] / kDeg;
    r.h2 = s.h2[i];
    r.mu_zm = s.mu_zm[i];
    r.steady_reached = s.steady_reached[i];
    r.averaging_time_s = s.averaging_time_s[i];
    r.grains = s.grains[i];
    r.wall_seconds = s.wall_seconds[i];
    for (const WallSummaryField& f : wall_summary_fields())
      if (!f.required) {
        const double v = s.more.at(f.name)[i];
        if (std::isfinite(v)) r.*f.member = v;  // else the default, as read_wall_summary leaves a field the file lacks
      }
    data.records.push_back(r);
  }
  std::sort(data.records.begin(), data.records.end(),
            [](const DemWallRecord& a, const DemWallRecord& b) { return a.theta_deg < b.theta_deg; });
  return data;
}

}  // namespace wallforce
