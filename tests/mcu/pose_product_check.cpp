#include <array>
#include <cmath>
#include <limits>

#include <birp/pose_product_of_experts.hpp>

#include "checks.hpp"
#include "random_problems.hpp"

namespace birp::mcu {
namespace {

constexpr int T = kPoseTangent;
constexpr int P = 3;  // a hand's start, end and relative frames

template <typename S>
[[nodiscard]] Quaternion<S> yaw(double angle) {
  return Quaternion<S>(Eigen::AngleAxis<S>(S(angle), Vec<S, 3>::UnitZ()));
}

// The iteration's own tolerance bounds what the product can be checked to.
template <typename S>
[[nodiscard]] double converged_within() {
  return 10.0 * static_cast<double>(ManifoldIteration<S>{}.tolerance);
}

// Isotropic experts turned about one axis, across 180 degrees: the product is the
// precision-weighted mean of their angles.
template <typename S>
void check_yaws_across_180_degrees(Checker& checker) {
  const std::array<double, P> angles{2.8, 3.4, 3.2};
  const std::array<double, P> gains{4.0, 2.0, 1.25};  // weight * precision
  std::array<PoseExpert<S>, P> experts;
  double weighted = 0;
  double total = 0;
  for (std::size_t j = 0; j < P; ++j) {
    experts[j].mean.orientation = yaw<S>(angles[j]);
    experts[j].precision *= S(gains[j]);
    weighted += gains[j] * angles[j];
    total += gains[j];
  }
  PoseGaussian<S> product;
  int iterations = 0;
  if (!checker.status("yaws: product",
                      multiply_pose_experts<S, P>(experts, {}, product, &iterations), Status::Ok)) {
    return;
  }
  checker.at_most(
      "yaws: angle error (rad)",
      static_cast<double>(log_at<S>(yaw<S>(weighted / total), product.mean.orientation).norm()),
      converged_within<S>());
  checker.at_most("yaws: updates", iterations, 3);
}

// Disagreeing experts (orientations up to 60 degrees apart, all coordinates correlated): the
// gradient of sum_j w_j |Log_{mu_j}(x)|^2 / 2 at the product, evaluated in double, vanishes; and
// moving the scene by a pose moves the product with it, to round-off.
template <typename S>
void check_general_experts(Checker& checker, testing::Rng& rng) {
  const Quaternion<double> centre = testing::random_quaternion<double>(rng);
  std::array<PoseExpert<S>, P> experts;
  std::array<PoseExpert<S>, P> moved;
  const PoseState<S> scene{testing::random_matrix<S, 3, 1>(rng), testing::random_quaternion<S>(rng),
                           testing::random_matrix<S, 3, 1>(rng)};  // moving, not turning
  for (std::size_t j = 0; j < P; ++j) {
    const Quaternion<double> q =
        centre * quaternion_exp<double>(testing::random_rotation_vector<double>(rng, 0.5));
    experts[j] = {{testing::random_matrix<S, 3, 1>(rng), q.cast<S>(),
                   testing::random_matrix<S, 3, 1>(rng), testing::random_matrix<S, 3, 1>(rng)},
                  testing::random_spd<S, T>(rng, 0.2, 20),
                  testing::uniform<S>(rng, 0.5, 3.0)};
    moved[j] = {pose_to_world(scene, experts[j].mean),
                pose_tangent_to_world(scene, experts[j].precision), experts[j].weight};
  }
  PoseGaussian<S> product;
  PoseGaussian<S> moved_product;
  int iterations = 0;
  if (!checker.status("general: product",
                      multiply_pose_experts<S, P>(experts, {}, product, &iterations), Status::Ok) ||
      !checker.status("general: moved product",
                      multiply_pose_experts<S, P>(moved, {}, moved_product), Status::Ok)) {
    return;
  }
  checker.at_most("general: updates", iterations, 12);

  const auto in_double = [](const PoseState<S>& x) {
    return PoseState<double>{
        x.position.template cast<double>(), x.orientation.template cast<double>(),
        x.linear_velocity.template cast<double>(), x.angular_velocity.template cast<double>()};
  };
  Vec<double, T> gradient = Vec<double, T>::Zero();
  double scale = 0;
  for (const auto& e : experts) {
    const Vec<double, T> r = pose_log<double>(in_double(e.mean), in_double(product.mean));
    Mat<double, T, T> jacobian = Mat<double, T, T>::Identity();
    jacobian.block<3, 3>(kPoseOrientation, kPoseOrientation) =
        right_jacobian_inverse<double>(r.segment<3>(kPoseOrientation));
    const Mat<double, T, T> w = static_cast<double>(e.weight) * e.precision.template cast<double>();
    gradient += jacobian.transpose() * w * r;
    scale += w.norm() * (1 + r.norm());
  }
  checker.at_most("general: relative gradient at the product", gradient.norm() / scale,
                  static_cast<double>(ManifoldIteration<S>{}.tolerance));
  checker.at_most(
      "general: moved product error",
      pose_log<double>(in_double(pose_to_world(scene, product.mean)), in_double(moved_product.mean))
              .norm() /
          (1 +
           static_cast<double>(product.mean.position.norm() + product.mean.linear_velocity.norm())),
      1e3 * static_cast<double>(std::numeric_limits<S>::epsilon()));
}

}  // namespace

template <typename S>
void check_pose_product(Checker& checker) {
  check_yaws_across_180_degrees<S>(checker);
  testing::Rng rng(102);
  for (int trial = 0; trial < 3; ++trial)
    check_general_experts<S>(checker, rng);
}

template void check_pose_product<float>(Checker&);
template void check_pose_product<double>(Checker&);

}  // namespace birp::mcu
