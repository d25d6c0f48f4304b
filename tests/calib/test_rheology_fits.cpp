// The rheology fits recover known parameters from synthetic noisy data within their reported
// uncertainty: over many seeds the true value lies within one reported standard error about 68.3 %
// of the time and within two about 95.4 % (Gaussian errors; the noise is small enough for the fits
// to be locally linear; with errors estimated from the scatter, Student-t rates apply). Each rate is
// accepted within three binomial standard errors for N = 400 seeds (2.3 % at 68 %, 1.1 % at 95 %).
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <random>

#include "tests/support/portable_normal.hpp"
#include "calib/rheology_fits.hpp"
#include "core/error.hpp"

namespace wallforce::calib {
namespace {

struct Coverage {
  std::vector<int> within_one, within_two;
  int trials = 0;
  double mean_p_value = 0.0;
};

template <typename Fit, typename Model>
Coverage coverage(const std::vector<double>& truth, const std::vector<double>& x, double sigma, Fit fit, Model model,
                  bool give_errors) {
  Coverage c;
  c.within_one.assign(truth.size(), 0);
  c.within_two.assign(truth.size(), 0);
  wallforce::test::PortableNormal noise(2026, 0.0, sigma);
  for (int seed = 0; seed < 400; ++seed) {
    std::vector<double> y, se;
    for (double xi : x) {
      y.push_back(model(xi, truth) + noise());
      se.push_back(give_errors ? sigma : 0.0);
    }
    const FitResult r = fit(x, y, se);
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const double z = std::abs(r.parameters[k] - truth[k]) / r.standard_error(k);
      c.within_one[k] += z <= 1.0;
      c.within_two[k] += z <= 2.0;
    }
    c.mean_p_value += r.p_value / 400.0;
    ++c.trials;
  }
  return c;
}

constexpr double kGaussianOne = 0.6827, kGaussianTwo = 0.9545;

// Per parameter, the counts of |z| in [0, 1), [1, 2) and [2, inf) against the expected rates by Pearson's
// chi^2 with 2 degrees of freedom, refused above 13.82 (p = 0.001). Both tails count: SEs 38 % too large put
// 333 / 65 / 2 where 273 / 109 / 18 are expected (chi^2 = 45), 38 % too small the reverse. The noise is
// portable (tests/support/portable_normal.hpp), so each verdict is the same on every platform.
void expect_calibrated(const Coverage& c, const char* law, double rate_one = kGaussianOne, double rate_two = kGaussianTwo) {
  const double n = c.trials, expected[3] = {rate_one * n, (rate_two - rate_one) * n, (1.0 - rate_two) * n};
  for (std::size_t k = 0; k < c.within_one.size(); ++k) {
    const double observed[3] = {static_cast<double>(c.within_one[k]), static_cast<double>(c.within_two[k] - c.within_one[k]),
                                n - c.within_two[k]};
    double chi2 = 0.0;
    for (int b = 0; b < 3; ++b) chi2 += (observed[b] - expected[b]) * (observed[b] - expected[b]) / expected[b];
    std::printf("%s parameter %zu: %.3f within 1 SE (expected %.3f), %.3f within 2 SE (expected %.3f), chi2 %.2f, "
                "%d data sets\n", law, k, observed[0] / n, rate_one, c.within_two[k] / n, rate_two, chi2, c.trials);
    EXPECT_LT(chi2, 13.82) << law << " parameter " << k;
  }
}

std::vector<double> grid(double a, double b, int n) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(a + (b - a) * i / (n - 1));
  return x;
}

RheologyPoints as_mu(const std::vector<double>& I, const std::vector<double>& mu, const std::vector<double>& se) {
  RheologyPoints p;
  p.I = I;
  p.mu = mu;
  p.mu_se = se;
  return p;
}

RheologyPoints as_phi(const std::vector<double>& I, const std::vector<double>& phi, const std::vector<double>& se) {
  RheologyPoints p;
  p.I = I;
  p.phi = phi;
  p.phi_se = se;
  return p;
}

TEST(RheologyFits, CoverageOfEquation2) {
  const auto fit = [](auto& x, auto& y, auto& se) { return fit_friction_linear_eq2(as_mu(x, y, se)); };
  expect_calibrated(coverage({std::tan(14 * M_PI / 180), 0.5}, grid(0.02, 0.4, 12), 0.005, fit, model_friction_eq2, true), "Eq. 2");
}

TEST(RheologyFits, CoverageOfEquation3) {
  const auto fit = [](auto& x, auto& y, auto& se) { return fit_friction_saturating_eq3(as_mu(x, y, se)); };
  const std::vector<double> truth = {std::tan(14 * M_PI / 180), std::tan(26 * M_PI / 180), 0.3};
  const Coverage c = coverage(truth, grid(0.02, 1.2, 16), 0.002, fit, model_friction_eq3, true);
  expect_calibrated(c, "Eq. 3");
  EXPECT_NEAR(c.mean_p_value, 0.5, 0.05);  // p-values of a correct model with correct errors are uniform
}

TEST(RheologyFits, CoverageOfEquation6WithErrorsEstimatedFromScatter) {
  // Without given errors the covariance is scaled by chi^2/dof: with 28 degrees of freedom the true
  // value lies within one and two standard errors with the Student-t probabilities 0.6740 and 0.9447.
  const auto fit = [](auto& x, auto& y, auto& se) { return fit_volume_fraction_eq6(as_phi(x, y, se)); };
  expect_calibrated(coverage({0.55, 0.40}, grid(0.02, 0.5, 30), 0.004, fit, model_volume_fraction_eq6, false), "Eq. 6",
                    0.6740, 0.9447);
}

TEST(RheologyFits, CoverageOfHstop) {
  const auto fit = [](auto& x, auto& y, auto& se) { return fit_hstop(x, y, se); };
  const double deg = M_PI / 180;
  expect_calibrated(coverage({14 * deg, 24 * deg, 2.3}, grid(16 * deg, 23 * deg, 10), 0.05, fit, model_hstop, true), "h_stop");
}

TEST(RheologyFits, ExactDataIsRecoveredExactlyAndTooFewPointsAreRefused) {
  const std::vector<double> I = grid(0.05, 0.6, 8);
  std::vector<double> mu;
  for (double i : I) mu.push_back(model_friction_eq3(i, {0.25, 0.45, 0.3}));
  const FitResult r = fit_friction_saturating_eq3(as_mu(I, mu, std::vector<double>(I.size(), 0.0)));
  EXPECT_NEAR(r.parameters[0], 0.25, 1e-8);
  EXPECT_NEAR(r.parameters[1], 0.45, 1e-8);
  EXPECT_NEAR(r.parameters[2], 0.3, 1e-8);
  EXPECT_THROW(fit_friction_saturating_eq3(as_mu({0.1, 0.2, 0.3}, {0.3, 0.32, 0.34}, {0.01, 0.01, 0.01})), InputError);
}

}  // namespace
}  // namespace wallforce::calib
