#include "src/compare/comparison_sweep.hpp"

#include <cmath>

#include "core/error.hpp"
#include "src/sweep/slope_sweep.hpp"

namespace wallforce {

std::vector<double> parse_sweep_spec(const std::string& spec) {
  const std::string prefix = "theta=";
  if (spec.rfind(prefix, 0) != 0)
    throw InputError("--sweep '" + spec + "': expected theta=start:stop:step in degrees, e.g. theta=16:32:2");
  std::vector<double> thetas = parse_slope_range(spec.substr(prefix.size()), "--sweep theta=");
  for (double& t : thetas) t = degrees_as_written(t);
  return thetas;
}

ComparisonSweep compare_sweep(const std::function<Scene(double)>& scene_at, const std::vector<double>& thetas,
                              const std::function<ModelComparison(const Scene&)>& compare,
                              const std::function<void(double)>& progress) {
  ComparisonSweep sweep;
  for (std::size_t i = 0; i < thetas.size(); ++i) {
    try {
      sweep.slopes.push_back(compare(scene_at(thetas[i])));
    } catch (const ModelDomainError& e) {
      sweep.skipped.emplace_back(thetas[i], e.what());
    }
    if (progress) progress(static_cast<double>(i + 1) / static_cast<double>(thetas.size()));
  }
  return sweep;
}

std::vector<ModelSeries> series_by_model(const ComparisonSweep& sweep) {
  std::vector<ModelSeries> out;
  for (const ModelComparison& c : sweep.slopes)
    for (const ModelAnswer& a : c.answers) {
      if (a.no_answer) continue;
      ModelSeries* s = nullptr;
      for (ModelSeries& candidate : out)
        if (candidate.model == a.model) s = &candidate;
      if (!s) s = &out.emplace_back(ModelSeries{a.model, {}, {}});
      s->answers.push_back(&a);
      s->slopes.push_back(&c);
    }
  return out;
}

}  // namespace wallforce
