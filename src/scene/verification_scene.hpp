#pragma once
// A verification scene: one case of shallow/verification.hpp (`wallforce verify SCENE`), its slope from
// [slope], its scheme from [shallow] (flux, limiter, integrator, splitting, cfl) and its own
// [verification] table (case, refinement ladder, depth, speed, friction angle, run length).
#include "shallow/verification.hpp"
#include "core/scene_schema.hpp"

namespace wallforce {

void declare_verification_scene_keys(SceneSchema& schema);

/// InputError names the key at fault.
shallow::VerificationConfig build_verification_case(const Scene& scene);

}  // namespace wallforce
