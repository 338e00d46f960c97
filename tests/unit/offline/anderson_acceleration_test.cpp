#include <offline/anderson_acceleration.hpp>

#include <gtest/gtest.h>

namespace birp::offline {
namespace {

// x <- M x + c with M's spectral radius 0.99: the plain iteration needs about 1 700 steps to
// 1e-9; with memory above the dimension, Anderson acceleration is GMRES on (I - M) x = c and
// reaches the fixed point in about the dimension's number of steps (10 for 6 here: round-off).
TEST(AndersonAcceleration, SolvesAnAffineFixedPointInAboutItsDimensionOfSteps) {
  constexpr Eigen::Index n = 6;
  const Eigen::MatrixXd q = Eigen::MatrixXd::Random(n, n).householderQr().householderQ();
  Eigen::VectorXd rates(n);
  rates << 0.99, 0.9, -0.5, 0.3, 0.95, -0.97;
  const Eigen::MatrixXd m = q * rates.asDiagonal() * q.transpose();
  const Eigen::VectorXd c = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const Eigen::VectorXd fixed_point = (Eigen::MatrixXd::Identity(n, n) - m).lu().solve(c);
  const auto steps_to = [&](std::size_t memory, double tolerance) {
    AndersonAcceleration acceleration(memory);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    for (int k = 1; k <= 5000; ++k) {
      const Eigen::VectorXd f = m * x + c;
      if ((f - x).norm() <= tolerance) {
        EXPECT_LT((f - fixed_point).norm(), 1e3 * tolerance);
        return k;
      }
      x = acceleration.next(x, f);
    }
    return -1;
  };
  const int plain = steps_to(0, 1e-9);
  const int accelerated = steps_to(10, 1e-9);
  EXPECT_GT(plain, 1000);
  EXPECT_GT(accelerated, 0);
  EXPECT_LE(accelerated, 2 * static_cast<int>(n));
  EXPECT_LT(steps_to(2, 1e-9), plain / 2);  // a short memory still helps
}

}  // namespace
}  // namespace birp::offline
