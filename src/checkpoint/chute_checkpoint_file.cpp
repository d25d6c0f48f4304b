#include "src/checkpoint/chute_checkpoint_file.hpp"

#include <cmath>

#include "core/error.hpp"
#include "dem/dem_state_check.hpp"
#include "core/hdf5_file.hpp"
#include "src/checkpoint/dem_state_archive.hpp"

namespace wallforce {
namespace {

using checkpoint_archive::CheckpointReader;
using checkpoint_archive::CheckpointWriter;
using checkpoint_archive::visit;

template <typename Archive>
void visit(Archive& a, dem::ProfileSums& p) {
  a.field("/progress/profile_sums/samples", p.samples);
  a.field("/progress/profile_sums/area", p.area);
  a.field("/progress/profile_sums/mass", p.mass);
  a.field("/progress/profile_sums/mom_x", p.mom_x);
  a.field("/progress/profile_sums/mom_z", p.mom_z);
  a.field("/progress/profile_sums/mvv_xx", p.mvv_xx);
  a.field("/progress/profile_sums/mvv_zz", p.mvv_zz);
  a.field("/progress/profile_sums/mvv_xz", p.mvv_xz);
  a.field("/progress/profile_sums/fr_xx", p.fr_xx);
  a.field("/progress/profile_sums/fr_zz", p.fr_zz);
  a.field("/progress/profile_sums/fr_xz", p.fr_xz);
}

template <typename Archive>
void visit(Archive& a, dem::ChuteProgress& p) {
  a.choice("/progress/phase", p.phase, 3);
  a.field("/progress/window_means", p.window_means);
  a.field("/progress/window_sum", p.window_sum);
  a.field("/progress/window_samples", p.window_samples);
  a.field("/progress/steady_reached", p.steady_reached);
  a.field("/progress/arrested", p.arrested);
  a.field("/progress/steady_time", p.steady_time);
  a.field("/progress/bulk_band_depth", p.bulk_band_depth);
  a.field("/progress/averaging_first_sample", p.averaging_first_sample);
  a.field("/progress/impulse_at_last_sample", p.impulse_at_last_sample);
  visit(a, p.series, "/progress/series");
  visit(a, p.profile_sums);
}

template <typename Archive>
void visit(Archive& a, dem::ChuteCheckpoint& c, std::uint64_t& wall_count) {
  visit(a, c.dem.grains, "/state");
  visit(a, c.dem.neighbors, "/state");
  a.field("/state/step", c.dem.step);
  a.field("/state/forces_current", c.dem.forces_current);
  a.field("/state/fixed_impulse", c.dem.fixed_impulse);
  a.field("/state/wall_count", wall_count);
  c.dem.walls.resize(wall_count);
  for (std::size_t k = 0; k < c.dem.walls.size(); ++k) visit(a, c.dem.walls[k], "/state/walls/" + std::to_string(k));
  visit(a, c.progress);
  a.field("/grid/z_min", c.grid.z_min);
  a.field("/grid/bin_width", c.grid.bin_width);
  a.field("/grid/bins", c.grid.bins);
  a.field("/grid/length_x", c.grid.length_x);
  a.field("/grid/thickness", c.grid.thickness);
  a.field("/counts/flowing_grains", c.flowing_grains);
  a.field("/counts/base_grains", c.base_grains);
}

// What the runner indexes without checking, for a file from someone else.
std::string progress_defect(const dem::ChuteCheckpoint& c) {
  const dem::ChuteTimeSeries& s = c.progress.series;
  if (std::string d = checkpoint_archive::chute_series_defect(s); !d.empty()) return d;
  if (c.progress.averaging_first_sample > s.time.size()) return "averaging starts after the last sample";
  const dem::ProfileSums& p = c.progress.profile_sums;
  for (const std::vector<double>* v : {&p.area, &p.mass, &p.mom_x, &p.mom_z, &p.mvv_xx, &p.mvv_zz, &p.mvv_xz,
                                       &p.fr_xx, &p.fr_zz, &p.fr_xz})
    if (v->size() != p.area.size() || (!v->empty() && v->size() != c.grid.bins)) return "profile sums do not match the grid";
  if (!(c.grid.bin_width > 0.0 && c.grid.length_x > 0.0 && c.grid.thickness > 0.0 && std::isfinite(c.grid.z_min)))
    return "the profile grid is not a grid";
  if (c.flowing_grains + c.base_grains != c.dem.grains.size()) return "grain counts do not add up";
  return {};
}

}  // namespace

void write_chute_checkpoint(const std::filesystem::path& path, const dem::ChuteCheckpoint& checkpoint,
                            const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  file.set_attribute("/", "schema", "wallforce.dem_checkpoint");
  file.set_attribute("/", "schema_version", 2.0);
  CheckpointWriter writer{file, {}};
  dem::ChuteCheckpoint copy = checkpoint;  // the visitor takes references for both directions
  std::uint64_t walls = copy.dem.walls.size();
  visit(writer, copy, walls);
  writer.seal(provenance.scene_toml);
  file.commit();
}

dem::ChuteCheckpoint read_chute_checkpoint(const std::filesystem::path& path, std::string& scene_toml) {
  const Hdf5Reader file(path);
  if (file.read_string_attribute("/", "schema").value_or("") != "wallforce.dem_checkpoint")
    throw InputError("file '" + path.string() + "' is not a wallforce DEM checkpoint");
  scene_toml = file.read_string_attribute("/", "scene_toml").value_or("");
  CheckpointReader reader{file, {}};
  dem::ChuteCheckpoint c;
  std::uint64_t walls = 0;
  visit(reader, c, walls);
  reader.verify(scene_toml);
  checkpoint_archive::refuse_defect(path, "its state", dem::dem_state_defect(c.dem));
  checkpoint_archive::refuse_defect(path, "its progress", progress_defect(c));
  return c;
}

}  // namespace wallforce
