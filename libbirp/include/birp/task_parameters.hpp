#pragma once

#include <birp/bimanual_model.hpp>
#include <birp/task_frame.hpp>

namespace birp {

// The situation a model is used in: where each arm starts and ends, and where the objects are.
// Frames carry rotations (identity for position-only tasks); their velocities are zero.
template <typename S, int D, int O = 4>
struct TaskParameters {
  static constexpr int kMaxObjects = O;
  std::array<TaskFrame<S, D>, 2> start{};  // indexed by index(Arm)
  std::array<TaskFrame<S, D>, 2> end{};
  std::array<TaskFrame<S, D>, kSlots<O>> objects{};
  std::size_t object_count = 0;
};

// The frame a model frame is attached to in this task, for every kind but Relative (which moves
// with the other arm and is supplied per step). `arm` is the arm whose model it is; the
// relative-motion model's RelativeStart/End are the differences left - right, unrotated.
template <typename S, int D, int O>
[[nodiscard]] Status fixed_frame(const TaskParameters<S, D, O>& task, Arm arm,
                                 const ModelFrame<S>& frame, TaskFrame<S, D>& out) {
  const auto l = index(Arm::Left);
  const auto r = index(Arm::Right);
  switch (frame.kind) {
    case FrameKind::Start:
      out = task.start[index(arm)];
      break;
    case FrameKind::End:
      out = task.end[index(arm)];
      break;
    case FrameKind::Object:
      if (frame.object >= task.object_count) return Status::InvalidArgument;
      out = task.objects[frame.object];
      break;
    case FrameKind::RelativeStart:
      out = TaskFrame<S, D>::moving(Mat<S, D, D>::Identity(),
                                    task.start[l].origin - task.start[r].origin);
      break;
    case FrameKind::RelativeEnd:
      out = TaskFrame<S, D>::moving(Mat<S, D, D>::Identity(),
                                    task.end[l].origin - task.end[r].origin);
      break;
    case FrameKind::Relative:
      return Status::InvalidArgument;  // not fixed
  }
  return validate(out);
}

// The frames of one model in this task, in the model's frame order. The Relative slot gets an
// identity frame at the origin: its rotation is the caller's to set, its origin moves per step.
template <typename S, int D, int K, int P, int O>
[[nodiscard]] Status resolve_frames(const TaskParameters<S, D, O>& task, Arm arm,
                                    const PhaseModel<S, D, K, P>& model,
                                    std::array<TaskFrame<S, D>, kSlots<P>>& out) {
  if (model.frames > kSlots<P>) return Status::CapacityExceeded;
  for (std::size_t j = 0; j < model.frames; ++j) {
    if (model.frame[j].kind == FrameKind::Relative) {
      out[j] = TaskFrame<S, D>{};
      continue;
    }
    if (const Status s = fixed_frame(task, arm, model.frame[j], out[j]); !is_ok(s)) return s;
  }
  return Status::Ok;
}

}  // namespace birp
