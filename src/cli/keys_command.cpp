#include <iostream>

#include "src/cli/commands.hpp"
#include "src/scene/scene_keys.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce::cli {

int run_keys() {
  std::cout << "# Scene keys\n\nEvery key a wallforce scene file may hold (`wallforce keys`). Units are SI, angles in "
               "degrees; \"optional\" keys have no default and are needed only where their meaning says.\n\n"
            << scene_keys().reference_markdown();
  return 0;
}

}  // namespace wallforce::cli
