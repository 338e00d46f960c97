#include <offline/pose_fitting.hpp>
#include <offline/task.hpp>

namespace birp::offline {

PoseState<double> hand_state(const PhaseSamples& samples, std::size_t demo, Arm arm,
                             Eigen::Index t) {
  const std::size_t h = index(arm);
  const Eigen::MatrixXd& states = samples.states[demo][h];
  return {states.col(t).head<3>(), samples.orientations[demo][h][static_cast<std::size_t>(t)],
          states.col(t).tail<3>(), samples.angular_velocities[demo][h].col(t)};
}

Status fixed_pose_frame(const DemonstrationSet& set, const PhaseSamples& samples, std::size_t demo,
                        Arm arm, const ModelFrame<double>& frame,
                        const std::vector<ObjectSpec>& objects, PoseState<double>& out) {
  const Eigen::Index last = samples.samples - 1;
  switch (frame.kind) {
    case FrameKind::Start:
    case FrameKind::End: {
      const PoseState<double> hand =
          hand_state(samples, demo, arm, frame.kind == FrameKind::Start ? 0 : last);
      out = {hand.position, hand.orientation};
      return Status::Ok;
    }
    case FrameKind::Object: {
      if (frame.object >= objects.size()) return Status::InvalidArgument;
      const TaskObject object =
          demonstration_task(set, demo, {objects[frame.object]}).objects.front();
      out = {object.position, object.orientation.normalized()};
      return Status::Ok;
    }
    case FrameKind::Relative:
    case FrameKind::RelativeStart:
    case FrameKind::RelativeEnd:
      break;
  }
  return Status::InvalidArgument;
}

Status pose_frame_observations(const DemonstrationSet& set, const PhaseSamples& samples,
                               const FrameLayout& layout, Arm arm,
                               std::vector<Eigen::MatrixXd>& data, OrientationData& orientation) {
  if (!samples.has_orientation() || set.dimension != 3) return Status::InvalidArgument;
  const std::vector<ModelFrame<double>>& frames = layout.arm[index(arm)];
  const Eigen::Index T = samples.samples;
  const auto demos = static_cast<Eigen::Index>(samples.states.size());
  data.assign(frames.size(), Eigen::MatrixXd::Zero(1 + kPoseTangent, demos * T));
  orientation.row = 1 + kPoseOrientation;
  orientation.samples.assign(frames.size(),
                             std::vector<Eigen::Quaterniond>(static_cast<std::size_t>(demos * T)));
  for (Eigen::Index i = 0; i < demos; ++i) {
    const auto demo = static_cast<std::size_t>(i);
    for (std::size_t j = 0; j < frames.size(); ++j) {
      const bool relative = frames[j].kind == FrameKind::Relative;
      PoseState<double> frame;
      if (!relative) {
        const Status s =
            fixed_pose_frame(set, samples, demo, arm, frames[j], layout.objects, frame);
        if (!is_ok(s)) return s;
      }
      for (Eigen::Index t = 0; t < T; ++t) {
        if (relative) frame = hand_state(samples, demo, other(arm), t);
        const PoseState<double> local = pose_to_frame(frame, hand_state(samples, demo, arm, t));
        const Eigen::Index column = i * T + t;
        data[j](0, column) = static_cast<double>(t) / static_cast<double>(T - 1);
        data[j].col(column).tail<kPoseTangent>() = pose_log(PoseState<double>{}, local);
        data[j].col(column).segment<3>(orientation.row).setZero();  // EM's chart
        orientation.samples[j][static_cast<std::size_t>(column)] = local.orientation;
      }
    }
  }
  return Status::Ok;
}

Status fit_pose_model(const DemonstrationSet& set, const FrameLayout& layout, Arm arm,
                      const FitOptions& options, OfflinePoseModel& out, EmReport& report) {
  if (options.samples < 2 || options.samples > 65535) return Status::InvalidArgument;
  const PhaseSamples samples = resample_demonstrations(set, options.samples);
  std::vector<Eigen::MatrixXd> data;
  OrientationData orientation;
  if (const Status s = pose_frame_observations(set, samples, layout, arm, data, orientation);
      !is_ok(s)) {
    return s;
  }
  EmOptions em = options.em;
  const char* name = arm == Arm::Left ? "left" : "right";
  em.progress = [&](int iteration, double ll) {
    if (options.progress) options.progress(name, iteration, ll);
  };
  TpGmm gmm;
  if (const Status s = fit_tp_gmm(data, em, gmm, report, orientation); !is_ok(s)) return s;
  out = {};
  if (const Status s =
          to_phase_model<OfflinePoseModel::kPose>(gmm, layout.arm[index(arm)], out.chart);
      !is_ok(s)) {
    return s;
  }
  for (std::size_t k = 0; k < gmm.components(); ++k) {
    for (std::size_t j = 0; j < gmm.frames(); ++j)
      out.base[k][j] = gmm.orientation[k][j];
  }
  return Status::Ok;
}

}  // namespace birp::offline
