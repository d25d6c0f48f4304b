#pragma once
// The rheology a continuum model consumes: the effective friction mu*(I) and the volume fraction
// phi(I), either from a fitted law (calib/rheology_law.hpp) or from a dense monotone table of a
// calibration (Steffen interpolation, so the table is never overshot). Queries outside a table's
// calibrated range of I return the end value (constant extrapolation); callers can ask covers(I) and
// warn, as the CLI does.
#include <optional>
#include <string>
#include <vector>

#include "calib/rheology_law.hpp"
#include "core/interpolation_1d.hpp"

namespace wallforce::calib {

class Rheology {
 public:
  static Rheology from_law(const RheologyLaw& law);
  /// `law` carries theta_min / theta_max and the fitted parameters the table came with.
  static Rheology from_table(const RheologyLaw& law, std::vector<double> I, std::vector<double> mu,
                             std::vector<double> phi);

  double mu(double I) const;
  double phi(double I) const;
  /// I of steady uniform flow at slope theta (mu(I) = tan theta); empty where none exists.
  std::optional<double> uniform_flow_inertial_number(double theta) const;
  bool covers(double I) const;
  bool is_table() const { return mu_table_.has_value(); }
  const RheologyLaw& law() const { return law_; }
  /// "law eq3" / "table (n points, I in [a, b])" for reports.
  std::string describe() const;
  const Interpolation1D* mu_table() const { return mu_table_ ? &*mu_table_ : nullptr; }
  const Interpolation1D* phi_table() const { return phi_table_ ? &*phi_table_ : nullptr; }

 private:
  RheologyLaw law_;
  std::optional<Interpolation1D> mu_table_;
  std::optional<Interpolation1D> phi_table_;
};

}  // namespace wallforce::calib
