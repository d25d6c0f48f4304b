#include "src/scene/scene_keys.hpp"

#include "src/scene/compare_scene.hpp"
#include "src/scene/dem_scene.hpp"
#include "src/scene/shallow_scene.hpp"
#include "src/scene/verification_scene.hpp"
#include "src/scene/control_volume_scene.hpp"

namespace wallforce {

const SceneSchema& scene_keys() {
  static const SceneSchema schema = [] {
    SceneSchema s;
    declare_control_volume_scene_keys(s);
    declare_shallow_scene_keys(s);
    declare_dem_scene_keys(s);
    declare_compare_scene_keys(s);
    declare_verification_scene_keys(s);
    return s;
  }();
  return schema;
}

}  // namespace wallforce
