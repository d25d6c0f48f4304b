#pragma once
// Interpolation of tabulated y(x) through GSL: piecewise linear, or Steffen's monotone cubic (which
// never overshoots the data, so a monotone table stays monotone). The only place GSL interpolation
// is called.
#include <memory>
#include <vector>

namespace wallforce {

enum class InterpolationKind { linear, steffen_monotone };

class Interpolation1D {
 public:
  /// x strictly increasing, same length as y, at least 2 points (3 for Steffen); throws InputError.
  Interpolation1D(std::vector<double> x, std::vector<double> y, InterpolationKind kind);
  ~Interpolation1D();
  Interpolation1D(Interpolation1D&&) noexcept;
  Interpolation1D& operator=(Interpolation1D&&) noexcept;
  Interpolation1D(const Interpolation1D& o) : Interpolation1D(o.x_, o.y_, o.kind_) {}
  Interpolation1D& operator=(const Interpolation1D& o) { return *this = Interpolation1D(o); }

  /// Thread-safe (no lookup cache). y(x) for x inside [x_min, x_max]; outside, the end value (callers decide the policy).
  double operator()(double x) const;
  double derivative(double x) const;
  double x_min() const { return x_.front(); }
  double x_max() const { return x_.back(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_, y_;
  InterpolationKind kind_;
  void* interp_ = nullptr;  // gsl_interp*, kept opaque so GSL stays behind this module
};

}  // namespace wallforce
