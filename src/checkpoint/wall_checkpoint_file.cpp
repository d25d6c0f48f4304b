#include "src/checkpoint/wall_checkpoint_file.hpp"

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
void visit(Archive& a, dem::WallGeometry& g) {
  a.field("/geometry/x0", g.x0);
  a.field("/geometry/x_inlet", g.x_inlet);
  a.field("/geometry/x_wall", g.x_wall);
  a.field("/geometry/x_outlet", g.x_outlet);
  a.field("/geometry/x_end", g.x_end);
  a.field("/geometry/x_gate", g.x_gate);
  a.field("/geometry/reservoir_target", g.reservoir_target);
  a.field("/geometry/cell_length", g.cell_length);
  a.field("/geometry/wall_height", g.wall_height);
  a.field("/geometry/z_base", g.z_base);
  a.field("/geometry/upstream_estimate", g.upstream_estimate);
  a.field("/geometry/thickness", g.thickness);
  a.field("/geometry/base_grains", g.base_grains);
  a.field("/geometry/ghost_grains", g.ghost_grains);
  a.field("/geometry/inflow_base_grains", g.inflow_base_grains);
}

template <typename Archive>
void visit(Archive& a, dem::IncomingFlow& f) {
  a.field("/progress/incoming/steady_reached", f.steady_reached);
  a.field("/progress/incoming/u1", f.u1);
  a.field("/progress/incoming/u1_se", f.u1_se);
  a.field("/progress/incoming/h1", f.h1);
  a.field("/progress/incoming/h1_se", f.h1_se);
  a.field("/progress/incoming/phi1", f.phi1);
  a.field("/progress/incoming/phi1_se", f.phi1_se);
  a.field("/progress/incoming/inertial_number", f.inertial_number);
  a.field("/progress/incoming/inertial_number_se", f.inertial_number_se);
  a.field("/progress/incoming/averaging_time", f.averaging_time);
}

template <typename Archive>
void visit(Archive& a, dem::WallFieldSums& f, const std::string& at) {
  a.field(at + "samples", f.samples);
  std::uint64_t nx = f.nx, nz = f.nz, bins = f.basal_bins;
  a.field(at + "nx", nx);
  a.field(at + "nz", nz);
  a.field(at + "basal_bins", bins);
  f.nx = nx, f.nz = nz, f.basal_bins = bins;
  a.field(at + "area", f.area);
  a.field(at + "mass", f.mass);
  a.field(at + "mom_x", f.mom_x);
  a.field(at + "mom_z", f.mom_z);
  a.field(at + "basal_fx", f.basal_fx);
  a.field(at + "basal_fz", f.basal_fz);
}

// What the runner indexes without checking in field sums from someone else.
std::string field_sums_defect(const dem::WallFieldSums& f) {
  if (f.nx > (1u << 24) || f.nz > (1u << 24) || f.nx * f.nz > (1u << 28)) return "the field grid is too large";
  for (const std::vector<double>* v : {&f.area, &f.mass, &f.mom_x, &f.mom_z})
    if (v->size() != f.nx * f.nz) return "field sums do not match the field grid";
  if (f.basal_fx.size() != f.basal_bins || f.basal_fz.size() != f.basal_bins) return "basal sums do not match their bins";
  return {};
}

template <typename Archive>
void visit(Archive& a, dem::WallProgress& p) {
  // The generator state is 64 bits; the archive stores doubles (exact below 2^53), hence two halves.
  std::uint64_t rng_hi = p.rng_state >> 32, rng_lo = p.rng_state & 0xffffffffULL;
  a.choice("/progress/phase", p.phase, 4);
  visit(a, p.incoming);
  a.field("/progress/crossed", p.crossed);
  a.field("/progress/initial_grains", p.initial_grains);
  a.field("/progress/grains_in", p.grains_in);
  a.field("/progress/grains_out", p.grains_out);
  a.added_field("/progress/grains_absorbed", p.grains_absorbed);
  a.field("/progress/impulse_at_last_record", p.impulse_at_last_record);
  a.field("/progress/window_force", p.window_force);
  a.field("/progress/window_held", p.window_held);
  a.field("/progress/window_force_sum", p.window_force_sum);
  a.field("/progress/window_held_sum", p.window_held_sum);
  a.field("/progress/window_records", p.window_records);
  a.field("/progress/window_samples", p.window_samples);
  a.field("/progress/steady_reached", p.steady_reached);
  a.field("/progress/steady_time", p.steady_time);
  a.field("/progress/wall_start_time", p.wall_start_time);
  a.field("/progress/rng_state_hi", rng_hi);
  a.field("/progress/rng_state_lo", rng_lo);
  p.rng_state = (rng_hi << 32) | rng_lo;
  // Reservoir feed: the S1 measures of the control phase.
  dem::ChuteProgress& sec = p.section;
  a.choice("/progress/section/phase", sec.phase, 3);
  a.field("/progress/section/steady_reached", sec.steady_reached);
  a.field("/progress/section/steady_time", sec.steady_time);
  a.field("/progress/section/averaging_first_sample", sec.averaging_first_sample);
  visit(a, sec.series, "/progress/section/series");
  a.field("/progress/averaging_first_record", p.averaging_first_record);
  a.field("/progress/series/time", p.series.time);
  a.field("/progress/series/normal", p.series.normal);
  a.field("/progress/series/tangential", p.series.tangential);
  a.field("/progress/series/max_ratio", p.series.max_ratio);
  a.field("/progress/series/contacts", p.series.contacts);
  a.field("/progress/samples/time", p.samples.time);
  a.field("/progress/samples/held", p.samples.held);
  a.field("/progress/samples/kinetic_energy", p.samples.kinetic_energy);
  visit(a, p.fields, "/progress/fields/");
  visit(a, p.wall_free_fields, "/progress/wall_free_fields/");
  a.field("/progress/grid_block_time", p.grid_block_time);
  std::uint64_t grid_blocks = p.grid_blocks.size();
  a.field("/progress/grid_block_count", grid_blocks);
  if (grid_blocks > 4096) throw InputError("checkpoint: /progress/grid_block_count exceeds 4096");
  p.grid_blocks.resize(grid_blocks);
  for (std::size_t k = 0; k < grid_blocks; ++k) {
    dem::GridFieldSums& b = p.grid_blocks[k];
    const std::string at = "/progress/grid_blocks/" + std::to_string(k) + "/";
    a.field(at + "samples", b.samples);
    a.field(at + "first_time", b.first_time);
    a.field(at + "last_time", b.last_time);
    a.field(at + "wall_fx", b.wall_fx);
    a.field(at + "bed_records", b.bed_records);
    const std::pair<const char*, std::vector<double>*> arrays[] = {
        {"area", &b.area},     {"mass", &b.mass},       {"mom_x", &b.mom_x},     {"mom_z", &b.mom_z},
        {"mvv_xx", &b.mvv_xx}, {"mvv_zz", &b.mvv_zz},   {"mvv_xz", &b.mvv_xz},   {"fr_xx", &b.fr_xx},
        {"fr_zz", &b.fr_zz},   {"fr_xz", &b.fr_xz},     {"line_fx", &b.line_fx}, {"line_fz", &b.line_fz},
        {"base_fx", &b.base_fx}, {"base_fz", &b.base_fz}, {"column_px_first", &b.column_px_first},
        {"column_px_last", &b.column_px_last}, {"bed_fx", &b.bed_fx}, {"bed_fz", &b.bed_fz}};
    for (const auto& [name, v] : arrays) a.field(at + name, *v);
  }
}

template <typename Archive>
void visit(Archive& a, dem::WallCheckpoint& c) {
  visit(a, c.geometry);
  visit(a, c.inflow, "/inflow");
  visit(a, c.channel, "/channel");
  std::uint64_t segments = c.channel.segments.size();
  a.field("/channel/segment_count", segments);
  c.channel.segments.resize(segments);
  for (std::size_t k = 0; k < segments; ++k) visit(a, c.channel.segments[k], "/channel/segments/" + std::to_string(k));
  visit(a, c.progress);
}

// What the runner indexes without checking, for a file from someone else.
std::string progress_defect(const dem::WallCheckpoint& c) {
  const dem::WallGeometry& g = c.geometry;
  const dem::WallProgress& p = c.progress;
  if (g.base_grains + g.ghost_grains > c.channel.grains.size()) return "grain counts exceed the channel's grains";
  if (g.ghost_grains > 0 && (g.inflow_base_grains + g.ghost_grains > c.inflow.grains.size() ||
                             p.crossed.size() != g.ghost_grains))
    return "the ghost grains do not match the feed cell";
  if (std::string d = checkpoint_archive::series_defect({&p.series.time, &p.series.normal, &p.series.tangential,
                                                         &p.series.max_ratio, &p.series.contacts});
      !d.empty())
    return d;
  if (std::string d = checkpoint_archive::series_defect({&p.samples.time, &p.samples.held, &p.samples.kinetic_energy});
      !d.empty())
    return d;
  const dem::ChuteTimeSeries& s = p.section.series;
  if (std::string d = checkpoint_archive::chute_series_defect(s); !d.empty()) return d;
  if (p.averaging_first_record > p.series.time.size() || p.section.averaging_first_sample > s.time.size())
    return "averaging starts after the last record";
  const dem::WallFieldSums& f = p.fields;
  if (std::string d = field_sums_defect(f); !d.empty()) return d;
  if (std::string d = field_sums_defect(p.wall_free_fields); !d.empty()) return "wall-free " + d;
  if (p.wall_free_fields.nx != 0 && f.nx != 0 && p.wall_free_fields.nx != f.nx)
    return "the wall-free field grid does not match the field grid";
  const std::size_t cells = f.nx * f.nz, lines = (f.nx + 1) * f.nz;
  for (const dem::GridFieldSums& b : p.grid_blocks) {
    for (const std::vector<double>* v : {&b.area, &b.mass, &b.mom_x, &b.mom_z, &b.mvv_xx, &b.mvv_zz, &b.mvv_xz, &b.fr_xx,
                                         &b.fr_zz, &b.fr_xz})
      if (v->size() != cells) return "stress-field sums do not match the field grid";
    if (b.line_fx.size() != lines || b.line_fz.size() != lines) return "line-force sums do not match the field grid";
    for (const std::vector<double>* v : {&b.base_fx, &b.base_fz, &b.column_px_first, &b.column_px_last, &b.bed_fx, &b.bed_fz})
      if (v->size() != f.nx) return "column sums do not match the field grid";
  }
  if (!p.grid_blocks.empty() && !(p.grid_block_time > 0.0)) return "the stress-field block time is not positive";
  return {};
}

}  // namespace

void write_wall_checkpoint(const std::filesystem::path& path, const dem::WallCheckpoint& checkpoint,
                           const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  file.set_attribute("/", "schema", "wallforce.dem_wall_checkpoint");
  file.set_attribute("/", "schema_version", 5.0);
  CheckpointWriter writer{file, {}};
  dem::WallCheckpoint copy = checkpoint;  // the visitor takes references for both directions
  visit(writer, copy);
  writer.seal(provenance.scene_toml);
  file.commit();
}

dem::WallCheckpoint read_wall_checkpoint(const std::filesystem::path& path, std::string& scene_toml) {
  const Hdf5Reader file(path);
  if (file.read_string_attribute("/", "schema").value_or("") != "wallforce.dem_wall_checkpoint")
    throw InputError("file '" + path.string() + "' is not a wallforce DEM wall checkpoint");
  scene_toml = file.read_string_attribute("/", "scene_toml").value_or("");
  CheckpointReader reader{file, {}};
  dem::WallCheckpoint c;
  visit(reader, c);
  reader.verify(scene_toml);
  checkpoint_archive::refuse_defect(path, "its feed-cell state", dem::dem_state_defect(c.inflow));
  checkpoint_archive::refuse_defect(path, "its channel state", dem::dem_state_defect(c.channel));
  checkpoint_archive::refuse_defect(path, "its progress", progress_defect(c));
  return c;
}

}  // namespace wallforce
