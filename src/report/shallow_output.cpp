#include "src/report/shallow_output.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "control_volume/momentum_balance.hpp"
#include "core/atomic_file.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce {
namespace {

const char* obstacle_name(shallow::ObstacleKind k) {
  switch (k) {
    case shallow::ObstacleKind::dead_zone_closure: return "dead_zone_closure";
    case shallow::ObstacleKind::overflowable_step: return "overflowable_step";
    case shallow::ObstacleKind::reflective_wall: return "reflective_wall";
  }
  return "";
}

// Names and units of the per-snapshot control-volume balance, written and summarised alike.
struct ForceField {
  const char* name;
  const char* unit;
  double shallow::WallForce::*member;
};
const ForceField kForceFields[] = {
    {"Fn", "N/m", &shallow::WallForce::total},
    {"F_dyn", "N/m", &shallow::WallForce::dynamic},
    {"F_pressure", "N/m", &shallow::WallForce::pressure},
    {"F_weight_friction", "N/m", &shallow::WallForce::weight_friction},
    {"h1", "m", &shallow::WallForce::h1},
    {"u1", "m/s", &shallow::WallForce::u1},
    {"I1", "1", &shallow::WallForce::I1},
    {"rho1", "kg/m^3", &shallow::WallForce::rho1},
    {"h2", "m", &shallow::WallForce::h2},
    {"u2", "m/s", &shallow::WallForce::u2},
    {"V0", "m^2", &shallow::WallForce::V0},
};

std::string xdmf_index(const ShallowWallRun& run, const std::string& h5_name) {
  const std::size_t n = run.result.x.size(), m = run.result.run.snapshots.size();
  std::string s = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
                  "<Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < m; ++k) {
    s += fmt::format("<Grid Name=\"t{}\" GridType=\"Uniform\">\n<Time Value=\"{:.10g}\"/>\n", k,
                     run.result.run.snapshots[k].t);
    s += fmt::format("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\"/>\n", n);
    s += fmt::format("<Geometry GeometryType=\"X_Y_Z\">\n"
                     "<DataItem Dimensions=\"{0}\" Format=\"HDF\">{1}:/grid/x</DataItem>\n"
                     "<DataItem Dimensions=\"{0}\" Format=\"HDF\">{1}:/grid/bed</DataItem>\n"
                     "<DataItem Dimensions=\"{0}\" Format=\"HDF\">{1}:/grid/zero</DataItem>\n</Geometry>\n",
                     n, h5_name);
    for (const char* field : {"h", "q"})
      s += fmt::format("<Attribute Name=\"{0}\" Center=\"Node\">\n<DataItem ItemType=\"HyperSlab\" Dimensions=\"1 {1}\">\n"
                       "<DataItem Dimensions=\"3 2\" Format=\"XML\">{2} 0 1 1 1 {1}</DataItem>\n"
                       "<DataItem Dimensions=\"{3} {1}\" Format=\"HDF\">{4}:/fields/{0}</DataItem>\n"
                       "</DataItem>\n</Attribute>\n",
                       field, n, k, m, h5_name);
    s += "</Grid>\n";
  }
  return s + "</Grid>\n</Domain>\n</Xdmf>\n";
}

}  // namespace

ShallowFiles write_shallow_outputs(const ShallowCase& c, const ShallowWallRun& run, const std::filesystem::path& folder,
                                   const Provenance& provenance) {
  ShallowFiles files{folder / "shallow.h5", folder / "shallow.xdmf"};
  OutputSet set;  // the fields and their XDMF index appear together
  Hdf5Writer h5(files.hdf5, &set);
  write_provenance(h5, provenance);
  h5.set_attribute("/", "schema", "wallforce.shallow");
  h5.set_attribute("/", "schema_version", 1.0);
  const shallow::SceneResult& r = run.result;
  h5.set_attribute("/", "obstacle", obstacle_name(c.obstacle().kind));
  h5.write_dataset("/grid/x", r.x, "m", "cell centres along the slope");
  h5.write_dataset("/grid/bed", r.bed, "m", "effective bed (dead zone or step)");
  h5.write_dataset("/grid/zero", std::vector<double>(r.x.size(), 0.0), "m", "third coordinate for XDMF");
  const std::size_t m = r.run.snapshots.size(), n = r.x.size();
  std::vector<double> h, q, t;
  for (const shallow::Snapshot& s : r.run.snapshots) {
    h.insert(h.end(), s.h.begin(), s.h.end());
    q.insert(q.end(), s.q.begin(), s.q.end());
    t.push_back(s.t);
  }
  h5.write_dataset("/fields/t", t, "s", "snapshot times");
  h5.write_matrix("/fields/h", m, n, h, "m", "flow depth normal to the bed, [snapshot][cell]");
  h5.write_matrix("/fields/q", m, n, q, "m^2/s", "discharge h u, [snapshot][cell]");
  h5.write_dataset("/wall_force/t", t, "s", "snapshot times");
  for (const ForceField& f : kForceFields) {
    std::vector<double> series;
    for (const shallow::WallForce& w : r.wall_force_history) series.push_back(w.*f.member);
    h5.write_dataset(std::string("/wall_force/") + f.name, series, f.unit, "control-volume balance per snapshot");
    h5.set_attribute("/mean", f.name, run.mean.*f.member);
  }
  if (c.obstacle().kind == shallow::ObstacleKind::reflective_wall) {
    std::vector<double> face;
    for (const shallow::WallForce& w : r.wall_force_history) face.push_back(w.face);
    h5.write_dataset("/wall_force/F_face", face, "N/m", "pressure force on the wall face per snapshot (reflective wall)");
  }
  h5.set_attribute("/mean", "window_start_s", c.scene.average_from);
  h5.set_attribute("/mean", "Fn_relative_spread", run.force_relative_spread);
  h5.set_attribute("/run", "steps", static_cast<long long>(r.run.steps));
  h5.set_attribute("/run", "max_cfl", r.run.max_cfl);
  h5.set_attribute("/run", "mass_error_max", r.run.mass_error_max);
  h5.set_attribute("/run", "cell_stage_updates_per_second", r.run.cell_stage_updates_per_second);
  h5.commit();
  write_text_file_atomically(files.xdmf, xdmf_index(run, files.hdf5.filename().string()), &set);
  set.publish();
  return files;
}

std::string shallow_summary_json(const ShallowCase& c, const ShallowWallRun& run) {
  nlohmann::ordered_json j;
  j["model"] = "shallow";
  j["obstacle"] = obstacle_name(c.obstacle().kind);
  for (const ForceField& f : kForceFields) j[f.name] = run.mean.*f.member;
  if (c.obstacle().kind == shallow::ObstacleKind::reflective_wall) j["F_face"] = run.result.mean_face_force;
  const double F0_hydro = hydrostatic_force(c.inflow.rho1, c.wall.g, c.inflow.h1, c.wall.theta);
  j["F0_hydro"] = F0_hydro;
  j["Fn_over_F0hydro"] = run.mean.total / F0_hydro;
  j["Fn_relative_spread"] = run.force_relative_spread;
  // Time history (transient scenes, e.g. shallow.release = 'finite_avalanche'): the largest balance force
  // over the snapshots and, for the reflective wall, the largest face force over the steps.
  double peak = 0.0, t_peak = 0.0;
  for (std::size_t k = 0; k < run.result.wall_force_history.size(); ++k)
    if (run.result.wall_force_history[k].total > peak) {
      peak = run.result.wall_force_history[k].total;
      t_peak = run.result.run.snapshots[k].t;
    }
  j["Fn_peak"] = peak;
  j["Fn_peak_time"] = t_peak;
  if (c.obstacle().kind == shallow::ObstacleKind::reflective_wall) {
    double face_peak = 0.0, face_t = 0.0;
    const auto& series = run.result.run.wall_force_right;
    for (std::size_t k = 0; k < series.size(); ++k)
      if (series[k] > face_peak) { face_peak = series[k]; face_t = run.result.run.wall_time[k]; }
    j["F_face_peak"] = face_peak * run.mean.rho1;
    j["F_face_peak_time"] = face_t;
  }
  j["theta_deg"] = c.wall.theta * 180.0 / M_PI;
  j["inflow_h1"] = c.inflow.h1;
  j["inflow_u1"] = c.inflow.u1;
  j["H"] = c.obstacle().height;
  j["L"] = c.influence_length;
  j["cells"] = c.scene.grid.n;
  j["t_end"] = c.scene.t_end;
  j["steps"] = run.result.run.steps;
  j["mass_error"] = run.result.run.mass_error_max;
  j["max_cfl"] = run.result.run.max_cfl;
  j["wall_seconds"] = run.wall_seconds;
  j["cell_updates_per_second"] = run.result.run.cell_stage_updates_per_second;
  return j.dump(2);
}

std::string shallow_summary_table(const ShallowCase& c, const ShallowWallRun& run) {
  const shallow::RunResult& r = run.result.run;
  std::string s = fmt::format("shallow solver, obstacle {}, {} cells, t_end = {:.4g} s, {} steps\n",
                              obstacle_name(c.obstacle().kind), c.scene.grid.n, c.scene.t_end, r.steps);
  s += fmt::format("  mean over t >= {:.4g} s (relative spread of Fn {:.2g}):\n", c.scene.average_from,
                   run.force_relative_spread);
  for (const ForceField& f : kForceFields)
    s += fmt::format("  {:<18} {:>14.6g} {}\n", f.name, run.mean.*f.member, f.unit);
  if (c.obstacle().kind == shallow::ObstacleKind::reflective_wall)
    s += fmt::format("  {:<18} {:>14.6g} N/m\n", "F_face", run.result.mean_face_force);
  s += fmt::format("  mass error {:.3g}, largest CFL {:.3f}, {:.3g} cell-stage updates/s, {:.3f} s wall\n",
                   r.mass_error_max, r.max_cfl, r.cell_stage_updates_per_second, run.wall_seconds);
  return s;
}

}  // namespace wallforce
