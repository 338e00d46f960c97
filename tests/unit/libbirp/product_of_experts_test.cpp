#include <array>
#include <vector>

#include <gtest/gtest.h>

#include <birp/product_of_experts.hpp>

#include "../../support/random_problems.hpp"
#include "scalar_types.hpp"

namespace birp {
namespace {

constexpr int N = 6;  // a 3-D position-velocity state
constexpr int P = 8;

template <typename S>
std::vector<Expert<S, N>> random_experts(testing::Rng& rng, int count) {
  std::vector<Expert<S, N>> experts;
  for (int j = 0; j < count; ++j) {
    experts.push_back({testing::random_matrix<S, N, 1>(rng),
                       testing::random_spd<S, N>(rng, 0.1, 10),
                       testing::uniform<S>(rng, 0.5, 3.0)});
  }
  return experts;
}

template <typename S>
class ProductOfExpertsTest : public ::testing::Test {};
TYPED_TEST_SUITE(ProductOfExpertsTest, testing::Scalars);

// Sigma = (sum_j w_j Sigma_j^-1)^-1, mu = Sigma sum_j w_j Sigma_j^-1 mu_j, with explicit inverses
// in double precision (the oracle may invert; the library may not).
TYPED_TEST(ProductOfExpertsTest, MatchesTheClosedForm) {
  using S = TypeParam;
  testing::Rng rng(5);
  for (int trial = 0; trial < 30; ++trial) {
    const auto experts = random_experts<S>(rng, 1 + trial % 4);
    Mat<double, N, N> precision = Mat<double, N, N>::Zero();
    Vec<double, N> information = Vec<double, N>::Zero();
    for (const auto& e : experts) {
      const Mat<double, N, N> covariance = e.precision.template cast<double>().inverse();
      precision += static_cast<double>(e.weight) * covariance.inverse();
      information +=
          static_cast<double>(e.weight) * covariance.inverse() * e.mean.template cast<double>();
    }
    const Mat<double, N, N> covariance = precision.inverse();
    const Vec<double, N> mean = covariance * information;
    Gaussian<S, N> product;
    ASSERT_EQ((multiply_experts<S, N, P>(experts, product)), Status::Ok);
    EXPECT_LT((product.mean.template cast<double>() - mean).norm(), testing::eps_tolerance<S>(1e4));
    EXPECT_LT((product.covariance.template cast<double>() - covariance).norm(),
              testing::eps_tolerance<S>(1e4));
  }
}

// Multiplying in one expert after another gives the product of all at once (associativity).
TYPED_TEST(ProductOfExpertsTest, EqualsSequentialPairwiseProducts) {
  using S = TypeParam;
  testing::Rng rng(6);
  for (int trial = 0; trial < 20; ++trial) {
    auto experts = random_experts<S>(rng, 4);
    for (auto& e : experts)
      e.weight = S(1);
    Gaussian<S, N> all;
    ASSERT_EQ((multiply_experts<S, N, P>(experts, all)), Status::Ok);
    Gaussian<S, N> running{experts[0].mean, experts[0].precision.inverse()};
    for (std::size_t j = 1; j < experts.size(); ++j) {
      Cholesky<S, N> factor;
      ASSERT_EQ(factor.compute(running.covariance), Status::Ok);
      const std::array<Expert<S, N>, 2> pair{Expert<S, N>{running.mean, factor.inverse(), S(1)},
                                             experts[j]};
      ASSERT_EQ((multiply_experts<S, N, P>(pair, running)), Status::Ok);
    }
    EXPECT_LT((running.mean - all.mean).norm(), testing::eps_tolerance<S>(1e4));
    EXPECT_LT((running.covariance - all.covariance).norm(), testing::eps_tolerance<S>(1e4));
  }
}

// The paper's [N(mu, Sigma)]^w for integer w is the expert multiplied in w times (what Rofunc
// does with its fixed 7).
TYPED_TEST(ProductOfExpertsTest, IntegerWeightEqualsRepeatedExpert) {
  using S = TypeParam;
  testing::Rng rng(7);
  for (const int w : {1, 2, 3, 7}) {
    const auto base = random_experts<S>(rng, 2);
    std::vector<Expert<S, N>> weighted = base;
    weighted[0].weight = S(1);
    weighted[1].weight = static_cast<S>(w);
    std::vector<Expert<S, N>> repeated{base[0]};
    repeated[0].weight = S(1);
    for (int i = 0; i < w; ++i)
      repeated.push_back({base[1].mean, base[1].precision, S(1)});
    Gaussian<S, N> a;
    Gaussian<S, N> b;
    ASSERT_EQ((multiply_experts<S, N, P>(weighted, a)), Status::Ok);
    ASSERT_EQ((multiply_experts<S, N, P>(repeated, b)), Status::Ok);
    EXPECT_LT((a.mean - b.mean).norm(), testing::eps_tolerance<S>(1e3));
    EXPECT_LT((a.covariance - b.covariance).norm(), testing::eps_tolerance<S>(1e3));
  }
}

// The cached quadratic part with new means equals a fresh product.
TYPED_TEST(ProductOfExpertsTest, CachedPrecisionsWithNewMeansEqualAFreshProduct) {
  using S = TypeParam;
  testing::Rng rng(8);
  auto experts = random_experts<S>(rng, 3);
  std::array<Mat<S, N, N>, 3> precisions;
  std::array<S, 3> weights{};
  for (std::size_t j = 0; j < 3; ++j) {
    precisions[j] = experts[j].precision;
    weights[j] = experts[j].weight;
  }
  ProductOfExperts<S, N, 3> cached;
  ASSERT_EQ(cached.set_precisions(precisions, weights), Status::Ok);
  for (int trial = 0; trial < 10; ++trial) {
    std::array<Vec<S, N>, 3> means;
    for (std::size_t j = 0; j < 3; ++j) {
      means[j] = testing::random_matrix<S, N, 1>(rng);
      experts[j].mean = means[j];
    }
    Vec<S, N> mean = Vec<S, N>::Zero();
    ASSERT_EQ(cached.mean(means, mean), Status::Ok);
    Gaussian<S, N> fresh;
    ASSERT_EQ((multiply_experts<S, N, P>(experts, fresh)), Status::Ok);
    EXPECT_LT((mean - fresh.mean).norm(), testing::eps_tolerance<S>(1e3));
  }
}

TEST(ProductOfExperts, RejectsBadExperts) {
  testing::Rng rng(9);
  auto experts = random_experts<double>(rng, 2);
  Gaussian<double, N> out;
  auto bad = experts;
  bad[0].mean[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ((multiply_experts<double, N, P>(bad, out)), Status::NonFinite);
  bad = experts;
  bad[1].weight = -1.0;
  EXPECT_EQ((multiply_experts<double, N, P>(bad, out)), Status::InvalidArgument);
  bad = experts;
  for (auto& e : bad)
    e.precision = -e.precision;
  EXPECT_EQ((multiply_experts<double, N, P>(bad, out)), Status::NotPositiveDefinite);
  bad = experts;
  bad[0].precision(0, 1) += 1.0;  // asymmetric
  EXPECT_EQ((multiply_experts<double, N, P>(bad, out)), Status::NotPositiveDefinite);
  EXPECT_EQ((multiply_experts<double, N, 1>(experts, out)), Status::CapacityExceeded);
  EXPECT_EQ((multiply_experts<double, N, P>(std::span<const Expert<double, N>>{}, out)),
            Status::InvalidArgument);
  EXPECT_TRUE(out.mean.allFinite());
}

TEST(ProductOfExperts, MeanBeforePrecisionsIsRefused) {
  ProductOfExperts<double, N, 2> product;
  const std::array<Vec<double, N>, 2> means{Vec<double, N>::Zero(), Vec<double, N>::Zero()};
  Vec<double, N> mean;
  EXPECT_EQ(product.mean(means, mean), Status::InvalidArgument);
}

}  // namespace
}  // namespace birp
