#include <numbers>
#include <offline/pose_motion.hpp>

#include <Eigen/LU>

#include <birp/bounded_precision.hpp>
#include <birp/linear_quadratic_tracker.hpp>
#include <birp/pose_reference.hpp>

namespace birp::offline {

namespace {

// Offline there is time for slow linear convergence: frames far from the demonstrations' (the
// real take's one demonstration with its box moved 11 cm) made the products and their Karcher
// mean take 20 to 40 updates at a few phases; the runtime's default bound is 20.
const ManifoldIteration<double> kGenerationIteration{ManifoldIteration<double>{}.tolerance, 100};

constexpr int kPose = OfflinePoseModel::kPose;
constexpr int kState = kPoseTangent;
using ChartVector = Vec<double, kState>;
using ChartMatrix = Mat<double, kState, kState>;

// d(chart)/d(tangent at x): the identity but for the orientation and its rate, which turn by
// J_r^-1 at x's chart point.
ChartMatrix chart_jacobian(const Vec<double, 3>& u) {
  ChartMatrix j = ChartMatrix::Identity();
  const Mat<double, 3, 3> turn = right_jacobian_inverse<double>(u);
  j.block<3, 3>(kPoseOrientation, kPoseOrientation) = turn;
  j.block<3, 3>(kPoseAngularVelocity, kPoseAngularVelocity) = turn;
  return j;
}

// The chart's limit: Log is continuous only below a half turn from the base.
constexpr double kChartLimit = 0.95 * std::numbers::pi;

}  // namespace

Status track_pose_references(const std::vector<PoseGaussian<double>>& references,
                             const PoseState<double>& start,
                             const TrackingParameters<double>& tracking, double time_step,
                             std::vector<PoseState<double>>& out) {
  const std::size_t steps = references.size();
  if (steps < 2) return Status::InvalidArgument;
  LinearSystem<double, kState, kPose> system;
  if (const Status s = make_double_integrator<double, kPose>(time_step, system); !is_ok(s)) {
    return s;
  }
  const Quaternion<double> base = start.orientation.normalized();
  std::vector<ChartMatrix> precision(steps);
  std::vector<ChartVector> information(steps);
  for (std::size_t t = 0; t < steps; ++t) {
    const PoseGaussian<double>& r = references[t];
    const Vec<double, 3> u = log_at<double>(base, r.mean.orientation);
    if (u.norm() > kChartLimit) return Status::InvalidArgument;
    const ChartMatrix j = chart_jacobian(u);
    ChartVector target = pose_log(PoseState<double>{}, r.mean);
    target.segment<3>(kPoseOrientation) = u;
    target.segment<3>(kPoseAngularVelocity) =
        j.block<3, 3>(kPoseAngularVelocity, kPoseAngularVelocity) * r.mean.angular_velocity;
    ChartMatrix covariance = j * r.covariance * j.transpose();
    symmetrize(covariance);
    if (const Status s = bounded_precision<double, kState>(covariance, tracking.min_precision,
                                                           tracking.max_precision, precision[t]);
        !is_ok(s)) {
      return s;
    }
    information[t] = precision[t] * target;
  }
  const Mat<double, kPose, kPose> control_cost =
      tracking.control_cost * Mat<double, kPose, kPose>::Identity();
  std::vector<TrackerStep<double, kState, kPose>> gains(steps - 1);
  if (const Status s = factorize_tracking<double, kState, kPose>(
          system, control_cost, std::span<const ChartMatrix>(precision), gains);
      !is_ok(s)) {
    return s;
  }
  if (const Status s = update_targets<double, kState, kPose>(
          system, std::span<const ChartVector>(information), gains);
      !is_ok(s)) {
    return s;
  }
  ChartVector x0 = pose_log(PoseState<double>{}, start);
  x0.segment<3>(kPoseOrientation).setZero();
  std::vector<ChartVector> chart(steps);
  if (const Status s = roll_out<double, kState, kPose>(system, x0, gains, chart, {}); !is_ok(s)) {
    return s;
  }
  out.assign(steps, {});
  for (std::size_t t = 0; t < steps; ++t) {
    const Vec<double, 3> u = chart[t].segment<3>(kPoseOrientation);
    if (u.norm() > kChartLimit) return Status::InvalidArgument;
    const Mat<double, 3, 3> turn = right_jacobian_inverse<double>(u);
    out[t] = {chart[t].segment<3>(kPosePosition), exp_at<double>(base, u),
              chart[t].segment<3>(kPoseLinearVelocity),
              turn.inverse() * chart[t].segment<3>(kPoseAngularVelocity)};
  }
  return Status::Ok;
}

Status generate_pose_follower(const OfflinePoseModel& model,
                              const std::vector<PoseState<double>>& frames,
                              const std::vector<PoseState<double>>& leader,
                              const PoseState<double>& start,
                              const TrackingParameters<double>& tracking, double time_step,
                              std::vector<PoseState<double>>& out) {
  if (leader.size() < 2) return Status::InvalidArgument;
  PoseReference<double, kMaxComponents, kMaxFrames> reference;
  if (const Status s = reference.bind(model, frames); !is_ok(s)) return s;
  std::vector<PoseGaussian<double>> references(leader.size());
  for (std::size_t t = 0; t < leader.size(); ++t) {
    PhaseWeights<double, kMaxComponents> w;
    const double phase = static_cast<double>(t) / static_cast<double>(leader.size() - 1);
    if (const Status s = reference.weights_at(phase, w); !is_ok(s)) return s;
    if (const Status s = reference.mean(w, leader[t], kGenerationIteration, references[t]);
        !is_ok(s)) {
      return s;
    }
  }
  return track_pose_references(references, start, tracking, time_step, out);
}

}  // namespace birp::offline
