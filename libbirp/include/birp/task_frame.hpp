#pragma once

#include <birp/gaussian.hpp>

namespace birp {

// A task frame {A, b} of one arm, lifted to the position-velocity state xi = [x; xdot] in R^2D:
// A~ = blockdiag(A, A), b~ = [position; velocity]. Fixed frames (start, end, objects) have zero
// velocity; the relative frame carries the other arm's velocity so that it observes relative
// velocity (method.md section 3).
template <typename S, int D>
struct TaskFrame {
  static constexpr int kState = 2 * D;

  Mat<S, D, D> rotation = Mat<S, D, D>::Identity();  // orthonormal
  Vec<S, kState> origin = Vec<S, kState>::Zero();    // [position; velocity]

  static TaskFrame fixed(const Mat<S, D, D>& rotation, const Vec<S, D>& position) {
    TaskFrame frame;
    frame.rotation = rotation;
    frame.origin.template head<D>() = position;
    return frame;
  }
  static TaskFrame at(const Vec<S, D>& position) {
    return fixed(Mat<S, D, D>::Identity(), position);
  }
  static TaskFrame moving(const Mat<S, D, D>& rotation, const Vec<S, kState>& state) {
    TaskFrame frame;
    frame.rotation = rotation;
    frame.origin = state;
    return frame;
  }
};

// Rejects non-finite frames and rotations that are not orthonormal to round-off: the transforms
// below use A^T for A^-1, which is only right for orthonormal A (a defect of Rofunc's code).
template <typename S, int D>
[[nodiscard]] Status validate(const TaskFrame<S, D>& frame) {
  if (!frame.rotation.allFinite() || !frame.origin.allFinite()) return Status::NonFinite;
  const Mat<S, D, D> gram = frame.rotation.transpose() * frame.rotation;
  const S tolerance = S(1e3) * Eigen::NumTraits<S>::epsilon();
  if ((gram - Mat<S, D, D>::Identity()).cwiseAbs().maxCoeff() > tolerance) {
    return Status::InvalidArgument;
  }
  return Status::Ok;
}

// zeta = A~^T (xi - b~): a world state observed in the frame.
template <typename S, int D>
[[nodiscard]] Vec<S, 2 * D> to_frame(const TaskFrame<S, D>& frame, const Vec<S, 2 * D>& world) {
  const Vec<S, 2 * D> offset = world - frame.origin;
  Vec<S, 2 * D> local;
  local.template head<D>() = frame.rotation.transpose() * offset.template head<D>();
  local.template tail<D>() = frame.rotation.transpose() * offset.template tail<D>();
  return local;
}

// A~ v: a state-space direction (a displacement and a velocity) turned into world axes.
template <typename S, int D>
[[nodiscard]] Vec<S, 2 * D> rotate_to_world(const TaskFrame<S, D>& frame,
                                            const Vec<S, 2 * D>& local) {
  Vec<S, 2 * D> world;
  world.template head<D>() = frame.rotation * local.template head<D>();
  world.template tail<D>() = frame.rotation * local.template tail<D>();
  return world;
}

// mu' = A~ mu + b~.
template <typename S, int D>
[[nodiscard]] Vec<S, 2 * D> mean_to_world(const TaskFrame<S, D>& frame,
                                          const Vec<S, 2 * D>& local) {
  return rotate_to_world(frame, local) + frame.origin;
}

// M' = A~ M A~^T, which maps both covariances and (A~ orthonormal) precisions to the world.
template <typename S, int D>
[[nodiscard]] Mat<S, 2 * D, 2 * D> rotate_to_world(const TaskFrame<S, D>& frame,
                                                   const Mat<S, 2 * D, 2 * D>& local) {
  Mat<S, 2 * D, 2 * D> lifted = Mat<S, 2 * D, 2 * D>::Zero();
  lifted.template topLeftCorner<D, D>() = frame.rotation;
  lifted.template bottomRightCorner<D, D>() = frame.rotation;
  Mat<S, 2 * D, 2 * D> world = lifted * local * lifted.transpose();
  symmetrize(world);
  return world;
}

template <typename S, int D>
[[nodiscard]] Gaussian<S, 2 * D> to_world(const TaskFrame<S, D>& frame,
                                          const Gaussian<S, 2 * D>& local) {
  return {mean_to_world(frame, local.mean), rotate_to_world(frame, local.covariance)};
}

}  // namespace birp
