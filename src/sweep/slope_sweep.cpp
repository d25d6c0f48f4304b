#include "src/sweep/slope_sweep.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace wallforce {

std::vector<double> parse_slope_range(const std::string& spec, const std::string& flag) {
  const auto bad = [&](const std::string& why) {
    return InputError(flag + " '" + spec + "': " + why +
                      "; expected start:stop:step in degrees with 0 < start <= stop < 90 and step > 0, e.g. 16:32:0.5");
  };
  std::istringstream in(spec);
  double start = 0, stop = 0, step = 0;
  char c1 = 0, c2 = 0;
  if (!(in >> start >> c1 >> stop >> c2 >> step) || c1 != ':' || c2 != ':' || !(in >> std::ws).eof())
    throw bad("not of the form start:stop:step");
  if (!(start > 0.0 && stop < 90.0 && start <= stop)) throw bad("slopes out of range");
  if (!(step > 0.0)) throw bad("step must be > 0");
  const long long n = static_cast<long long>(std::floor((stop - start) / step + 1e-9)) + 1;
  if (n > 100000) throw bad("more than 100000 slopes");
  std::vector<double> thetas;
  for (long long i = 0; i < n; ++i) thetas.push_back((start + static_cast<double>(i) * step) * M_PI / 180.0);
  return thetas;
}

SlopeSweep run_slope_sweep(const ControlVolumeScene& scene, const std::vector<double>& thetas) {
  SlopeSweep sweep;
  for (double theta : thetas) {
    try {
      const ApproachFlow flow = approach_flow_at(scene, theta);
      sweep.points.push_back({flow, predict_wall_force(flow, scene.closure)});
    } catch (const ModelDomainError& e) {
      sweep.skipped.push_back({theta, e.what()});
    }
  }
  return sweep;
}

}  // namespace wallforce
