// Floquet multipliers from Jacobians with known spectra, and the neutral directions set apart.

#include "analysis/floquet.hpp"

#include <gtest/gtest.h>

#include "analysis/fixed_point.hpp"
#include "known_maps.hpp"

namespace pdw {
namespace {

// Eigenvalues 0.5, -0.3 and 0.2 +- 0.6i (modulus 0.632), hidden by a change of basis.
Eigen::MatrixXd KnownSpectrum() {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(4, 4);
  b(0, 0) = 0.5;
  b(1, 1) = -0.3;
  b.block<2, 2>(2, 2) << 0.2, -0.6, 0.6, 0.2;
  Eigen::MatrixXd p(4, 4);
  p << 1, 0.2, 0, 0.1, 0.3, 1, 0.2, 0, 0, 0.1, 1, 0.3, 0.2, 0, 0.1, 1;
  return known::Similar(b, p);
}

TEST(Floquet, LinearMapMultipliersAreItsEigenvaluesSortedByModulus) {
  const Eigen::Vector4d center(0.3, -1.2, 2.0, 0.7);
  const FixedPoint f = FindFixedPoint(known::LinearMap(KnownSpectrum(), center), Eigen::Vector4d::Zero(), {});
  ASSERT_TRUE(f.converged);
  const Floquet q = FloquetMultipliers(f.jacobian);
  ASSERT_EQ(q.multipliers.size(), 4u);
  // Exact to 1e-8 (observed 1.1e-11): central differences of a linear map err only by rounding.
  const std::complex<double> expected[] = {{0.2, 0.6}, {0.2, -0.6}, {0.5, 0}, {-0.3, 0}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(q.multipliers[i].real(), expected[i].real(), 1e-8) << i;
    EXPECT_NEAR(q.multipliers[i].imag(), expected[i].imag(), 1e-8) << i;
  }
  EXPECT_NEAR(q.max_abs, std::sqrt(0.4), 1e-8);
  EXPECT_TRUE(q.stable);
  EXPECT_TRUE(q.neutral.empty());
}

TEST(Floquet, OneMultiplierOutsideTheCircleMakesTheOrbitUnstable) {
  // Replace the -0.3 by -1.05: a flip-unstable orbit.
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(3, 3);
  b.diagonal() << 0.9, -1.05, 0.1;
  Eigen::MatrixXd p(3, 3);
  p << 1, 0.5, 0, 0, 1, 0.5, 0.5, 0, 1;
  const Floquet q = FloquetMultipliers(known::Similar(b, p));
  EXPECT_FALSE(q.stable);
  EXPECT_NEAR(q.max_abs, 1.05, 1e-12);
  EXPECT_NEAR(q.multipliers.front().real(), -1.05, 1e-12);
  EXPECT_EQ(q.multipliers.front().imag(), 0);
}

// A map with a symmetry (multiplier 1 along (1, 1, 0)) and a coordinate it forgets (x3: column 3
// of the Jacobian is zero, multiplier 0), and one genuine multiplier 0.4.
struct NeutralMap {
  Eigen::MatrixXd a;
  Eigen::Vector3d center{0.5, 0.2, -0.3};
  Eigen::Vector3d symmetry{1, 1, 0};
  NeutralMap() {
    Eigen::MatrixXd p(3, 3);
    p << 1, 1, 0, 1, -1, 0, 0, 0.5, 1;  // columns: the symmetry, the 0.4 mode, e3
    a = known::Similar(Eigen::Vector3d(1, 0.4, 0).asDiagonal(), p);
  }
  std::vector<NeutralDirection> Declared() const {
    return {{"symmetry", symmetry, 1}, {"forgotten", CoordinateDirection(3, 2), 0}};
  }
};

TEST(Floquet, DeclaredNeutralDirectionsAreSetApartAndMeasured) {
  const NeutralMap m;
  ASSERT_LT(m.a.col(2).norm(), 1e-15);  // the map does forget x3
  const Eigen::Vector3d guess(2, -1, 4);
  const FixedPoint f = FindFixedPoint(known::LinearMap(m.a, m.center), guess, {});
  ASSERT_TRUE(f.converged) << f.failure;
  const Floquet q = FloquetMultipliers(f.jacobian, m.Declared());
  ASSERT_EQ(q.multipliers.size(), 1u);
  EXPECT_NEAR(q.multipliers[0].real(), 0.4, 1e-8);  // observed 9e-13
  EXPECT_TRUE(q.stable);
  ASSERT_EQ(q.neutral.size(), 2u);
  EXPECT_EQ(q.neutral[0].name, "symmetry");
  EXPECT_NEAR(q.neutral[0].measured, 1, 1e-8);
  EXPECT_NEAR(q.neutral[1].measured, 0, 1e-8);
  EXPECT_EQ(q.neutral[1].declared, 0);
  EXPECT_LT(q.neutral[0].invariance_error, 1e-8);
  EXPECT_LT(q.neutral[1].invariance_error, 1e-8);

  // Undeclared, the symmetry's 1 is the largest multiplier and stability is a coin toss on rounding
  // (observed max_abs 0.99999999999542: "stable").
  const Floquet raw = FloquetMultipliers(f.jacobian);
  ASSERT_EQ(raw.multipliers.size(), 3u);
  EXPECT_NEAR(raw.max_abs, 1, 1e-8);
  EXPECT_NEAR(std::abs(raw.multipliers[2]), 0, 1e-8);
}

TEST(Floquet, NewtonOnASymmetricMapStepsToTheNearestFixedPoint) {
  // The fixed points form the line center + t (1, 1, 0). DF - I is singular along it; the minimal-
  // norm step lands on the orthogonal projection of the guess onto that line (an LU solve would
  // wander along it by rounding / 1e-16).
  const NeutralMap m;
  const Eigen::Vector3d guess(2, -1, 4);
  const FixedPoint f = FindFixedPoint(known::LinearMap(m.a, m.center), guess, {});
  ASSERT_TRUE(f.converged) << f.failure;
  const Eigen::Vector3d u = m.symmetry.normalized();
  const Eigen::Vector3d nearest = m.center + u * u.dot(guess - m.center);
  EXPECT_LT((f.state - nearest).norm(), 2e-10) << f.state.transpose() << " vs " << nearest.transpose();
}

TEST(Floquet, AWrongDeclarationShowsAsInvarianceError) {
  const NeutralMap m;
  const Floquet q = FloquetMultipliers(m.a, {{"not_neutral", Eigen::Vector3d(1, 0, 0), 1}});
  ASSERT_EQ(q.neutral.size(), 1u);
  EXPECT_GT(q.neutral[0].invariance_error, 0.1);
}

TEST(Floquet, RimlessWheelMultiplierIsEtaSquaredOnceTheForgottenRateIsSetApart) {
  const known::RimlessWheel w;
  const FixedPoint f = FindFixedPoint(w.Map(), Eigen::Vector2d(2.0, 0), {});
  ASSERT_TRUE(f.converged);
  const Floquet q = FloquetMultipliers(f.jacobian, {{"omega_before_impact", CoordinateDirection(2, 1), 0}});
  ASSERT_EQ(q.multipliers.size(), 1u);
  // For rho = 0 this is McGeer's cos^2(2 alpha); with the hub's inertia, eta^2 (observed error 1e-12).
  EXPECT_NEAR(q.multipliers[0].real(), w.Multiplier(), 1e-10);
  EXPECT_NEAR(q.neutral[0].measured, 0, 1e-8);
  known::RimlessWheel point_mass = w;
  point_mass.rho = 0;
  EXPECT_NEAR(point_mass.Multiplier(), std::pow(std::cos(2 * point_mass.Alpha()), 2), 1e-15);
}

TEST(Floquet, RejectsBadDeclarations) {
  const Eigen::MatrixXd j = Eigen::MatrixXd::Identity(2, 2) * 0.5;
  EXPECT_THROW(FloquetMultipliers(j, {{"short", Eigen::VectorXd::Ones(1), 1}}), std::invalid_argument);
  EXPECT_THROW(FloquetMultipliers(j, {{"zero", Eigen::Vector2d::Zero(), 1}}), std::invalid_argument);
  try {
    FloquetMultipliers(j, {{"a", Eigen::Vector2d(1, 1), 1}, {"b", Eigen::Vector2d(2, 2), 1}});
    ADD_FAILURE() << "dependent directions accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'b' depends linearly"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pdw
