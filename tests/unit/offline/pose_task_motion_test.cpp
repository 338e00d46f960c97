#include <cmath>
#include <cstdio>
#include <offline/fitted_model.hpp>
#include <offline/frame_layout.hpp>
#include <offline/pose_task_motion.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <string>

#include <gtest/gtest.h>

#include <birp/unit_quaternion.hpp>

namespace birp::offline {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// A rigid motion of the whole scene: x -> R x + t, q -> R q.
struct SceneMotion {
  Quaterniond rotation;
  Vector3d translation;

  [[nodiscard]] Vector3d operator()(const Vector3d& x) const { return rotation * x + translation; }
  [[nodiscard]] Quaterniond operator()(const Quaterniond& q) const { return rotation * q; }

  void move(BodyTrack& track) const {
    for (Eigen::Index t = 0; t < track.position.cols(); ++t)
      track.position.col(t) = (*this)(Vector3d(track.position.col(t)));
    for (Quaterniond& q : track.orientation)
      q = (*this)(q);
  }
  [[nodiscard]] DemonstrationSet operator()(DemonstrationSet set) const {
    for (Demonstration& demo : set.demos) {
      for (BodyTrack& arm : demo.arm)
        move(arm);
      for (BodyTrack& object : demo.objects)
        move(object);
    }
    return set;
  }
  [[nodiscard]] Task operator()(Task task) const {
    for (std::size_t h = 0; h < 2; ++h) {
      task.start[h] = (*this)(Vector3d(task.start[h]));
      task.end[h] = (*this)(Vector3d(task.end[h]));
      task.start_orientation[h] = (*this)(task.start_orientation[h]);
      task.end_orientation[h] = (*this)(task.end_orientation[h]);
    }
    for (TaskObject& object : task.objects) {
      object.position = (*this)(Vector3d(object.position));
      object.orientation = (*this)(object.orientation);
    }
    return task;
  }
};

std::string format_error(double e) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", e);
  return text;
}

const SceneMotion kTurnedScene{
    Quaterniond(Eigen::AngleAxisd(2.2, Vector3d(0.3, -0.5, 0.8).normalized())),
    Vector3d(-0.4, 1.3, 0.25)};

FrameLayout pouring_layout(const DemonstrationSet& demos) {
  return make_frame_layout("start,end,cup", "start,end,relative,cup", "",
                           Coordination::Representation, kDefaultSigmaRepr, demos);
}

std::unique_ptr<FittedPoseModel> fit(const DemonstrationSet& demos) {
  FitOptions options;
  options.em.components = 4;
  options.samples = 60;
  auto fitted = std::make_unique<FittedPoseModel>();
  EXPECT_EQ(fit_validated_pose_model(demos, pouring_layout(demos), options, *fitted), Status::Ok);
  return fitted;
}

// A task the demonstrations did not show: the mean task with the cup moved and turned.
Task new_task(const DemonstrationSet& demos) {
  Task task = mean_task(demos, pouring_layout(demos).objects);
  const Quaterniond turn(Eigen::AngleAxisd(0.5, Vector3d::UnitZ()));
  task.start[0] += Vector3d(0.05, -0.04, 0.02);
  task.start_orientation[0] = turn * task.start_orientation[0];
  task.objects[0].position += Vector3d(0.05, -0.04, 0.02);
  task.objects[0].orientation = turn * task.objects[0].orientation;
  return task;
}

// Issue 10's acceptance: rotating and translating demonstrations and task together rotates and
// translates the generated poses with them, to round-off (1e-13 here; the frames see the same local
// data, so EM fits the same model, and the tracking is isotropic). In every mode a pose model has.
TEST(PoseTaskMotion, MovesWithTheWholeScene) {
  const DemonstrationSet demos = pouring_demonstrations(5, 3);
  const DemonstrationSet moved_demos = kTurnedScene(demos);
  const auto model = fit(demos);
  const auto moved_model = fit(moved_demos);
  const Task task = new_task(demos);
  const Task moved_task = kTurnedScene(task);
  for (const GenerationMode mode :
       {GenerationMode::Independent, GenerationMode::LeaderFollower, GenerationMode::Synergistic}) {
    SCOPED_TRACE(to_string(mode));
    GenerationOptions options;
    options.mode = mode;
    GeneratedPoseMotion motion;
    GeneratedPoseMotion moved;
    ASSERT_EQ(generate_pose_motion(model->model, task, options, nullptr, motion), Status::Ok);
    ASSERT_EQ(generate_pose_motion(moved_model->model, moved_task, options, nullptr, moved),
              Status::Ok);
    ASSERT_EQ(motion.states[1].size(), moved.states[1].size());
    double position_error = 0.0;
    double orientation_error = 0.0;
    for (std::size_t h = 0; h < 2; ++h) {
      for (std::size_t t = 0; t < motion.states[h].size(); ++t) {
        const PoseState<double>& a = motion.states[h][t];
        const PoseState<double>& b = moved.states[h][t];
        position_error = std::max(position_error, (kTurnedScene(a.position) - b.position).norm());
        orientation_error = std::max(
            orientation_error, log_at<double>(kTurnedScene(a.orientation), b.orientation).norm());
      }
    }
    EXPECT_LT(position_error, 1e-9);
    EXPECT_LT(orientation_error, 1e-9);
    RecordProperty(std::string("position_error_m_") + to_string(mode),
                   format_error(position_error));
    RecordProperty(std::string("orientation_error_rad_") + to_string(mode),
                   format_error(orientation_error));
    EXPECT_TRUE(motion.converged);
    EXPECT_TRUE(moved.converged);
    // And the motion does go somewhere: the bottle hand tilts by more than a radian.
    const auto& bottle = motion.states[1];
    EXPECT_GT(log_at<double>(bottle.front().orientation, bottle.back().orientation).norm(), 1.0);
  }
}

// One small model for the tests below: fitting is the slow part.
struct SmallPouring {
  DemonstrationSet demos = pouring_demonstrations(4, 5);
  std::unique_ptr<FittedPoseModel> model = fit(demos);
};
const SmallPouring& small_pouring() {
  static const SmallPouring shared;
  return shared;
}

TEST(PoseTaskMotion, DropsTheRelativeFrameForIndependentMotion) {
  const DemonstrationSet& demos = small_pouring().demos;
  const auto& model = small_pouring().model;
  const OfflinePoseModel& bottle = model->model.of(Arm::Right);
  const OfflinePoseModel alone = without_relative_frame(bottle);
  ASSERT_EQ(alone.chart.frames, bottle.chart.frames - 1);
  EXPECT_FALSE(alone.chart.has_frame(FrameKind::Relative));
  // The cup frame moved from slot 3 to slot 2, with its conditionals and bases.
  EXPECT_EQ(alone.chart.frame[2].kind, FrameKind::Object);
  for (std::size_t k = 0; k < bottle.chart.components; ++k) {
    EXPECT_EQ(alone.chart.component[k].in_frame[2].offset,
              bottle.chart.component[k].in_frame[3].offset);
    EXPECT_TRUE(alone.base[k][2].coeffs() == bottle.base[k][3].coeffs());
  }
  std::vector<PoseState<double>> frames;
  const Task task = mean_task(demos, pouring_layout(demos).objects);
  ASSERT_EQ(task_pose_frames(task, Arm::Right, alone, frames), Status::Ok);
  EXPECT_EQ(frames[1].position, task.end[1]);
  EXPECT_TRUE(frames[1].orientation.coeffs() == task.end_orientation[1].coeffs());
  EXPECT_EQ(frames[2].position, task.objects[0].position);
}

// The synergistic sweeps stop at the cap, and say so.
TEST(PoseTaskMotion, StopsAtTheIterationCap) {
  const DemonstrationSet& demos = small_pouring().demos;
  const Task task = mean_task(demos, pouring_layout(demos).objects);
  GenerationOptions options;
  options.mode = GenerationMode::Synergistic;
  options.max_iterations = 1;
  options.tolerance = 0.0;
  GeneratedPoseMotion motion;
  ASSERT_EQ(generate_pose_motion(small_pouring().model->model, task, options, nullptr, motion),
            Status::Ok);
  EXPECT_EQ(motion.iterations, 1);
  EXPECT_FALSE(motion.converged);
  EXPECT_GT(motion.residual, 0.0);
}

TEST(PoseTaskMotion, RefusesWhatItCannotDo) {
  const DemonstrationSet& demos = small_pouring().demos;
  const auto& model = small_pouring().model;
  Task task = mean_task(demos, pouring_layout(demos).objects);
  GeneratedPoseMotion motion;
  GenerationOptions options;
  for (const GenerationMode mode : {GenerationMode::Coordinated, GenerationMode::All}) {
    options.mode = mode;
    EXPECT_EQ(generate_pose_motion(model->model, task, options, nullptr, motion),
              Status::InvalidArgument);
  }
  // A leader is given in leader-follower mode only; options as the position modes check them.
  Trajectory leader;
  leader.time = {0.0, 1.0};
  leader.position = Eigen::MatrixXd::Zero(3, 2);
  leader.orientation.assign(2, Quaterniond::Identity());
  options.mode = GenerationMode::Synergistic;
  EXPECT_EQ(generate_pose_motion(model->model, task, options, &leader, motion),
            Status::InvalidArgument);
  options.max_iterations = 0;
  EXPECT_EQ(generate_pose_motion(model->model, task, options, nullptr, motion),
            Status::InvalidArgument);
  options.max_iterations = 1;
  options.tolerance = -1.0;
  EXPECT_EQ(generate_pose_motion(model->model, task, options, nullptr, motion),
            Status::InvalidArgument);
  options = {};
  options.mode = GenerationMode::Independent;
  Task far = task;  // refused on the way (the products) or at the end (kMaxPlausiblePosition)
  far.objects[0].position.x() += 5e3;
  EXPECT_NE(generate_pose_motion(model->model, far, options, nullptr, motion), Status::Ok);
  Task no_object = task;
  no_object.objects.clear();
  EXPECT_EQ(generate_pose_motion(model->model, no_object, options, nullptr, motion),
            Status::InvalidArgument);
  task.has_hand_orientation = false;
  EXPECT_EQ(generate_pose_motion(model->model, task, options, nullptr, motion),
            Status::InvalidArgument);
}

}  // namespace
}  // namespace birp::offline
