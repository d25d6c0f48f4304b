#include <iostream>

#include "core/folder_lock.hpp"
#include "src/cli/commands.hpp"
#include "src/cli/progress_line.hpp"
#include "src/report/shallow_output.hpp"
#include "src/scene/scene_keys.hpp"

namespace wallforce::cli {

int run_shallow(const SceneInput& input, const std::optional<std::string>& out_dir, bool json) {
  const Scene scene = Scene::load(scene_keys(), input.file, input.overrides);
  const ShallowCase c = build_shallow_case(scene);
  const std::filesystem::path folder = out_dir ? std::filesystem::path(*out_dir) : c.wall.output_dir;
  const FolderLock lock(folder);  // one run per output folder, refused before the run
  ProgressLine progress("shallow", "cell-stage updates/s");
  const ShallowWallRun run =
      run_shallow_case(c, [&](double fraction, double rate) { progress.update(fraction, rate); });
  progress.finish();
  const ShallowFiles files =
      write_shallow_outputs(c, run, folder, make_provenance(input.command_line, scene.resolved_toml()));
  if (json) {
    std::cout << shallow_summary_json(c, run) << "\n";
  } else {
    std::cout << shallow_summary_table(c, run) << "  " << files.hdf5.string() << "\n  " << files.xdmf.string() << "\n";
  }
  return 0;
}

}  // namespace wallforce::cli
