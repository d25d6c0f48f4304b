// The control-volume geometry generalised to H != h1 (docs/control_volume_model.md) checked two
// independent ways: against the paper's Eqs. (10)-(11), transcribed literally, for H = h1; and against
// the shoelace area of the polygon it describes, for any H.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control_volume/control_volume_geometry.hpp"

namespace wallforce {
namespace {

double eq10_paper(double h1, double delta_h, double alpha, double L) {
  return 0.5 * h1 * ((2.0 + delta_h / std::cos(alpha)) * L - h1 * delta_h * delta_h * std::tan(alpha));
}

double eq11_paper(double h1, double delta_h, double alpha, double alpha_sl) {
  return h1 * delta_h / (std::cos(alpha) * std::tan(alpha_sl));
}

double shoelace(const std::vector<std::pair<double, double>>& p) {
  double twice = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& [x0, y0] = p[i];
    const auto& [x1, y1] = p[(i + 1) % p.size()];
    twice += x0 * y1 - x1 * y0;
  }
  return 0.5 * std::abs(twice);
}

TEST(ControlVolumeGeometry, ReducesToPaperEquations10And11WhenWallEqualsDepth) {
  for (double h1 : {0.005, 0.02, 0.05})
    for (double alpha_deg : {2.0, 7.2, 20.0, 45.0})
      for (double delta_h : {1.0, 1.04, 1.5}) {
        const double alpha = alpha_deg * M_PI / 180.0;
        const double alpha_sl = 1.3 * alpha;
        const double h2 = delta_h * h1;
        const double L = influence_length_from_free_surface(h1, h1, h2, alpha, alpha_sl);
        EXPECT_NEAR(L, eq11_paper(h1, delta_h, alpha, alpha_sl), 1e-14 * L);
        EXPECT_NEAR(control_volume_area(L, h1, h1, h2, alpha), eq10_paper(h1, delta_h, alpha, L), 1e-14 * h1 * L);
      }
}

TEST(ControlVolumeGeometry, AreaIsThePolygonBoundedByBedWallSectionAndFreeSurface) {
  // Vertices: S1 foot (-L, 0), wall foot (0, 0), wall top (0, H), the end P of S2 (width h2, normal
  // to u2 at angle alpha), the free-surface point Q above the wall (0, H + h2/cos(alpha)), top of S1
  // (-L, h1). P -> Q is parallel to u2 (a streamline, no flux), so the polygon is the paper's V0.
  for (double H_over_h1 : {0.5, 1.0, 1.7, 3.0})
    for (double alpha_deg : {3.0, 10.0, 30.0}) {
      const double h1 = 0.02, H = H_over_h1 * h1, h2 = 1.1 * h1, L = 0.3;
      const double alpha = alpha_deg * M_PI / 180.0;
      const std::vector<std::pair<double, double>> polygon = {
          {-L, 0.0}, {0.0, 0.0}, {0.0, H}, {-h2 * std::sin(alpha), H + h2 * std::cos(alpha)},
          {0.0, H + h2 / std::cos(alpha)}, {-L, h1}};
      EXPECT_NEAR(control_volume_area(L, h1, H, h2, alpha), shoelace(polygon), 1e-15);
    }
}

TEST(ControlVolumeGeometry, FreeSurfaceThroughBothSectionsForAnyWallHeight) {
  // The straight free surface from (-L, h1) at alpha_sl must reach H + h2/cos(alpha) at the wall.
  for (double H_over_h1 : {0.6, 1.0, 2.5}) {
    const double h1 = 0.01, H = H_over_h1 * h1, h2 = 1.05 * h1, alpha = 0.12, alpha_sl = 0.15;
    const double L = influence_length_from_free_surface(h1, H, h2, alpha, alpha_sl);
    EXPECT_NEAR(h1 + L * std::tan(alpha_sl), H + h2 / std::cos(alpha), 1e-15);
  }
}

}  // namespace
}  // namespace wallforce
