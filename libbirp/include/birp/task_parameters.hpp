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

// The frame a relative-motion model's frame is attached to. That model's data is the
// displacement x_left - x_right, which translating the whole scene leaves unchanged: an object
// frame may rotate it, never translate it (its origin is dropped), and RelativeStart/End are
// displacements themselves.
template <typename S, int D, int O>
[[nodiscard]] Status relative_motion_frame(const TaskParameters<S, D, O>& task,
                                           const ModelFrame<S>& frame, TaskFrame<S, D>& out) {
  if (const Status s = fixed_frame(task, Arm::Left, frame, out); !is_ok(s)) return s;
  if (frame.kind == FrameKind::Object) out.origin.setZero();
  return Status::Ok;
}

namespace detail {
// The frames of one model in its frame order, each fixed one by `fixed(frame, out)`. The Relative
// slot gets an identity frame at the origin: its rotation is the caller's to set, its origin
// moves per step.
template <typename S, int D, int K, int P, typename Fixed>
[[nodiscard]] Status resolve_model_frames(const PhaseModel<S, D, K, P>& model, Fixed fixed,
                                          std::array<TaskFrame<S, D>, kSlots<P>>& out) {
  if (model.frames > kSlots<P>) return Status::CapacityExceeded;
  for (std::size_t j = 0; j < model.frames; ++j) {
    if (model.frame[j].kind == FrameKind::Relative) {
      out[j] = TaskFrame<S, D>{};
      continue;
    }
    if (const Status s = fixed(model.frame[j], out[j]); !is_ok(s)) return s;
  }
  return Status::Ok;
}
}  // namespace detail

// The frames of arm `arm`'s model in this task, in the model's frame order.
template <typename S, int D, int K, int P, int O>
[[nodiscard]] Status resolve_frames(const TaskParameters<S, D, O>& task, Arm arm,
                                    const PhaseModel<S, D, K, P>& model,
                                    std::array<TaskFrame<S, D>, kSlots<P>>& out) {
  return detail::resolve_model_frames(
      model,
      [&](const ModelFrame<S>& f, TaskFrame<S, D>& o) { return fixed_frame(task, arm, f, o); },
      out);
}

// The frames of the relative-motion model in this task (relative_motion_frame).
template <typename S, int D, int K, int P, int O>
[[nodiscard]] Status resolve_relative_motion_frames(const TaskParameters<S, D, O>& task,
                                                    const PhaseModel<S, D, K, P>& model,
                                                    std::array<TaskFrame<S, D>, kSlots<P>>& out) {
  return detail::resolve_model_frames(
      model,
      [&](const ModelFrame<S>& f, TaskFrame<S, D>& o) { return relative_motion_frame(task, f, o); },
      out);
}

}  // namespace birp
