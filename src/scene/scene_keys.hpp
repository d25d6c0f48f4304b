#pragma once
// All keys a scene file may hold, from every stage: one scene describes a case completely and each
// command reads the tables it needs (`wallforce keys` prints them, docs/scene_keys.md).
#include "core/scene_schema.hpp"

namespace wallforce {

const SceneSchema& scene_keys();

}  // namespace wallforce
