#include <array>
#include <cmath>
#include <numbers>
#include <offline/pose_fitting.hpp>
#include <offline/pose_motion.hpp>
#include <offline/pose_task_motion.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <random>

#include <gtest/gtest.h>

#include <birp/pose_reference.hpp>

namespace birp::offline {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

Quaterniond yaw(double angle) {
  return Quaterniond(Eigen::AngleAxisd(angle, Vector3d::UnitZ()));
}

double smooth(double s) {  // 0 -> 1 with zero slope at both ends
  return s * s * (3 - 2 * s);
}

double ramp(double s, double from, double to) {
  return smooth(std::clamp((s - from) / (to - from), 0.0, 1.0));
}

// Pouring with the pour defined relative to the cup: the left hand carries the cup from a
// varying start to a varying serving pose, turned by a varying yaw; the right hand brings the
// bottle to a pose fixed in the cup hand's frame (kBottleInCup), getting there at 70 % of the
// motion, tilts it about the cup hand's x axis by kTilt until 85 % and holds it there, pouring.
const Vector3d kBottleInCup(0.0, -0.13, 0.17);
constexpr double kTilt = 1.6;

Quaterniond bottle_in_cup(double s) {
  return Quaterniond(Eigen::AngleAxisd(-kTilt * ramp(s, 0.7, 0.85), Vector3d::UnitX()));
}

DemonstrationSet relative_pouring(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  DemonstrationSet set;
  set.dimension = 3;
  set.has_orientation = true;
  for (int i = 0; i < count; ++i) {
    const Vector3d left_start =
        Vector3d(0.65, 0.22, 0.95) + 0.04 * Vector3d(u(rng), u(rng), u(rng));
    const Vector3d left_end =
        Vector3d(0.82, 0.05, 1.02) + Vector3d(0.05 * u(rng), 0.08 * u(rng), 0.04 * u(rng));
    const Vector3d right_start =
        Vector3d(0.65, -0.25, 1.0) + 0.04 * Vector3d(u(rng), u(rng), u(rng));
    const double cup_yaw = 0.6 * u(rng);
    const Quaterniond bottle_start = yaw(0.3 * u(rng));
    Demonstration demo;
    demo.id = i;
    const int n = 301;
    demo.arm[0].position.resize(3, n);
    demo.arm[1].position.resize(3, n);
    for (int t = 0; t < n; ++t) {
      const double s = static_cast<double>(t) / (n - 1);
      demo.time.push_back(3.0 * s);
      const Vector3d cup = left_start + smooth(s) * (left_end - left_start);
      const Quaterniond cup_q = yaw(cup_yaw);
      const double follow = ramp(s, 0.0, 0.7);
      const Vector3d target = cup + cup_q * kBottleInCup;
      demo.arm[0].position.col(t) = cup;
      demo.arm[0].orientation.push_back(cup_q);
      demo.arm[1].position.col(t) = (1 - follow) * right_start + follow * target;
      demo.arm[1].orientation.push_back(bottle_start.slerp(follow, cup_q * bottle_in_cup(s)));
    }
    set.demos.push_back(std::move(demo));
  }
  validate(set);
  return set;
}

double angle_between(const Quaterniond& a, const Quaterniond& b) {
  return log_at<double>(a, b).norm();
}

// The follower's (the bottle hand's) pose model fitted on the pouring demonstrations, bound to
// demonstration 0's frames.
struct FittedFollower {
  OfflinePoseModel model;
  std::vector<PoseState<double>> frames;
  PoseState<double> start;
  double time_step = 0;
};

FittedFollower fit_follower(const std::string& follower_frames) {
  const DemonstrationSet demos = relative_pouring(8, 7);
  const FrameLayout layout = make_frame_layout("start,end", follower_frames, "", Coordination::None,
                                               kDefaultSigmaRepr, demos);
  FitOptions options;
  options.em.components = 5;
  FittedFollower out;
  EmReport report;
  EXPECT_EQ(fit_pose_model(demos, layout, Arm::Right, options, out.model, report), Status::Ok);
  const PhaseSamples samples = resample_demonstrations(demos, options.samples);
  EXPECT_EQ(task_pose_frames(demonstration_task(demos, 0, layout.objects), Arm::Right, out.model,
                             out.frames),
            Status::Ok);
  out.start = hand_state(samples, 0, Arm::Right, 0);
  out.time_step = samples.mean_duration / (options.samples - 1);
  return out;
}

// A situation the demonstrations never showed: the cup served 14 cm further and turned by 90
// degrees about the vertical.
const PoseState<double> kServedCup{Vector3d(0.82 + 0.14, 0.05, 1.02), yaw(std::numbers::pi / 2)};

// The bottle hand seen from the cup hand, against the demonstrated relative pose at `phase`.
struct Served {
  double position_error = 0;     // m, against kBottleInCup
  double orientation_error = 0;  // rad, against bottle_in_cup(s)
};

Served seen_from(const PoseState<double>& cup, const PoseState<double>& bottle, double phase) {
  const PoseState<double> seen = pose_to_frame(cup, bottle);
  return {(seen.position - kBottleInCup).norm(),
          angle_between(seen.orientation, bottle_in_cup(phase))};
}

// The reference pose with the cup already where it is served.
Served serve(const std::string& follower_frames, double phase) {
  const FittedFollower follower = fit_follower(follower_frames);
  PoseReference<double, kMaxComponents, kMaxFrames> reference;
  EXPECT_EQ(reference.bind(follower.model, follower.frames), Status::Ok);
  PhaseWeights<double, kMaxComponents> w;
  EXPECT_EQ(reference.weights_at(phase, w), Status::Ok);
  PoseGaussian<double> bottle;
  EXPECT_EQ(reference.mean(w, kServedCup, {}, bottle), Status::Ok);
  return seen_from(kServedCup, bottle.mean, phase);
}

// The tracked motion behind a cup carried there: from demonstration 0's start, yawing by 90
// degrees and moving to kServedCup over the first 70 %, then held.
Served pour(const std::string& follower_frames, double phase) {
  const FittedFollower follower = fit_follower(follower_frames);
  const int steps = kDefaultPhaseSamples;
  const Vector3d from(0.65, 0.22, 0.95);
  std::vector<PoseState<double>> cup(steps);
  for (int t = 0; t < steps; ++t) {
    const double s = static_cast<double>(t) / (steps - 1);
    const double a = ramp(s, 0.0, 0.7);
    cup[static_cast<std::size_t>(t)] = {from + a * (kServedCup.position - from),
                                        yaw(a * std::numbers::pi / 2)};
  }
  Eigen::MatrixXd positions(3, steps);  // the rates as resampling takes them
  std::vector<Quaterniond> orientations;
  for (const PoseState<double>& c : cup) {
    positions.col(static_cast<Eigen::Index>(orientations.size())) = c.position;
    orientations.push_back(c.orientation);
  }
  const Eigen::MatrixXd states = states_from_positions(positions, follower.time_step);
  const Eigen::MatrixXd rates = angular_velocities(orientations, follower.time_step);
  for (Eigen::Index t = 0; t < steps; ++t) {
    cup[static_cast<std::size_t>(t)].linear_velocity = states.col(t).tail<3>();
    cup[static_cast<std::size_t>(t)].angular_velocity = rates.col(t);
  }
  std::vector<PoseState<double>> bottle;
  EXPECT_EQ(
      generate_pose_follower(follower.model, follower.frames, cup, follower.start,
                             TrackingParameters<double>{kDefaultControlCost, 0.0,
                                                        kDefaultMinPrecision, kDefaultMaxPrecision},
                             follower.time_step, bottle),
      Status::Ok);
  if (bottle.size() != cup.size()) return {1e9, 1e9};
  const auto t = static_cast<std::size_t>(std::lround(phase * (steps - 1)));
  return seen_from(cup[t], bottle[t], phase);
}

// With the relative frame within the bounds (m, degrees), without it far off (more than 10 cm
// and 45 degrees); the four errors are recorded in the test's XML report.
void expect_pours(const Served& with, const Served& without, double metres, double degrees) {
  constexpr double kDegree = std::numbers::pi / 180;
  ::testing::Test::RecordProperty("relative_position_error_m", std::to_string(with.position_error));
  ::testing::Test::RecordProperty("relative_orientation_error_deg",
                                  std::to_string(with.orientation_error / kDegree));
  ::testing::Test::RecordProperty("none_position_error_m", std::to_string(without.position_error));
  ::testing::Test::RecordProperty("none_orientation_error_deg",
                                  std::to_string(without.orientation_error / kDegree));
  EXPECT_LT(with.position_error, metres);
  EXPECT_LT(with.orientation_error, degrees * kDegree);
  EXPECT_GT(without.position_error, 0.1);
  EXPECT_GT(without.orientation_error, 45 * kDegree);
}

// The reference: with the relative frame the bottle's pose relative to the cup while pouring is
// the demonstrated one (measured: 1.4 mm, 0.2 degrees; the bounds, 3 mm and 1 degree, leave
// room for round-off only); without it (start and end frames, method `none`) the bottle stays
// where the demonstrations poured (0.33 m and 75 degrees off).
TEST(PoseFitting, TheBottleTiltsIntoTheTurnedCup) {
  constexpr double kPouring = 0.95;
  const Served with = serve("start,relative", kPouring);
  const Served without = serve("start,end", kPouring);
  expect_pours(with, without, 0.003, 1.0);
}

// Issue 10's acceptance for the turned cup, on the motion LQT tracks behind a cup carried there
// (the double integrator in the start orientation's chart, pose_motion.hpp): within 1 cm and 3
// degrees of the demonstrated pose relative to the cup (measured: 8.4 mm, 0.3 degrees, most of it
// the tracker still catching up after the cup's turn); `none` 0.34 m and 76 degrees off.
TEST(PoseFitting, TheTrackedBottlePoursIntoTheTurnedCup) {
  constexpr double kPouring = 0.95;
  const Served with = pour("start,relative", kPouring);
  const Served without = pour("start,end", kPouring);
  expect_pours(with, without, 0.01, 3.0);
}

// In the relative frame the bottle's observed pose after 70 % of the motion is the one it was
// placed at, in every demonstration, and the orientation EM sees is that pose's.
TEST(PoseFitting, ObservesTheHandInEachFrame) {
  const DemonstrationSet demos = relative_pouring(3, 8);
  const FrameLayout layout = make_frame_layout("start,end", "start,relative", "",
                                               Coordination::None, kDefaultSigmaRepr, demos);
  const PhaseSamples samples = resample_demonstrations(demos, 61);
  std::vector<Eigen::MatrixXd> data;
  OrientationData orientation;
  ASSERT_EQ(pose_frame_observations(demos, samples, layout, Arm::Right, data, orientation),
            Status::Ok);
  ASSERT_EQ(data.size(), 2U);
  ASSERT_EQ(data[1].cols(), 3 * 61);
  EXPECT_EQ(orientation.row, 1 + kPoseOrientation);
  for (Eigen::Index c = 0; c < data[1].cols(); ++c) {
    const double s = data[1](0, c);
    if (s < 0.71) continue;
    EXPECT_LT((data[1].col(c).segment<3>(1) - kBottleInCup).norm(), 1e-9) << c;
    EXPECT_LT(angle_between(orientation.samples[1][static_cast<std::size_t>(c)], bottle_in_cup(s)),
              1e-9)
        << c;
  }
  // At the start, the start frame sees the hand at its origin.
  EXPECT_LT(data[0].col(0).segment<3>(1).norm(), 1e-12);
  EXPECT_EQ(pose_frame_observations(demos, resample_demonstrations(bezier_demonstrations(3), 61),
                                    layout, Arm::Right, data, orientation),
            Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::offline
