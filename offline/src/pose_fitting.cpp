#include <offline/pose_fitting.hpp>
#include <offline/pose_task_motion.hpp>
#include <offline/task.hpp>

namespace birp::offline {

PoseState<double> hand_state(const PhaseSamples& samples, std::size_t demo, Arm arm,
                             Eigen::Index t) {
  const std::size_t h = index(arm);
  const Eigen::MatrixXd& states = samples.states[demo][h];
  return {states.col(t).head<3>(), samples.orientations[demo][h][static_cast<std::size_t>(t)],
          states.col(t).tail<3>(), samples.angular_velocities[demo][h].col(t)};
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
    const Task task = demonstration_task(set, demo, layout.objects);
    for (std::size_t j = 0; j < frames.size(); ++j) {
      const bool relative = frames[j].kind == FrameKind::Relative;
      PoseState<double> frame;
      if (!relative) {
        if (const Status s = task_pose_frame(task, arm, frames[j], frame); !is_ok(s)) return s;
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

namespace {

Status fit_pose_model(const DemonstrationSet& set, const PhaseSamples& samples,
                      const FrameLayout& layout, Arm arm, const FitOptions& options,
                      OfflinePoseModel& out, EmReport& report) {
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

bool valid_phase_grid(const DemonstrationSet& set, const FitOptions& options) {
  return set.dimension == 3 && set.has_orientation && options.samples >= 2 &&
         options.samples <= 65535;
}

}  // namespace

Status fit_pose_model(const DemonstrationSet& set, const FrameLayout& layout, Arm arm,
                      const FitOptions& options, OfflinePoseModel& out, EmReport& report) {
  if (!valid_phase_grid(set, options)) return Status::InvalidArgument;
  return fit_pose_model(set, resample_demonstrations(set, options.samples), layout, arm, options,
                        out, report);
}

Status fit_bimanual_pose_model(const DemonstrationSet& set, const FrameLayout& layout,
                               const FitOptions& options, OfflineBimanualPoseModel& out,
                               FitReport& report) {
  if (!valid_phase_grid(set, options)) return Status::InvalidArgument;
  const PhaseSamples samples = resample_demonstrations(set, options.samples);
  out = {};
  set_model_settings(samples, options, !layout.relative.empty(), out);
  for (const Arm arm : {Arm::Left, Arm::Right}) {
    if (const Status s =
            fit_pose_model(set, samples, layout, arm, options, out.of(arm), report.em[index(arm)]);
        !is_ok(s)) {
      return s;
    }
  }
  if (!out.has_relative_model) return Status::Ok;
  return fit_phase_model<3>(set, samples, layout, 2, options, out.relative, report.em[2]);
}

}  // namespace birp::offline
