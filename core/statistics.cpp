#include "core/statistics.hpp"

#include <algorithm>

#include <Eigen/Dense>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

namespace wallforce {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return gsl_stats_quantile_from_sorted_data(v.data(), 1, v.size(), q);
}

double student_t_975(std::size_t nu) {
  if (nu == 0) return 0.0;
  return gsl_cdf_tdist_Pinv(0.975, static_cast<double>(nu));
}

std::vector<double> polynomial_fit(const std::vector<double>& x, const std::vector<double>& y, int degree) {
  const int n = static_cast<int>(x.size());
  degree = std::min(degree, n - 1);
  if (degree < 0) return {};
  Eigen::MatrixXd a(n, degree + 1);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    double p = 1.0;
    for (int k = 0; k <= degree; ++k) a(i, k) = p, p *= x[i];
    b(i) = y[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  return std::vector<double>(c.data(), c.data() + c.size());
}

double polynomial_value(const std::vector<double>& c, double x) {
  double v = 0.0;
  for (std::size_t k = c.size(); k-- > 0;) v = v * x + c[k];
  return v;
}

double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
  const double n = static_cast<double>(x.size());
  const double den = n * sxx - sx * sx;
  return den > 0.0 ? (n * sxy - sx * sy) / den : 0.0;
}

}  // namespace wallforce
