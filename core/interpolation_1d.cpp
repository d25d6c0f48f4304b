#include "core/interpolation_1d.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace wallforce {

Interpolation1D::Interpolation1D(std::vector<double> x, std::vector<double> y, InterpolationKind kind)
    : x_(std::move(x)), y_(std::move(y)), kind_(kind) {
  const gsl_interp_type* type = kind == InterpolationKind::linear ? gsl_interp_linear : gsl_interp_steffen;
  if (x_.size() != y_.size()) throw InputError("interpolation table: x and y differ in length");
  if (x_.size() < gsl_interp_type_min_size(type))
    throw InputError("interpolation table: needs at least " + std::to_string(gsl_interp_type_min_size(type)) +
                     " points");
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (!std::isfinite(x_[i]) || !std::isfinite(y_[i])) throw InputError("interpolation table: non-finite value");
    if (i > 0 && !(x_[i] > x_[i - 1])) throw InputError("interpolation table: x must be strictly increasing");
  }
  gsl_set_error_handler_off();
  gsl_interp* interp = gsl_interp_alloc(type, x_.size());
  gsl_interp_init(interp, x_.data(), y_.data(), x_.size());
  interp_ = interp;
}

Interpolation1D::~Interpolation1D() {
  if (interp_) gsl_interp_free(static_cast<gsl_interp*>(interp_));
}

Interpolation1D::Interpolation1D(Interpolation1D&& o) noexcept
    : x_(std::move(o.x_)), y_(std::move(o.y_)), kind_(o.kind_), interp_(o.interp_) {
  o.interp_ = nullptr;
}

Interpolation1D& Interpolation1D::operator=(Interpolation1D&& o) noexcept {
  std::swap(x_, o.x_);
  std::swap(y_, o.y_);
  std::swap(kind_, o.kind_);
  std::swap(interp_, o.interp_);
  return *this;
}

double Interpolation1D::operator()(double x) const {
  const double xc = std::clamp(x, x_.front(), x_.back());
  return gsl_interp_eval(static_cast<const gsl_interp*>(interp_), x_.data(), y_.data(), xc, nullptr);
}

double Interpolation1D::derivative(double x) const {
  if (x < x_.front() || x > x_.back()) return 0.0;
  return gsl_interp_eval_deriv(static_cast<const gsl_interp*>(interp_), x_.data(), y_.data(), x, nullptr);
}

}  // namespace wallforce
