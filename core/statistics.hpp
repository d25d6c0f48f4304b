#pragma once
// Small statistics every stage may use: sample quantiles, the Student quantile of a 95 % confidence
// interval, least-squares lines and polynomials.
#include <cstddef>
#include <vector>

namespace wallforce {

/// Sample quantile q in [0, 1], linear between order statistics (Hyndman & Fan type 7); 0 for no values.
double quantile(std::vector<double> values, double q);

/// 95 % two-sided Student quantile t_{0.975, nu} (nu >= 1; 0 for nu = 0).
double student_t_975(std::size_t nu);

/// Least-squares polynomial of degree `degree` (lowered to size - 1 when fewer points) through (x, y),
/// lowest power first; empty for no points.
std::vector<double> polynomial_fit(const std::vector<double>& x, const std::vector<double>& y, int degree);

/// The polynomial of `coefficients` (lowest power first) at x; 0 for none.
double polynomial_value(const std::vector<double>& coefficients, double x);

/// Slope of the least-squares line through (x, y); 0 when the x do not span an interval.
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace wallforce
