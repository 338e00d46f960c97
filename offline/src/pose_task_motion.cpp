#include <algorithm>
#include <memory>
#include <offline/pose_motion.hpp>
#include <offline/pose_task_motion.hpp>

namespace birp::offline {

Status task_pose_frame(const Task& task, Arm arm, const ModelFrame<double>& frame,
                       PoseState<double>& out) {
  const std::size_t h = index(arm);
  switch (frame.kind) {
    case FrameKind::Start:
      out = {task.start[h], task.start_orientation[h]};
      return Status::Ok;
    case FrameKind::End:
      out = {task.end[h], task.end_orientation[h]};
      return Status::Ok;
    case FrameKind::Object:
      if (frame.object >= task.objects.size()) return Status::InvalidArgument;
      out = {task.objects[frame.object].position,
             task.objects[frame.object].orientation.normalized()};
      return Status::Ok;
    case FrameKind::Relative:
    case FrameKind::RelativeStart:
    case FrameKind::RelativeEnd:
      break;
  }
  return Status::InvalidArgument;
}

Status task_pose_frames(const Task& task, Arm arm, const OfflinePoseModel& model,
                        std::vector<PoseState<double>>& out) {
  if (task.dimension != 3) return Status::InvalidArgument;
  out.assign(model.chart.frames, PoseState<double>{});
  for (std::size_t j = 0; j < model.chart.frames; ++j) {
    if (model.chart.frame[j].kind == FrameKind::Relative) continue;
    if (const Status s = task_pose_frame(task, arm, model.chart.frame[j], out[j]); !is_ok(s)) {
      return s;
    }
  }
  return Status::Ok;
}

OfflinePoseModel without_relative_frame(const OfflinePoseModel& model) {
  OfflinePoseModel out = model;
  std::size_t kept = 0;
  for (std::size_t j = 0; j < model.chart.frames; ++j) {
    if (model.chart.frame[j].kind == FrameKind::Relative) continue;
    out.chart.frame[kept] = model.chart.frame[j];
    for (std::size_t k = 0; k < model.chart.components; ++k) {
      out.chart.component[k].in_frame[kept] = model.chart.component[k].in_frame[j];
      out.base[k][kept] = model.base[k][j];
    }
    ++kept;
  }
  out.chart.frames = kept;
  return out;
}

GenerationMode default_mode(const OfflineBimanualPoseModel& model) {
  const bool relative = model.arm[0].chart.has_frame(FrameKind::Relative) ||
                        model.arm[1].chart.has_frame(FrameKind::Relative);
  return relative ? GenerationMode::Synergistic : GenerationMode::Independent;
}

namespace {

using PoseStates = std::vector<PoseState<double>>;

// One generation's fixed parts: per hand its model with and without the relative frame, their
// frames in the task, and its start at rest.
class PoseGenerator {
 public:
  PoseGenerator(const OfflineBimanualPoseModel& model, const Task& task) : model_(model) {
    for (const Arm arm : {Arm::Left, Arm::Right}) {
      const std::size_t h = index(arm);
      alone_[h] = without_relative_frame(model.of(arm));
      start_[h] = {task.start[h], task.start_orientation[h]};
      status_ = is_ok(status_) ? task_pose_frames(task, arm, model.of(arm), frames_[h]) : status_;
      status_ = is_ok(status_) ? task_pose_frames(task, arm, alone_[h], alone_frames_[h]) : status_;
    }
  }

  [[nodiscard]] Status status() const { return status_; }

  // The hand's motion from its fixed frames only.
  [[nodiscard]] Status independent(Arm arm, PoseStates& out) const {
    const std::size_t h = index(arm);
    // A model without a relative frame reads no leader: this only sets the motion's length.
    const PoseStates at_rest(model_.timing.phase_samples, start_[h]);
    return generate_pose_follower(alone_[h], alone_frames_[h], at_rest, start_[h], model_.tracking,
                                  model_.timing.time_step, out);
  }

  // The hand's motion behind `other` (T states), its relative frame at the other hand.
  [[nodiscard]] Status follow(Arm arm, const PoseStates& other, PoseStates& out) const {
    const std::size_t h = index(arm);
    return generate_pose_follower(model_.of(arm), frames_[h], other, start_[h], model_.tracking,
                                  model_.timing.time_step, out);
  }

 private:
  const OfflineBimanualPoseModel& model_;
  std::array<OfflinePoseModel, 2> alone_;
  std::array<PoseStates, 2> frames_;
  std::array<PoseStates, 2> alone_frames_;
  std::array<PoseState<double>, 2> start_;
  Status status_ = Status::Ok;
};

double largest_position_change(const PoseStates& a, const PoseStates& b) {
  double largest = 0.0;
  for (std::size_t t = 0; t < a.size(); ++t)
    largest = std::max(largest, (a[t].position - b[t].position).norm());
  return largest;
}

// The motions of the mode, the options checked.
Status generate_states(const OfflineBimanualPoseModel& model, const Task& task,
                       const GenerationOptions& options, const Trajectory* leader,
                       GeneratedPoseMotion& out) {
  const auto generator = std::make_unique<PoseGenerator>(model, task);  // large: not on the stack
  if (const Status s = generator->status(); !is_ok(s)) return s;
  out = {};
  out.time_step = model.timing.time_step;
  auto& states = out.states;
  const Arm lead = options.leader;
  switch (options.mode) {
    case GenerationMode::Independent:
      for (const Arm arm : {Arm::Left, Arm::Right}) {
        if (const Status s = generator->independent(arm, states[index(arm)]); !is_ok(s)) return s;
      }
      return Status::Ok;
    case GenerationMode::LeaderFollower:
      if (leader != nullptr) {
        states[index(lead)] =
            leader_pose_states(*leader, model.timing.time_step, model.timing.phase_samples);
      } else if (const Status s = generator->independent(lead, states[index(lead)]); !is_ok(s)) {
        return s;
      }
      return generator->follow(other(lead), states[index(lead)], states[index(other(lead))]);
    case GenerationMode::Synergistic:
      break;
    case GenerationMode::Coordinated:
    case GenerationMode::All:
      return Status::InvalidArgument;
  }
  for (const Arm arm : {Arm::Left, Arm::Right}) {
    if (const Status s = generator->independent(arm, states[index(arm)]); !is_ok(s)) return s;
  }
  out.converged = false;
  for (out.iterations = 1; out.iterations <= options.max_iterations; ++out.iterations) {
    const std::array<PoseStates, 2> previous = states;
    for (const Arm arm : {Arm::Left, Arm::Right}) {
      if (const Status s = generator->follow(arm, states[index(other(arm))], states[index(arm)]);
          !is_ok(s)) {
        return s;
      }
    }
    out.residual = std::max(largest_position_change(previous[0], states[0]),
                            largest_position_change(previous[1], states[1]));
    if (out.residual <= options.tolerance) {
      out.converged = true;
      break;
    }
  }
  out.iterations = std::min(out.iterations, options.max_iterations);
  return Status::Ok;
}

}  // namespace

const char* pose_mode_refusal(GenerationMode mode) {
  if (mode != GenerationMode::Coordinated && mode != GenerationMode::All) return nullptr;
  return "coordination in control is positional; a pose model's modes are independent, "
         "leader-follower and synergistic (fit a position model for the others)";
}

Status generate_pose_motion(const OfflineBimanualPoseModel& model, const Task& task,
                            const GenerationOptions& options, const Trajectory* leader,
                            GeneratedPoseMotion& out) {
  if (!valid_generation_options(options) || !task.has_hand_orientation || task.dimension != 3 ||
      pose_mode_refusal(options.mode) != nullptr ||
      (leader != nullptr && options.mode != GenerationMode::LeaderFollower)) {
    return Status::InvalidArgument;
  }
  if (const Status s = generate_states(model, task, options, leader, out); !is_ok(s)) return s;
  // From an absurd task or leader: never an output.
  for (const PoseStates& states : out.states) {
    for (const PoseState<double>& x : states) {
      if (!all_finite(x)) return Status::NonFinite;
      if (x.position.cwiseAbs().maxCoeff() > kMaxPlausiblePosition) return Status::InvalidArgument;
    }
  }
  return Status::Ok;
}

DemonstrationSet as_demonstrations(const GeneratedPoseMotion& motion) {
  DemonstrationSet set;
  set.dimension = 3;
  set.has_orientation = true;
  Demonstration demo;
  const std::size_t n = motion.states[0].size();
  for (std::size_t t = 0; t < n; ++t)
    demo.time.push_back(static_cast<double>(t) * motion.time_step);
  for (std::size_t h = 0; h < 2; ++h) {
    demo.arm[h].position.resize(3, static_cast<Eigen::Index>(n));
    for (std::size_t t = 0; t < n; ++t) {
      demo.arm[h].position.col(static_cast<Eigen::Index>(t)) = motion.states[h][t].position;
      demo.arm[h].orientation.push_back(motion.states[h][t].orientation);
    }
  }
  set.demos.push_back(std::move(demo));
  return set;
}

}  // namespace birp::offline
