#pragma once
// The calibration sweep: independent periodic-chute runs, one per (slope, depth), each in its own
// folder under `runs_folder` (theta_<deg>_h_<d>/), and, with calibrate.hstop, one h_stop bisection per
// slope of hstop.slopes_deg (hstop_theta_<deg>/hstop.h5), all run by one pool of workers. A run whose chute.h5
// exists is reused, one with a checkpoint is resumed, so a sweep interrupted or spread over sessions
// picks up where it stopped; each finished run's small chute.h5 is what a sweep commits.
// With calibrate.engine = "lammps" a chute run folder without chute.h5 gets the LAMMPS deck of its chute
// (chute.data, in.chute: lammps_chute_deck) and waits for `lmp -in in.chute` to write its dump.txt; a folder
// with dump.txt is imported (chute_result_from_frames) into its chute.h5, which is then reused like ours.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "calib/rheology_calibration.hpp"
#include "core/scene_schema.hpp"

namespace wallforce {

struct CalibrationSweepEvent {
  std::size_t index = 0, total = 0;
  double theta_deg = 0.0, depth_over_d = 0.0;  // depth 0: an h_stop measurement
  std::string what;  // "reused", "finished", "imported", "awaiting LAMMPS: ...", "failed: ..."
  double wall_seconds = 0.0;
};

struct CalibrationSweep {
  std::vector<calib::ChutePointInput> runs;   // every run that produced a result
  std::vector<calib::HstopPointInput> hstop;  // every h_stop slope measured
  std::vector<calib::RejectedRun> failures;   // runs that stopped with an error
  std::vector<std::filesystem::path> awaiting_lammps;  // calibrate.engine = "lammps": decks not run yet
  std::size_t reused = 0, ran = 0, imported = 0;
};

/// `on_event` is called (from worker threads, serialised) as each run is reused, finishes or fails.
CalibrationSweep run_calibration_sweep(const Scene& scene, const std::filesystem::path& runs_folder,
                                       const std::string& command_line,
                                       const std::function<void(const CalibrationSweepEvent&)>& on_event);

}  // namespace wallforce
