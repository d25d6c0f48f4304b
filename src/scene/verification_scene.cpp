#include "src/scene/verification_scene.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/scene/shallow_scene.hpp"

namespace wallforce {

void declare_verification_scene_keys(SceneSchema& s) {
  std::string cases;
  for (const auto& [name, kind] : shallow::verification_case_names()) cases += (cases.empty() ? "" : ", ") + std::string(name);
  s.optional_text("verification.case",
                  "verification case of the shallow solver run by `wallforce verify` (one of: " + cases + "; docs/shallow.md)")
      .integer("verification.cells", 400, Range::closed(8, 1e6), "cells of the finest grid of the refinement ladder")
      .integer("verification.levels", 2, Range::closed(1, 8), "grids in the ladder, each half the cells of the next")
      .real("verification.friction_angle_deg", "deg", 0.0, Range::closed(0.0, 89.0),
            "Coulomb friction angle delta (mangeney, parabolic_cap, pile_at_rest, pile_sliding); 0: frictionless")
      .real("verification.k", "1", 1.0, Range::positive(), "earth-pressure coefficient k of the case")
      .real("verification.beta", "1", 1.25, Range::closed(1.0, 2.0),
            "profile factor (uniform_flow, uniform_relaxation, bore_reflection, steady_vs_fv; the dam breaks and "
            "the cap are for beta = 1)")
      // Bounded so that g h^2 and u^2 stay finite (1e300 m overflowed at t = 0); no flow is 10 km deep.
      .optional_real("verification.depth_m", "m", Range::left_open(0.0, 1e4),
                     "depth scale: reservoir, cap centre, pile plateau, inflow (default per case, docs/shallow.md)")
      .optional_real("verification.downstream_depth_m", "m", Range::left_open(0.0, 1e4),
                     "depth ahead of the dam of stoker, below verification.depth_m (default 1 m)")
      .optional_real("verification.speed_m_s", "m/s", Range::left_open(0.0, 1e4), "inflow speed of bore_reflection (default 1)")
      .optional_real("verification.t_end_s", "s", Range::positive(),
                     "simulated time (default per case); refused where the exact solution's waves would reach the "
                     "ends of the case's domain by then (the message gives the longest that fits)")
      .optional_real("verification.film_depth_m", "m", Range::at_least(0.0),
                     "film depth h_thin below which velocities are damped (default 1e-5 m; 0: off)")
      .optional_real("verification.dry_depth_m", "m", Range::positive(), "dry threshold h_dry (default 1e-6 m)");
}

shallow::VerificationConfig build_verification_case(const Scene& scene) {
  shallow::VerificationConfig v;
  if (!scene.has("verification.case")) scene.fail("verification.case", "`wallforce verify` needs a verification case");
  const std::string name = scene.text("verification.case");
  bool known = false;
  for (const auto& [n, kind] : shallow::verification_case_names())
    if (name == n) { v.kind = kind; known = true; }
  if (!known) scene.fail("verification.case", "unknown case '" + name + "'");
  v.theta = scene.real("slope.theta_deg") * M_PI / 180.0;
  v.delta = scene.real("verification.friction_angle_deg") * M_PI / 180.0;
  v.k = scene.real("verification.k");
  v.beta = scene.real("verification.beta");
  v.h0 = scene.optional_real("verification.depth_m").value_or(0.0);
  v.h_right = scene.optional_real("verification.downstream_depth_m").value_or(0.0);
  v.u0 = scene.optional_real("verification.speed_m_s").value_or(0.0);
  v.t_end = scene.optional_real("verification.t_end_s").value_or(0.0);
  v.h_thin = scene.optional_real("verification.film_depth_m").value_or(-1.0);
  v.h_dry = scene.optional_real("verification.dry_depth_m").value_or(0.0);
  v.numerics = shallow_numerics(scene);
  const auto finest = static_cast<std::size_t>(scene.integer("verification.cells"));
  const auto levels = static_cast<int>(scene.integer("verification.levels"));
  v.cells.clear();
  for (int l = levels - 1; l >= 0; --l) v.cells.push_back(finest >> l);
  if (v.cells.front() < 8) scene.fail("verification.levels", "the coarsest grid would have fewer than 8 cells");
  std::string why;
  try {
    why = shallow::verification_domain_refusal(v);
  } catch (const std::invalid_argument& e) {  // the only depths a wave system can refuse: stoker's pair
    scene.fail("verification.downstream_depth_m", e.what());
  }
  if (!why.empty()) scene.fail("verification.t_end_s", why);
  return v;
}

}  // namespace wallforce
