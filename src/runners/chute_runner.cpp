#include "src/runners/chute_runner.hpp"

#include <chrono>
#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "core/folder_lock.hpp"
#include "core/interrupt.hpp"
#include "src/checkpoint/chute_checkpoint_file.hpp"
#include "src/runners/resume_scene.hpp"

namespace wallforce {

ChuteRunOutcome run_chute_in_folder(const dem::ChuteConfig& config, const ChuteRunOptions& options) {
  ChuteRunOutcome out;
  const FolderLock lock(options.folder);
  out.checkpoint = options.folder / "chute.checkpoint.h5";
  require_resume_over_checkpoints(options.folder, {out.checkpoint}, options.resume);
  dem::ChuteCheckpoint start;
  if (options.resume && std::filesystem::exists(out.checkpoint)) {
    std::string stored_scene;
    start = read_chute_checkpoint(out.checkpoint, stored_scene);
    if (scene_for_resume(stored_scene) != scene_for_resume(options.provenance.scene_toml))
      throw InputError("--resume: checkpoint '" + out.checkpoint.string() +
                       "' was made with another scene; resume with the same keys or start afresh without --resume");
    start.config = config;
  } else {
    start = dem::chute_build(config);
  }
  std::optional<dem::ChuteRunner> runner;
  try {
    runner.emplace(std::move(start));
  } catch (const std::invalid_argument& e) {  // the time-step stability check names its limit
    throw InputError(std::string("key 'dem.time_step_s': ") + e.what());
  }
  if (options.started) options.started(runner->result());

  const auto wall_start = std::chrono::steady_clock::now();
  auto last_checkpoint = wall_start;
  const std::uint64_t first_step = runner->engine().state().step;
  const auto chunk = static_cast<std::uint64_t>(std::max(1.0, std::round(10.0 * config.sample_interval / config.time_step)));
  try {
    while (!runner->finished()) {
      runner->run(chunk, options.progress ? dem::ChuteProgressCallback(options.progress) : dem::ChuteProgressCallback());
      if (interrupt_signal()) {
        write_chute_checkpoint(out.checkpoint, runner->checkpoint(), options.provenance);
        throw_if_interrupted("checkpoint written to '" + out.checkpoint.string() + "'; --resume continues the run");
      }
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_checkpoint).count() > options.checkpoint_interval) {
        write_chute_checkpoint(out.checkpoint, runner->checkpoint(), options.provenance);
        last_checkpoint = now;
      }
    }
  } catch (const std::runtime_error& e) {
    throw RunFailure(std::string(e.what()) + (std::filesystem::exists(out.checkpoint)
                                                  ? "; the last checkpoint is kept in '" + out.checkpoint.string() + "'"
                                                  : "; no checkpoint had been written yet"));
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  out.steps = runner->engine().state().step;
  out.steps_this_call = out.steps - first_step;
  write_chute_checkpoint(out.checkpoint, runner->checkpoint(), options.provenance);
  out.result = runner->result();
  out.files = write_chute_outputs(config, out.result, runner->engine().state().grains, runner->engine().time(),
                                  out.wall_seconds, options.folder, options.provenance);
  return out;
}

}  // namespace wallforce
