#include "src/report/hstop_output.hpp"

#include "calib/rheology_file.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce {

calib::HstopPointInput hstop_point(double theta_deg, const dem::HstopResult& r, double wall_seconds) {
  return {theta_deg, r.hstop_over_d, r.bracket_low_over_d, r.bracket_high_over_d, r.bracketed, wall_seconds};
}

void write_hstop_file(const std::filesystem::path& path, const calib::HstopCalibration& h, const Provenance& provenance) {
  Hdf5Writer file(path);
  write_provenance(file, provenance);
  file.set_attribute("/", "schema", "wallforce.dem_hstop");
  file.set_attribute("/", "schema_version", 1.0);
  calib::write_hstop_group(file, h);
  file.commit();
}

std::vector<calib::HstopPointInput> read_hstop_file(const std::filesystem::path& path) {
  const Hdf5Reader file(path);
  const auto schema = file.read_string_attribute("/", "schema");
  if (!schema || *schema != "wallforce.dem_hstop")
    throw InputError("file '" + path.string() + "' is not an h_stop file (schema '" + schema.value_or("") + "')");
  const std::vector<double> theta = file.read_dataset("/hstop/theta_deg"), value = file.read_dataset("/hstop/hstop_over_d"),
                            low = file.read_dataset("/hstop/bracket_low_over_d"),
                            high = file.read_dataset("/hstop/bracket_high_over_d"),
                            bracketed = file.read_dataset("/hstop/bracketed"), seconds = file.read_dataset("/hstop/wall_seconds");
  std::vector<calib::HstopPointInput> out;
  for (std::size_t i = 0; i < theta.size(); ++i)
    out.push_back({theta[i], value[i], low[i], high[i], bracketed[i] != 0.0, seconds[i]});
  return out;
}

}  // namespace wallforce
