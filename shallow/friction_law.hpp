#pragma once
// Basal friction coefficient mu of the depth-averaged model, chosen once per run:
//   none        mu = 0
//   coulomb     mu = tan(delta), constant (Mangeney et al. 2000; Savage & Hutter 1989)
//   mu_i_law    mu = mu*(I), Eq. (2) or (3) of Faug et al. (2009) via calib/rheology_law.hpp
//   mu_i_table  mu = mu*(I) linearly interpolated in a table on a uniform I grid (a calibrated
//               rheology resampled at set-up; fastest path)
// with I the depth-averaged inertial number, Eq. (1) or its general phi form (calib/inertial_number.hpp):
//   I = c u d / (h^{3/2} sqrt(g cos theta)).
// Thin layers at fronts give I -> infinity; I is capped at I_cap (default 10: Eq. 3 is then within 3 %
// of mu_max). Beyond the calibrated range of a table mu is held at the end value (no extrapolation).
// The static coefficient (Coulomb threshold at rest) is mu(I = 0).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/inertial_number.hpp"
#include "calib/rheology_law.hpp"

namespace wallforce::shallow {

enum class FrictionKind { none, coulomb, mu_i_law, mu_i_table };

/// mu(I) on a uniform grid I_k = k dI, k = 0..n-1; held constant beyond the last point.
struct FrictionTable {
  double dI = 0.0;
  double inv_dI = 0.0;  // 1 / dI
  std::vector<double> mu;

  /// Resample a calibrated curve given at increasing points (I_data, mu_data) onto n uniform points
  /// spanning [0, I_data.back()]; below I_data.front() the first value is held.
  static FrictionTable from_points(const std::vector<double>& I_data, const std::vector<double>& mu_data,
                                   std::size_t n = 1025) {
    if (I_data.size() < 2 || I_data.size() != mu_data.size() || n < 2)
      throw std::invalid_argument("FrictionTable: need >= 2 matching (I, mu) points");
    for (std::size_t i = 1; i < I_data.size(); ++i)
      if (!(I_data[i] > I_data[i - 1])) throw std::invalid_argument("FrictionTable: I must increase");
    FrictionTable t;
    t.dI = I_data.back() / static_cast<double>(n - 1);
    t.inv_dI = 1.0 / t.dI;
    t.mu.resize(n);
    std::size_t seg = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double I = static_cast<double>(k) * t.dI;
      if (I <= I_data.front()) { t.mu[k] = mu_data.front(); continue; }
      while (seg + 2 < I_data.size() && I > I_data[seg + 1]) ++seg;
      const double w = std::clamp((I - I_data[seg]) / (I_data[seg + 1] - I_data[seg]), 0.0, 1.0);
      t.mu[k] = (1.0 - w) * mu_data[seg] + w * mu_data[seg + 1];
    }
    return t;
  }

  /// Tabulate a law on [0, I_max].
  static FrictionTable from_law(const calib::RheologyLaw& law, double I_max, std::size_t n = 1025) {
    FrictionTable t;
    if (!(I_max > 0.0) || n < 2) throw std::invalid_argument("FrictionTable: need I_max > 0 and n >= 2");
    t.dI = I_max / static_cast<double>(n - 1);
    t.inv_dI = 1.0 / t.dI;
    t.mu.resize(n);
    for (std::size_t k = 0; k < n; ++k) t.mu[k] = calib::friction_mu(static_cast<double>(k) * t.dI, law);
    return t;
  }

  double I_max() const { return dI * static_cast<double>(mu.size() - 1); }

  double value(double I) const {
    const double s = I * inv_dI;
    if (!(s < static_cast<double>(mu.size() - 1))) return mu.back();
    const auto k = static_cast<std::size_t>(s);
    const double w = s - static_cast<double>(k);
    return mu[k] + w * (mu[k + 1] - mu[k]);
  }
  double derivative(double I) const {
    const double s = I * inv_dI;
    if (!(s < static_cast<double>(mu.size() - 1))) return 0.0;
    const auto k = static_cast<std::size_t>(s);
    return (mu[k + 1] - mu[k]) * inv_dI;
  }
};

struct FrictionModel {
  FrictionKind kind = FrictionKind::mu_i_law;
  double mu_coulomb = 0.57735026918962573;  // tan(delta), coulomb only; default delta = 30 deg
  calib::RheologyLaw law{};                 // mu_i_law (paper defaults: Eq. 3, 14/24 deg, I0 = 0.3)
  InertialNumberDefinition inertial{};
  double grain_diameter = 1e-3;  // m, d in Eq. (1), > 0
  double I_cap = 10.0;           // inertial-number cap at thin fronts, > 0
  FrictionTable table{};         // mu_i_table only
};

template <FrictionKind K>
inline double friction_mu_of(double I, const FrictionModel& m) {
  if constexpr (K == FrictionKind::none) return 0.0;
  else if constexpr (K == FrictionKind::coulomb) return m.mu_coulomb;
  else if constexpr (K == FrictionKind::mu_i_law) return calib::friction_mu(std::min(I, m.I_cap), m.law);
  else return m.table.value(std::min(I, m.I_cap));
}

template <FrictionKind K>
inline double friction_mu_derivative_of(double I, const FrictionModel& m) {
  if constexpr (K == FrictionKind::none || K == FrictionKind::coulomb) return 0.0;
  else if (I >= m.I_cap) return 0.0;
  else if constexpr (K == FrictionKind::mu_i_law) return calib::friction_mu_derivative(I, m.law);
  else return m.table.derivative(I);
}

inline double friction_mu(double I, const FrictionModel& m) {
  switch (m.kind) {
    case FrictionKind::none: return 0.0;
    case FrictionKind::coulomb: return friction_mu_of<FrictionKind::coulomb>(I, m);
    case FrictionKind::mu_i_law: return friction_mu_of<FrictionKind::mu_i_law>(I, m);
    case FrictionKind::mu_i_table: return friction_mu_of<FrictionKind::mu_i_table>(I, m);
  }
  return 0.0;
}

/// Static coefficient: the Coulomb threshold that holds material at rest.
inline double friction_mu_static(const FrictionModel& m) { return friction_mu(0.0, m); }

}  // namespace wallforce::shallow
