#include <limits>
#include <utility>

#include <gtest/gtest.h>

#include <birp/linear_algebra.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

template <typename S>
class PositiveDefiniteInverse : public ::testing::Test {};
TYPED_TEST_SUITE(PositiveDefiniteInverse, testing::Scalars);

// Against the double-precision inverse, relative to its size: an inversion's forward error is
// bounded by the condition number times a small multiple of the precision.
TYPED_TEST(PositiveDefiniteInverse, MatchesTheInverseToItsConditioning) {
  using S = TypeParam;
  testing::Rng rng(3);
  for (const double condition : {1.0e1, 1.0e4}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Mat<double, 6, 6> m = testing::random_spd<double, 6>(rng, 1.0 / condition, 1.0);
      const Mat<double, 6, 6> expected = m.inverse();
      Mat<S, 6, 6> inverse;
      ASSERT_EQ((invert_positive_definite<S, 6>(m.cast<S>(), inverse)), Status::Ok);
      EXPECT_LT((inverse.template cast<double>() - expected).norm() / expected.norm(),
                testing::eps_tolerance<S>(60, condition));
      EXPECT_EQ(inverse, inverse.transpose());
    }
  }
}

TEST(PositiveDefiniteInverse, HandlesBadlyScaledDiagonals) {
  const Mat<double, 2, 2> m = Vec<double, 2>(1e8, 1e-8).asDiagonal();
  Mat<double, 2, 2> inverse;
  ASSERT_EQ((invert_positive_definite<double, 2>(m, inverse)), Status::Ok);
  EXPECT_NEAR(inverse(0, 0), 1e-8, 1e-22);
  EXPECT_NEAR(inverse(1, 1), 1e8, 1e-6);
  EXPECT_EQ(inverse(0, 1), 0.0);
}

TEST(PositiveDefiniteInverse, RefusesIndefiniteSingularAndNonFinite) {
  Mat<double, 3, 3> out;
  Mat<double, 3, 3> indefinite = Mat<double, 3, 3>::Identity();
  indefinite(2, 2) = -1e-3;
  EXPECT_EQ((invert_positive_definite<double, 3>(indefinite, out)), Status::NotPositiveDefinite);
  Mat<double, 3, 3> singular;
  singular << 1, 2, 3, 2, 4, 6, 3, 6, 9;
  EXPECT_EQ((invert_positive_definite<double, 3>(singular, out)), Status::NotPositiveDefinite);
  Mat<double, 3, 3> nan = Mat<double, 3, 3>::Identity();
  nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ((invert_positive_definite<double, 3>(nan, out)), Status::NonFinite);
  // Pivots whose inverses overflow: refused (the infinities turn the next pivots into NaN).
  const Mat<double, 3, 3> tiny = 1e-310 * Mat<double, 3, 3>::Identity();
  EXPECT_NE((invert_positive_definite<double, 3>(tiny, out)), Status::Ok);
  const Mat<double, 1, 1> one_tiny = Mat<double, 1, 1>::Constant(1e-310);
  Mat<double, 1, 1> one_out;
  EXPECT_EQ((invert_positive_definite<double, 1>(one_tiny, one_out)), Status::NonFinite);
}

TEST(Cholesky, RefusesIndefiniteSingularAndNonFinite) {
  Cholesky<double, 3> factor;
  Mat<double, 3, 3> indefinite = Mat<double, 3, 3>::Identity();
  indefinite(2, 2) = -1e-3;
  EXPECT_EQ(factor.compute(indefinite), Status::NotPositiveDefinite);
  Mat<double, 3, 3> singular;
  singular << 1, 2, 3, 2, 4, 6, 3, 6, 9;
  EXPECT_EQ(factor.compute(singular), Status::NotPositiveDefinite);
  Mat<double, 3, 3> nan = Mat<double, 3, 3>::Identity();
  nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(factor.compute(nan), Status::NonFinite);
  EXPECT_FALSE(factor.valid());
}

TEST(Cholesky, HandlesBadlyScaledDiagonals) {
  Cholesky<double, 2> factor;
  const Mat<double, 2, 2> m = Vec<double, 2>(1e8, 1e-8).asDiagonal();
  ASSERT_EQ(factor.compute(m), Status::Ok);
  EXPECT_NEAR(factor.solve(Vec<double, 2>(1e8, 1e-8))[1], 1.0, 1e-12);
}

// Symmetric to a tolerance relative to the largest entry; a NaN anywhere (on the diagonal, off
// it, first or last) is never symmetric.
TEST(Symmetry, ToleratesRoundOffAndRefusesAsymmetryAndNaN) {
  Mat<double, 3, 3> m;
  m << 4, 1, 2, 1, 5, 3, 2, 3, 6;
  EXPECT_TRUE((is_symmetric<double, 3>(m)));
  Mat<double, 3, 3> rounded = 1e6 * m;
  rounded(0, 2) += 1e-9;  // within 64 eps of the largest entry (8.5e-8)
  EXPECT_TRUE((is_symmetric<double, 3>(rounded)));
  Mat<double, 3, 3> skewed = m;
  skewed(0, 2) += 1e-6;
  EXPECT_FALSE((is_symmetric<double, 3>(skewed)));
  for (const auto& [i, j] : {std::pair{0, 0}, std::pair{1, 1}, std::pair{0, 1}, std::pair{2, 2}}) {
    Mat<double, 3, 3> bad = m;
    bad(i, j) = std::numeric_limits<double>::quiet_NaN();
    bad(j, i) = bad(i, j);
    EXPECT_FALSE((is_symmetric<double, 3>(bad))) << i << ", " << j;
  }
}

TEST(PositiveSemidefinite, AcceptsSingularRejectsIndefinite) {
  const Mat<double, 2, 2> singular = Vec<double, 2>(1.0, 0.0).asDiagonal();
  EXPECT_EQ((check_psd<double, 2>(singular)), Status::Ok);
  const Mat<double, 2, 2> indefinite = Vec<double, 2>(1.0, -1e-6).asDiagonal();
  EXPECT_EQ((check_psd<double, 2>(indefinite)), Status::NotPositiveDefinite);
  Mat<double, 2, 2> asymmetric = Mat<double, 2, 2>::Identity();
  asymmetric(0, 1) = 0.5;
  EXPECT_EQ((check_psd<double, 2>(asymmetric)), Status::NotPositiveDefinite);
}

}  // namespace
}  // namespace birp
