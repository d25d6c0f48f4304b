#include "src/runners/wall_runner.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/hdf5_file.hpp"
#include "core/folder_lock.hpp"
#include "src/checkpoint/chute_checkpoint_file.hpp"
#include "src/checkpoint/wall_checkpoint_file.hpp"
#include "dem/lammps_deck.hpp"
#include "src/runners/resume_scene.hpp"

namespace wallforce {
namespace {

void require_same_scene(const std::filesystem::path& checkpoint, const std::string& stored, const Provenance& p) {
  // averaging_time_s may be raised on resume to lengthen a finished run's average (dem/wall/wall_runner.cpp).
  if (scene_for_resume(stored, {"particles", "averaging_time_s"}) !=
      scene_for_resume(p.scene_toml, {"particles", "averaging_time_s"}))
    throw InputError("--resume: checkpoint '" + checkpoint.string() +
                     "' was made with another scene; resume with the same keys or start afresh without --resume");
}

// Wall-clock seconds spent by earlier calls on this run, kept beside the checkpoints.
double earlier_seconds(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return 0.0;
  const Hdf5Reader h5(file);
  return h5.read_double_attribute("/", "run_wall_seconds").value_or(0.0);
}

void write_seconds(const std::filesystem::path& file, double seconds, const Provenance& p) {
  Hdf5Writer h5(file);
  write_provenance(h5, p);
  h5.set_attribute("/", "schema", "wallforce.dem_wall_clock");
  h5.set_attribute("/", "schema_version", 1.0);
  h5.set_attribute("/", "run_wall_seconds", seconds);
  h5.commit();
}

void warn_about_the_result(const dem::WallConfig& config, const WallRunOutcome& out, const WallRunOptions& options);

}  // namespace

WallRunOutcome run_wall_in_folder(const dem::WallConfig& config, const WallRunOptions& options) {
  WallRunOutcome out;
  const FolderLock lock(options.folder);
  const std::filesystem::path control_cp = options.folder / "control.checkpoint.h5";
  out.checkpoint = options.folder / "wall.checkpoint.h5";
  require_resume_over_checkpoints(options.folder, {control_cp, out.checkpoint}, options.resume);
  const std::filesystem::path clock_file = options.folder / "wall.clock.h5";
  std::optional<dem::WallRunner> runner;
  double before = 0.0;
  try {
    if (options.resume && std::filesystem::exists(out.checkpoint)) {
      std::string stored;
      dem::WallCheckpoint cp = read_wall_checkpoint(out.checkpoint, stored);
      require_same_scene(out.checkpoint, stored, options.provenance);
      cp.config = config;
      runner.emplace(std::move(cp));
      before = earlier_seconds(clock_file);
    } else if (options.resume && std::filesystem::exists(control_cp)) {
      std::string stored;
      dem::ChuteCheckpoint cp = read_chute_checkpoint(control_cp, stored);
      require_same_scene(control_cp, stored, options.provenance);
      runner.emplace(config, std::move(cp));
      before = earlier_seconds(clock_file);
    } else {
      runner.emplace(config);
    }
  } catch (const std::invalid_argument& e) {  // the time-step stability check names its limit
    throw InputError(std::string("DEM wall scene: ") + e.what());
  }

  const auto wall_start = std::chrono::steady_clock::now();
  auto last_checkpoint = wall_start;
  auto elapsed = [&] { return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  auto save = [&] {
    if (runner->control_in_cell())
      write_chute_checkpoint(control_cp, runner->control_checkpoint(), options.provenance);
    else
      write_wall_checkpoint(out.checkpoint, runner->checkpoint(), options.provenance);
    write_seconds(clock_file, elapsed(), options.provenance);
  };
  const auto chunk = static_cast<std::uint64_t>(std::max(1.0, std::round(config.sample_interval / config.control.time_step)));
  dem::WallPhase phase = runner->phase();
  try {
    while (!runner->finished()) {
      runner->run(chunk, options.progress ? dem::WallProgressCallback(options.progress) : dem::WallProgressCallback());
      if (interrupt_signal()) {
        save();
        throw_if_interrupted("checkpoint written in '" + options.folder.string() + "'; --resume continues the run");
      }
      if (runner->phase() != phase) {
        if (phase == dem::WallPhase::control && options.notice) {
          const dem::WallGeometry& g = runner->geometry();
          const double d = config.control.material.diameter;
          const dem::WallResult r = runner->result();
          options.notice(fmt::format(
              "control flow done (steady: {}): h1 = {:.2f} d, u1 = {:.3g} m/s, I = {:.3g}; channel {:.0f} d upstream "
              "of a wall H = {:.2f} d (estimate H/tan(theta - theta_min) = {:.0f} d), {} grains held",
              r.incoming.steady_reached ? "yes" : "no", r.incoming.h1 / d, r.incoming.u1, r.incoming.inertial_number,
              (g.x_wall - g.x_inlet) / d, g.wall_height / d, g.upstream_estimate / d, runner->grains_held()));
        }
        if (phase == dem::WallPhase::control && options.notice && !runner->result().incoming.steady_reached)
          options.notice(
              "warning: the control flow did not reach a steady state (its cap: chute.max_transient_s, or "
              "wall_reservoir.control_max_transient_s); its u1, h1 are those of its averaging window, and a periodic "
              "cell that still accelerates keeps feeding a faster flow during the wall phase (docs/dem_wall.md, "
              "paper geometry at 28 deg)");
        if (phase == dem::WallPhase::control) std::filesystem::remove(control_cp);
        phase = runner->phase();
      }
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_checkpoint).count() > options.checkpoint_interval) {
        save();
        last_checkpoint = now;
        if (options.notice && !runner->control_in_cell()) {
          // A heartbeat for logs (the progress line is drawn only on a terminal).
          const dem::WallCheckpoint cp = runner->checkpoint();
          const dem::WallProgress& p = cp.progress;
          options.notice(fmt::format("checkpoint at t = {:.3f} s ({}), {} grains held, in {} out {}, last window "
                                     "Fn = {:.4g} N/m, {:.0f} s of wall-clock",
                                     runner->channel()->time(),
                                     p.phase == dem::WallPhase::control     ? "control flow, no wall yet"
                                     : p.phase == dem::WallPhase::transient ? "waiting for steady state"
                                                                            : "averaging",
                                     runner->grains_held(), p.grains_in, p.grains_out,
                                     p.window_force.empty() ? 0.0 : p.window_force.back(), elapsed()));
        }
      }
    }
  } catch (const dem::InletJam& e) {
    throw InletJamFailure(std::string(e.what()) + "; the checkpoint is kept in '" + options.folder.string() + "'",
                          e.channel_upstream / config.control.material.diameter);
  } catch (const std::runtime_error& e) {
    const bool kept = std::filesystem::exists(out.checkpoint) || std::filesystem::exists(control_cp);
    throw RunFailure(std::string(e.what()) + (kept ? "; the last checkpoint is kept in '" + options.folder.string() + "'"
                                                   : "; no checkpoint had been written yet"));
  }
  out.wall_seconds = elapsed();
  save();
  out.result = runner->result();
  out.summary = wall_summary(config, out.result, out.wall_seconds);
  warn_about_the_result(config, out, options);
  out.files = write_wall_outputs(config, out.result, runner->channel()->state().grains, runner->channel()->time(),
                                 out.wall_seconds, options.folder, options.particles, options.provenance);
  std::string warning;
  if (write_wall_run_plots(out.result, options.folder, warning).empty() && options.notice)
    options.notice("no force figures: " + warning);
  return out;
}

namespace {

// What a finished run says about itself: the influence zone at the inlet, S1 not in undisturbed flow, the
// channel's flow unlike the control flow.
void warn_about_the_result(const dem::WallConfig& config, const WallRunOutcome& out, const WallRunOptions& options) {
  if (out.result.influence_reached_inlet && options.notice)
    options.notice(fmt::format("warning: the obstacle's influence zone reached the inlet (dead zone L = {:.0f} d in a "
                               "channel of {:.0f} d): raise wall_dem.upstream_factor or upstream_max_over_d",
                               out.result.dead_zone_length / config.control.material.diameter,
                               out.result.channel_upstream / config.control.material.diameter));
  const WallSummary& s = out.summary;
  if (options.notice && s.Fn_budget != 0.0) {
    if (s.inlet_reached != 0.0 && !out.result.influence_reached_inlet)
      options.notice(fmt::format("warning: the raised free surface (influence zone, L_infl = {:.0f} d) reaches to "
                                 "within 15 d of the inlet: S1 of the budget is not in undisturbed flow",
                                 s.L_influence / config.control.material.diameter));
    if (s.h_undisturbed > 0.0 && s.h_undisturbed != s.h1)
      options.notice(fmt::format("note: the channel carries its own uniform flow upstream, {:.2f} d deep against "
                                 "the control's h1 = {:.2f} d: the influence zone is measured against it",
                                 s.h_undisturbed / config.control.material.diameter,
                                 s.h1 / config.control.material.diameter));
    // The flow that reaches the wall against the control flow's (issue 15, item 4).
    const double dh = s.h1 > 0.0 ? s.h1_channel / s.h1 - 1.0 : 0.0;
    const double dq = s.q_control > 0.0 ? s.q_channel / s.q_control - 1.0 : 0.0;
    if (std::abs(dh) > 0.02 || std::abs(dq) > 0.02)
      options.notice(fmt::format("warning: the channel's flow upstream of the influence zone differs from the "
                                 "control flow by more than 2 %: h {:+.1f} %, mass flux {:+.1f} %",
                                 100.0 * dh, 100.0 * dq));
  }
}

std::ifstream open_lammps_output(const std::filesystem::path& folder, const std::string& name) {
  std::ifstream in(folder / name);
  if (!in)
    throw InputError(fmt::format("--from-lammps: '{}' is missing; run the deck there first (cd {} && lmp -in in.wall)",
                                 (folder / name).string(), folder.string()));
  return in;
}

// LAMMPS's own time for the deck: the sum of its runs' loop times in log.lammps (0 without a log).
double lammps_log_seconds(const std::filesystem::path& folder) {
  std::ifstream in(folder / "log.lammps");
  if (!in) return 0.0;
  const std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return dem::lammps_total_loop_time(log);
}

}  // namespace

WallRunOutcome import_lammps_wall_in_folder(const dem::WallConfig& config, const std::filesystem::path& lammps,
                                            const WallRunOptions& options) {
  if (config.feed != dem::WallFeed::reservoir)
    throw InputError("--from-lammps: the LAMMPS deck is the reservoir feed's; the scene must set wall_dem.feed = "
                     "\"reservoir\"");
  if (!(config.wall_height_over_d > 0.0))
    throw InputError("--from-lammps: the deck's wall height is the scene's wall.height_m (> 0); H = h1 is "
                     "not known before the control phase");
  WallRunOutcome out;
  std::ifstream frames = open_lammps_output(lammps, "frames.txt"), pairs = open_lammps_output(lammps, "pairs.txt"),
                wall_grains = open_lammps_output(lammps, "wall_grains.txt"),
                wall_force = open_lammps_output(lammps, "wall_force.txt"),
                wall_contacts = open_lammps_output(lammps, "wall_contacts.txt");
  const FolderLock lock(options.folder);
  std::optional<dem::WallRunner> runner;
  dem::WallFrame last;
  try {
    runner.emplace(config);
    const std::vector<dem::WallForceRecord> records =
        dem::lammps_wall_force_records(wall_force, wall_contacts, lammps.string());
    dem::LammpsWallFrameReader reader(frames, pairs, wall_grains, lammps.string(), config.control.material.shape);
    last = dem::replay_lammps_wall(*runner, reader, records);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--from-lammps '{}': {}", lammps.string(), e.what()));
  }
  if (!runner->finished()) {
    const double t = static_cast<double>(last.timestep) * config.control.time_step;
    throw InputError(fmt::format("--from-lammps: the LAMMPS run ends at t = {:.4g} s, before this scene's {} ended; "
                                 "export and run the deck again with the same scene",
                                 t, runner->phase() == dem::WallPhase::control ? "control phase" : "wall phase"));
  }
  out.wall_seconds = lammps_log_seconds(lammps);
  out.result = runner->result();
  out.summary = wall_summary(config, out.result, out.wall_seconds);
  warn_about_the_result(config, out, options);
  out.files = write_wall_outputs(config, out.result, last.grains,
                                 static_cast<double>(last.timestep) * config.control.time_step, out.wall_seconds,
                                 options.folder, options.particles, options.provenance);
  std::string warning;
  if (write_wall_run_plots(out.result, options.folder, warning).empty() && options.notice)
    options.notice("no force figures: " + warning);
  return out;
}

}  // namespace wallforce
