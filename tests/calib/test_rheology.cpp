// Rheology laws, tables and the rheology file.
#include <gtest/gtest.h>

#include <cmath>

#include "core/inertial_number.hpp"
#include "calib/rheology_file.hpp"
#include "core/error.hpp"
#include "core/hdf5_file.hpp"

namespace wallforce::calib {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(RheologyLaw, UniformFlowInverseBalancesFrictionAndSlope) {
  for (FrictionLaw kind : {FrictionLaw::linear_eq2, FrictionLaw::saturating_eq3}) {
    RheologyLaw law;
    law.friction = kind;
    for (double theta_deg : {14.5, 18.0, 23.5}) {
      const auto I = uniform_flow_inertial_number(theta_deg * kDeg, law);
      ASSERT_TRUE(I);
      EXPECT_NEAR(friction_mu(*I, law), std::tan(theta_deg * kDeg), 1e-14);
    }
    EXPECT_FALSE(uniform_flow_inertial_number(13.0 * kDeg, law));
  }
  RheologyLaw eq3;
  EXPECT_FALSE(uniform_flow_inertial_number(24.0 * kDeg, eq3));  // mu* < mu_max for every finite I
  EXPECT_NEAR(friction_mu(1e9, eq3), std::tan(24.0 * kDeg), 1e-9);
  EXPECT_DOUBLE_EQ(friction_mu(0.0, eq3), std::tan(14.0 * kDeg));
}

TEST(RheologyLaw, PaperValuesOfEquations2To6AndHstop) {
  const RheologyLaw law;
  RheologyLaw eq2 = law;
  eq2.friction = FrictionLaw::linear_eq2;
  EXPECT_NEAR(friction_mu(0.2, eq2), std::tan(14 * kDeg) + 0.1, 1e-15);                         // Eq. 2, b = 0.5
  EXPECT_NEAR(friction_mu(0.3, law), std::tan(14 * kDeg) + 0.5 * (std::tan(24 * kDeg) - std::tan(14 * kDeg)), 1e-15);  // I = I0
  EXPECT_NEAR(volume_fraction_phi(0.2, law), 0.55 - 0.15 * 0.2, 1e-15);                          // Eq. 6
  EXPECT_NEAR(*hstop_over_d(19 * kDeg, law), 2.3, 1e-12);  // midway: (24 - 19)/(19 - 14) = 1
  EXPECT_FALSE(hstop_over_d(25 * kDeg, law));
  const double dI = 1e-7;
  for (const RheologyLaw& l : {law, eq2})
    EXPECT_NEAR(friction_mu_derivative(0.1, l), (friction_mu(0.1 + dI, l) - friction_mu(0.1 - dI, l)) / (2 * dI), 1e-7);
}

TEST(InertialNumber, PaperEquation1IsTheBagnoldFormWithPhiOneHalf) {
  const double u = 0.4, h = 0.015, d = 1e-3, gc = 9.81 * std::cos(20 * kDeg);
  const double eq1 = 5 * u * d / (std::pow(h, 1.5) * std::sqrt(2 * gc));
  EXPECT_NEAR(inertial_number(u, h, d, gc, {InertialNumberForm::paper_eq1, 0.55}), eq1, 1e-15);
  EXPECT_NEAR(inertial_number(u, h, d, gc, {InertialNumberForm::bagnold_phi, 0.5}), eq1, 1e-15);
  const InertialNumberDefinition general{InertialNumberForm::bagnold_phi, 0.55};
  EXPECT_NEAR(velocity_from_inertial_number(inertial_number(u, h, d, gc, general), h, d, gc, general), u, 1e-15);
}

TEST(InertialNumber, BagnoldProfileIntegratedNumericallyGivesTheGeneralForm) {
  // Independent check of docs/inertial_number.md: integrate the shear rate of constant I under
  // lithostatic pressure twice (midpoint rule) and recover I from the depth-averaged velocity.
  const double I = 0.2, phi = 0.58, h = 0.02, d = 1e-3, gc = 9.81 * std::cos(25 * kDeg);
  const int n = 200000;
  double u = 0.0, sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = (i + 0.5) * h / n;
    u += I * std::sqrt(phi * gc * (h - z)) / d * (h / n);  // du/dz = I sqrt(P/rho_p)/d
    sum += u;
  }
  const double u_mean = sum / n;
  EXPECT_NEAR(inertial_number(u_mean, h, d, gc, {InertialNumberForm::bagnold_phi, phi}), I, 1e-4);
}

TEST(Rheology, TableInterpolatesMonotonicallyAndInvertsForUniformFlow) {
  RheologyLaw law;
  std::vector<double> I, mu, phi;
  for (int i = 0; i <= 20; ++i) {
    I.push_back(0.02 * i);
    mu.push_back(friction_mu(0.02 * i, law));
    phi.push_back(volume_fraction_phi(0.02 * i, law));
  }
  const Rheology table = Rheology::from_table(law, I, mu, phi);
  EXPECT_TRUE(table.is_table());
  EXPECT_NEAR(table.mu(0.13), friction_mu(0.13, law), 2e-4);
  EXPECT_NEAR(table.phi(0.13), volume_fraction_phi(0.13, law), 1e-12);
  const auto Iu = table.uniform_flow_inertial_number(19 * kDeg);  // inside the table's range of mu
  ASSERT_TRUE(Iu);
  EXPECT_NEAR(table.mu(*Iu), std::tan(19 * kDeg), 1e-12);
  EXPECT_FALSE(table.covers(0.5));
  EXPECT_DOUBLE_EQ(table.mu(0.5), mu.back());  // constant extrapolation
  EXPECT_FALSE(table.uniform_flow_inertial_number(20 * kDeg));  // tan(20 deg) > mu(0.4), the table's largest
  EXPECT_THROW(Rheology::from_table(law, {0, 0.1, 0.2}, {0.3, 0.2, 0.4}, {0.5, 0.5, 0.5}), InputError);
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("wallforce_test_" + name + ".h5");
}

TEST(RheologyFile, RoundTripOfLawAndTable) {
  RheologyLaw law;
  law.theta_min = 15 * kDeg;
  law.b = 0.7;
  law.friction = FrictionLaw::linear_eq2;
  const auto path = temp_file("rheology");
  write_rheology_file(path, Rheology::from_table(law, {0.0, 0.1, 0.3}, {0.27, 0.34, 0.48}, {0.55, 0.54, 0.51}),
                      make_provenance("test", ""));
  const Rheology r = read_rheology_file(path);
  EXPECT_NEAR(r.law().theta_min, 15 * kDeg, 1e-15);
  EXPECT_EQ(r.law().b, 0.7);
  EXPECT_EQ(r.law().friction, FrictionLaw::linear_eq2);
  ASSERT_TRUE(r.is_table());
  EXPECT_DOUBLE_EQ(r.mu(0.1), 0.34);
  EXPECT_DOUBLE_EQ(r.phi(0.3), 0.51);
}

std::string read_error(const std::filesystem::path& path) {
  try {
    read_rheology_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RheologyFile, BadFilesAreRejectedWithTheReason) {
  const auto wrong_schema = temp_file("wrong_schema");
  {
    Hdf5Writer w(wrong_schema);
    w.set_attribute("/", "schema", "something.else");
    w.commit();
  }
  EXPECT_NE(read_error(wrong_schema).find("is not a wallforce rheology file"), std::string::npos);

  const auto missing = temp_file("missing_attr");
  {
    Hdf5Writer w(missing);
    w.set_attribute("/", "schema", "wallforce.rheology");
    w.set_attribute("/", "schema_version", 1.0);
    w.set_attribute("/law", "theta_min_deg", 14.0);
    w.commit();
  }
  EXPECT_NE(read_error(missing).find("/law/theta_max_deg is missing"), std::string::npos) << read_error(missing);

  const auto with_nan = temp_file("nan");
  {
    Hdf5Writer w(with_nan);
    w.set_attribute("/", "schema", "wallforce.rheology");
    w.set_attribute("/", "schema_version", 1.0);
    for (const char* k : {"theta_min_deg", "theta_max_deg", "b", "I0", "phi_max", "phi_min", "B"})
      w.set_attribute("/law", k, std::string(k) == "theta_max_deg" ? 24.0 : 0.3);
    w.set_attribute("/law", "friction_law", "eq3");
    w.write_dataset("/table/I", std::vector<double>{0.0, 0.1, 0.2}, "1");
    w.write_dataset("/table/mu", std::vector<double>{0.2, std::nan(""), 0.4}, "1");
    w.write_dataset("/table/phi", std::vector<double>{0.5, 0.5, 0.5}, "1");
    w.commit();
  }
  EXPECT_NE(read_error(with_nan).find("non-finite value at row 1"), std::string::npos) << read_error(with_nan);
  EXPECT_NE(read_error(temp_file("does_not_exist")).find("does not exist"), std::string::npos);
}

}  // namespace
}  // namespace wallforce::calib
