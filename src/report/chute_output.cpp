#include "src/report/chute_output.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hdf5_file.hpp"
#include "src/report/particle_snapshot.hpp"

namespace wallforce {
namespace {

struct ResultField {
  const char* name;
  const char* unit;
  MeanWithError dem::ChuteResult::*member;
};
const ResultField kResultFields[] = {
    {"flow_depth", "m", &dem::ChuteResult::flow_depth},
    {"mean_velocity", "m/s", &dem::ChuteResult::mean_velocity},
    {"inertial_number", "1", &dem::ChuteResult::inertial_number},
    {"phi_3d_bulk", "1", &dem::ChuteResult::phi_3d_bulk},
    {"basal_friction", "1", &dem::ChuteResult::basal_friction},
    {"bulk_stress_ratio", "1", &dem::ChuteResult::bulk_stress_ratio},
    {"basal_shear", "Pa", &dem::ChuteResult::basal_shear},
    {"basal_normal", "Pa", &dem::ChuteResult::basal_normal},
    {"kinetic_energy", "J", &dem::ChuteResult::kinetic_energy},
    {"contact_count", "1", &dem::ChuteResult::contact_count},
};

struct SeriesField {
  const char* name;
  const char* unit;
  std::vector<double> dem::ChuteTimeSeries::*member;
};
const SeriesField kSeriesFields[] = {
    {"time", "s", &dem::ChuteTimeSeries::time},
    {"kinetic_energy", "J", &dem::ChuteTimeSeries::kinetic_energy},
    {"mean_velocity", "m/s", &dem::ChuteTimeSeries::mean_velocity},
    {"flow_depth", "m", &dem::ChuteTimeSeries::flow_depth},
    {"phi_3d_bulk", "1", &dem::ChuteTimeSeries::phi_3d_bulk},
    {"basal_shear", "Pa", &dem::ChuteTimeSeries::basal_shear},
    {"basal_normal", "Pa", &dem::ChuteTimeSeries::basal_normal},
    {"contact_count", "1", &dem::ChuteTimeSeries::contact_count},
    {"bulk_shear", "Pa", &dem::ChuteTimeSeries::bulk_shear},
    {"bulk_normal", "Pa", &dem::ChuteTimeSeries::bulk_normal},
};

struct ProfileField {
  const char* name;
  const char* unit;
  std::vector<double> dem::DepthProfiles::*member;
};
const ProfileField kProfileFields[] = {
    {"z", "m", &dem::DepthProfiles::z},
    {"phi_2d", "1", &dem::DepthProfiles::phi_2d},
    {"phi_3d", "1", &dem::DepthProfiles::phi_3d},
    {"velocity_x", "m/s", &dem::DepthProfiles::velocity_x},
    {"temperature", "m^2/s^2", &dem::DepthProfiles::temperature},
    {"sigma_xx_contact", "Pa", &dem::DepthProfiles::sigma_xx_contact},
    {"sigma_xx_kinetic", "Pa", &dem::DepthProfiles::sigma_xx_kinetic},
    {"sigma_zz_contact", "Pa", &dem::DepthProfiles::sigma_zz_contact},
    {"sigma_zz_kinetic", "Pa", &dem::DepthProfiles::sigma_zz_kinetic},
    {"tau_xz_contact", "Pa", &dem::DepthProfiles::tau_xz_contact},
    {"tau_xz_kinetic", "Pa", &dem::DepthProfiles::tau_xz_kinetic},
};

}  // namespace

ChuteFiles write_chute_outputs(const dem::ChuteConfig& config, const dem::ChuteResult& r, const dem::Grains& grains,
                               double time, double wall_seconds, const std::filesystem::path& folder,
                               const Provenance& provenance) {
  ChuteFiles files{folder / "chute.h5", folder / "particles.h5", folder / "particles.xdmf"};
  {
    Hdf5Writer h5(files.results);
    write_provenance(h5, provenance);
    h5.set_attribute("/", "schema", "wallforce.dem_chute");
    h5.set_attribute("/", "schema_version", 1.0);
    h5.set_attribute("/result", "theta_deg", config.slope_deg);
    h5.set_attribute("/result", "finished", static_cast<long long>(r.finished));
    h5.set_attribute("/result", "steady_reached", static_cast<long long>(r.steady_reached));
    h5.set_attribute("/result", "arrested", static_cast<long long>(r.arrested));
    h5.set_attribute("/result", "steady_time_s", r.steady_time);
    h5.set_attribute("/result", "averaging_time_s", r.averaging_time);
    h5.set_attribute("/result", "flowing_grains", static_cast<long long>(r.flowing_grains));
    h5.set_attribute("/result", "base_grains", static_cast<long long>(r.base_grains));
    h5.set_attribute("/result", "collision_time_s", r.collision_time);
    h5.set_attribute("/result", "collision_time_over_dt", r.collision_time_over_dt);
    h5.set_attribute("/result", "time_step_limit_s", r.time_step_limit);
    h5.set_attribute("/result", "wall_seconds", wall_seconds);
    for (const ResultField& f : kResultFields) {
      const MeanWithError& m = r.*f.member;
      h5.write_dataset(std::string("/result/") + f.name, std::vector<double>{m.mean, m.standard_error}, f.unit,
                       "block-averaged mean and its standard error");
    }
    for (const SeriesField& f : kSeriesFields)
      h5.write_dataset(std::string("/series/") + f.name, r.series.*f.member, f.unit, "one value per sample");
    for (const ProfileField& f : kProfileFields)
      h5.write_dataset(std::string("/profiles/") + f.name, r.profiles.*f.member, f.unit,
                       "coarse-grained over the averaging phase, per depth bin");
    h5.commit();
  }
  const ParticleFiles snapshot = write_particle_snapshot(grains, time, folder, "along the flow (periodic)", provenance);
  files.particles = snapshot.h5;
  files.xdmf = snapshot.xdmf;
  return files;
}

ChuteSummary read_chute_summary(const std::filesystem::path& path) {
  const Hdf5Reader h5(path);
  if (h5.read_string_attribute("/", "schema").value_or("") != "wallforce.dem_chute")
    throw InputError("file '" + path.string() + "' is not a wallforce DEM chute result");
  const auto attribute = [&](const char* name) {
    const std::optional<double> v = h5.read_double_attribute("/result", name);
    if (!v) throw InputError("chute result '" + path.string() + "' lacks /result attribute " + name);
    return *v;
  };
  const auto mean_and_error = [&](const char* name, double& mean, double& se) {
    const std::vector<double> v = h5.read_dataset(std::string("/result/") + name);
    if (v.size() != 2) throw InputError("chute result '" + path.string() + "': /result/" + name + " is not [mean, se]");
    mean = v[0];
    se = v[1];
  };
  ChuteSummary s;
  s.theta_deg = attribute("theta_deg");
  s.steady_reached = attribute("steady_reached") != 0.0;
  s.arrested = attribute("arrested") != 0.0;
  s.wall_seconds = h5.read_double_attribute("/result", "wall_seconds").value_or(0.0);
  mean_and_error("flow_depth", s.h, s.h_se);
  mean_and_error("mean_velocity", s.u, s.u_se);
  mean_and_error("inertial_number", s.I, s.I_se);
  mean_and_error("phi_3d_bulk", s.phi, s.phi_se);
  mean_and_error("basal_friction", s.basal_friction, s.basal_friction_se);
  mean_and_error("bulk_stress_ratio", s.stress_ratio, s.stress_ratio_se);
  return s;
}

std::string chute_summary_json(const dem::ChuteConfig& config, const dem::ChuteResult& r, std::uint64_t steps,
                               std::uint64_t timed_steps, double wall_seconds) {
  nlohmann::ordered_json j;
  j["model"] = "dem_chute";
  j["theta_deg"] = config.slope_deg;
  j["h_over_d"] = r.flow_depth.mean / config.material.diameter;
  j["u_mean"] = r.mean_velocity.mean;
  j["u_mean_se"] = r.mean_velocity.standard_error;
  j["I"] = r.inertial_number.mean;
  j["I_se"] = r.inertial_number.standard_error;
  // the basal slip: the mean velocity of the first flowing layer, whose centres lie one radius above the
  // bed surface (z = d/2 over the base row's centre line)
  j["u_slip"] = dem::profile_at(r.profiles.z, r.profiles.velocity_x, config.material.diameter);
  j["phi_2d"] = 1.5 * r.phi_3d_bulk.mean;  // phi_3D = (2/3) phi_2D (Sec. II B 1)
  j["phi_3d"] = r.phi_3d_bulk.mean;
  j["phi_3d_se"] = r.phi_3d_bulk.standard_error;
  j["tau_over_sigma"] = r.bulk_stress_ratio.mean;
  j["tau_over_sigma_se"] = r.bulk_stress_ratio.standard_error;
  j["basal_friction"] = r.basal_friction.mean;
  j["tan_theta"] = std::tan(config.slope_deg * M_PI / 180.0);
  j["steady_reached"] = r.steady_reached;
  j["arrested"] = r.arrested;
  j["flowing_grains"] = r.flowing_grains;
  j["collision_time"] = r.collision_time;
  j["collision_time_over_dt"] = r.collision_time_over_dt;
  j["steps"] = steps;
  j["wall_seconds"] = wall_seconds;
  j["particle_steps_per_second"] =
      wall_seconds > 0 ? static_cast<double>(timed_steps) * static_cast<double>(r.flowing_grains + r.base_grains) / wall_seconds
                       : 0.0;
  return j.dump(2);
}

}  // namespace wallforce
