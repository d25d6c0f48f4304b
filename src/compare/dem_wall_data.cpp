#include "src/compare/dem_wall_data.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"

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
  const Hdf5Reader file(data.file);
  const auto schema = file.read_string_attribute("/", "schema");
  if (!schema || *schema != "wallforce.dem_wall_sweep")
    throw InputError("file '" + data.file.string() + "' is not a DEM wall sweep (root attribute schema = '" +
                     schema.value_or("") + "', expected 'wallforce.dem_wall_sweep')");
  const std::vector<double> theta = file.read_dataset("/sweep/theta_deg");
  const auto column = [&](const char* name) {
    std::vector<double> v = file.read_dataset(std::string("/sweep/") + name);
    if (v.size() != theta.size())
      throw InputError("DEM wall data set '" + data.file.string() + "': /sweep/" + name + " has " +
                       std::to_string(v.size()) + " values for " + std::to_string(theta.size()) + " slopes");
    return v;
  };
  data.records.resize(theta.size());
  for (std::size_t i = 0; i < theta.size(); ++i) data.records[i].theta_deg = theta[i];
  for (const WallSummaryField& f : wall_summary_fields()) {
    if (std::string(f.name) == "theta_deg") continue;
    const std::vector<double> v = column(f.name);
    for (std::size_t i = 0; i < v.size(); ++i) data.records[i].*f.member = v[i];
  }
  const std::vector<double> steady = column("steady_reached");
  for (std::size_t i = 0; i < steady.size(); ++i) data.records[i].steady_reached = steady[i] != 0.0;
  std::sort(data.records.begin(), data.records.end(),
            [](const DemWallRecord& a, const DemWallRecord& b) { return a.theta_deg < b.theta_deg; });
  return data;
}

}  // namespace wallforce
