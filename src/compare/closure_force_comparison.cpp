#include "src/compare/closure_force_comparison.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "control_volume/wall_force_model.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce {
namespace {

double predicted_Fn(const ApproachFlow& flow, const calib::DeadZoneClosure& constants, std::string& refused) {
  ClosureParameters p;  // beta = 5/4, k = 1, final closure: the paper's Sec. IV choices
  apply_closure_file(constants, p);
  p.extrapolate = true;  // the rows compared are the calibration's own slopes
  try {
    return predict_wall_force(flow, p).Fn;
  } catch (const ModelDomainError& e) {
    refused = e.what();
  } catch (const InputError& e) {
    refused = e.what();
  }
  return NAN;
}

}  // namespace

ClosureForceComparison compare_closure_forces(const calib::WallSweep& s, const std::vector<std::size_t>& rows,
                                              const calib::DeadZoneClosure& paper,
                                              const calib::DeadZoneClosure& calibrated) {
  ClosureForceComparison c;
  double ss_paper = 0.0, ss_closure = 0.0, sum_change = 0.0, max_change = 0.0;
  for (std::size_t i : rows) {
    ApproachFlow flow;
    flow.theta = s.theta[i];
    flow.h1 = s.h1[i];
    flow.u1 = s.u1[i];
    flow.rho1 = s.rho1[i];
    flow.wall_height = s.H[i];
    std::string refused;
    c.theta.push_back(s.theta[i]);
    c.Fn_dem.push_back(s.Fn[i]);
    c.Fn_dem_se.push_back(s.Fn_se[i]);
    c.Fn_paper.push_back(predicted_Fn(flow, paper, refused));
    c.Fn_closure.push_back(predicted_Fn(flow, calibrated, refused));
    c.refused.push_back(refused);
    const double dem = s.Fn[i], fp = c.Fn_paper.back(), fc = c.Fn_closure.back();
    if (!std::isfinite(fp) || !std::isfinite(fc) || !std::isfinite(dem) || dem == 0.0) continue;
    ++c.compared;
    ss_paper += (fp - dem) * (fp - dem) / (dem * dem);
    ss_closure += (fc - dem) * (fc - dem) / (dem * dem);
    sum_change += (fc - fp) / fp;
    max_change = std::max(max_change, std::abs(fc - fp) / fp);
  }
  if (c.compared > 0) {
    c.rms_relative_paper = std::sqrt(ss_paper / c.compared);
    c.rms_relative_closure = std::sqrt(ss_closure / c.compared);
    c.mean_relative_change = sum_change / c.compared;
    c.max_abs_relative_change = max_change;
  }
  return c;
}

}  // namespace wallforce
