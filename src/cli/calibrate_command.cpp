#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <mutex>

#include "calib/rheology_file.hpp"
#include "src/cli/commands.hpp"
#include "src/report/calibration_output.hpp"
#include "src/runners/calibration_sweep.hpp"
#include "src/scene/scene_keys.hpp"

namespace wallforce::cli {

int run_calibrate(const SceneInput& input, const std::string& out_file, const std::optional<std::string>& runs_dir,
                  bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const std::filesystem::path out = out_file;
  const std::filesystem::path runs =
      runs_dir ? std::filesystem::path(*runs_dir) : out.parent_path() / (out.stem().string() + "_runs");
  const CalibrationSweep sweep = run_calibration_sweep(scene, runs, input.command_line, [](const CalibrationSweepEvent& e) {
    std::cerr << fmt::format("calibrate: run {}/{} (theta = {:g} deg, {}) {}{}\n", e.index + 1, e.total, e.theta_deg,
                             e.depth_over_d > 0.0 ? fmt::format("h/d = {:g}", e.depth_over_d) : std::string("h_stop"), e.what,
                             e.what == "finished" || e.what == "imported" ? fmt::format(" in {:.1f} s", e.wall_seconds) : "");
  });
  if (!sweep.awaiting_lammps.empty()) {  // calibrate.engine = "lammps": nothing to fit until every deck has run
    if (json) {
      nlohmann::json j;
      j["awaiting_lammps"] = nlohmann::json::array();
      for (const auto& folder : sweep.awaiting_lammps) j["awaiting_lammps"].push_back(folder.string());
      j["imported"] = sweep.imported;
      j["reused"] = sweep.reused;
      std::cout << j.dump() << "\n";
    } else {
      std::cout << fmt::format("{} of {} chute runs await LAMMPS; run `lmp -in in.chute` (or mpirun -np N lmp -in "
                               "in.chute) in each folder below, then rerun this command:\n",
                               sweep.awaiting_lammps.size(), sweep.awaiting_lammps.size() + sweep.runs.size() +
                                                                 sweep.failures.size());
      for (const auto& folder : sweep.awaiting_lammps) std::cout << "  " << folder.string() << "\n";
    }
    return 0;
  }
  calib::RheologyCalibration calibration = calib::calibrate_rheology(sweep.runs, sweep.hstop);
  calibration.rejected.insert(calibration.rejected.end(), sweep.failures.begin(), sweep.failures.end());
  calib::write_calibrated_rheology_file(out, calibration, make_provenance(input.command_line, scene.resolved_toml()));
  std::string warning;
  const auto pngs = write_calibration_plots(calibration, out.parent_path().empty() ? "." : out.parent_path(), warning);
  if (!warning.empty()) std::cerr << "warning: " << warning << "\n";
  for (const calib::RejectedRun& r : calibration.rejected)
    std::cerr << fmt::format("calibrate: theta = {:g} deg, h/d = {:g} rejected: {}\n", r.theta_deg, r.depth_over_d, r.reason);
  if (json) {
    std::cout << calibration_summary_json(calibration, out, sweep.ran, sweep.reused) << "\n";
  } else {
    std::cout << calibration.verdict << "\n  " << out.string() << "\n";
    for (const auto& p : pngs) std::cout << "  " << p.string() << "\n";
  }
  return 0;
}

}  // namespace wallforce::cli
