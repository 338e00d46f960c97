#pragma once

#include <array>
#include <offline/figure.hpp>
#include <offline/model_fitting.hpp>
#include <offline/pose_fitting.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Geometry>

namespace birp::offline {

// Building blocks of the paper's Fig. 3 style (demonstrations | the model in each frame |
// generated motions with and without coordination).

[[nodiscard]] FigurePanel demonstrations_panel(const DemonstrationSet& set,
                                               const std::string& title);

// Left and right positions (D x T each) in full colour, a baseline (no coordination) in light
// colour when given, and an optional marker (the meeting point). With orientations (a pose
// model's motion), the hands' triads along the paths.
struct MotionPair {
  std::array<Eigen::MatrixXd, 2> positions;
  std::array<std::vector<Eigen::Quaterniond>, 2> orientations;  // empty, or one per position
};
[[nodiscard]] FigurePanel motion_panel(const std::string& title, const MotionPair& motion,
                                       const MotionPair* baseline, const Eigen::VectorXd* meet);

// A hand's triad, m: CURI's hands are about 0.1 m across.
inline constexpr double kTriadLength = 0.03;

// The hand's axes (x, y, z in kAxisColors, `length` long) at every `every`-th sample of a track
// with orientations, as 2-point curves.
void add_triads(const Eigen::MatrixXd& positions,
                const std::vector<Eigen::Quaterniond>& orientations, int every, double length,
                FigurePanel& panel);

// Each hand's rotation away from its first orientation (the angle of q_0^-1 q_t, radians) over
// the phase: one curve per hand of each demonstration with orientations.
[[nodiscard]] FigurePanel rotation_panel(const DemonstrationSet& set, const std::string& title);

// The frames of a model's layout as fitted: which frames and objects (the layout `birp fit`
// built), recovered from a model's frames (an OfflineModel<D> or a pose model) and the task's
// object names.
template <typename Model>
[[nodiscard]] FrameLayout layout_of(const Model& model, const std::vector<ObjectSpec>& objects) {
  FrameLayout layout;
  for (std::size_t h = 0; h < 2; ++h) {
    const auto& arm = arm_chart(model, h);
    layout.arm[h].assign(arm.frame.begin(), arm.frame.begin() + static_cast<long>(arm.frames));
  }
  if (model.has_relative_model) {
    layout.relative.assign(model.relative.frame.begin(),
                           model.relative.frame.begin() + static_cast<long>(model.relative.frames));
  }
  layout.objects = objects;
  return layout;
}

// One panel per arm and frame: the demonstrations observed in the frame and the components'
// Gaussians there (position marginals of the joint over [s; zeta], recovered from the GMR form:
// mean offset + slope mu_s, covariance Sigma + slope sigma_s^2 slope^T) and, for a pose model,
// each component's mean orientation in the frame as a triad at its mean. Throws
// std::invalid_argument when `objects` (the task file's) lacks an object a frame is attached to,
// or the demonstrations cannot be seen from a frame (for a pose model, when they carry no
// orientations): a figure without those panels would look complete.
template <typename Model>
[[nodiscard]] std::vector<FigurePanel> frame_panels(const Model& model, const DemonstrationSet& set,
                                                    const std::vector<ObjectSpec>& objects) {
  constexpr bool kPoses = is_pose_model<Model>;
  if (kPoses && !set.has_orientation) {
    throw std::invalid_argument(
        "a pose model, for demonstrations with orientations (these carry none)");
  }
  std::vector<FigurePanel> panels;
  const FrameLayout layout = layout_of(model, objects);
  const PhaseSamples samples = resample_demonstrations(set, model.timing.phase_samples);
  constexpr std::array<const char*, 2> kArm{"left", "right"};
  for (std::size_t h = 0; h < 2; ++h) {
    for (std::size_t j = 0; j < layout.arm[h].size(); ++j) {
      const ModelFrame<double>& f = layout.arm[h][j];
      if (f.kind == FrameKind::Object && f.object >= objects.size()) {
        throw std::invalid_argument("the model's " + std::string(kArm[h]) + " frame " +
                                    std::to_string(j) + " is object " + std::to_string(f.object) +
                                    ", which the task file does not name (it names " +
                                    std::to_string(objects.size()) + " objects)");
      }
    }
  }
  for (std::size_t h = 0; h < 2; ++h) {
    const auto& m = arm_chart(model, h);
    // The positions' dimension: a pose's is 3, the chart's first 3 of its 6.
    constexpr int D = kPoses ? 3 : std::remove_cvref_t<decltype(m)>::kDimension;
    std::vector<Eigen::MatrixXd> data;
    Status seen = Status::Ok;
    if constexpr (kPoses) {
      OrientationData orientation;
      seen = pose_frame_observations(set, samples, layout, h == 0 ? Arm::Left : Arm::Right, data,
                                     orientation);
    } else {
      seen = frame_observations<D>(set, samples, layout, h, data);
    }
    if (!is_ok(seen)) {
      throw std::invalid_argument(std::string("the demonstrations cannot be seen from the ") +
                                  kArm[h] + " arm's frames: " + to_string(seen));
    }
    const std::string& color = h == 0 ? kLeftColor : kRightColor;
    for (std::size_t j = 0; j < m.frames; ++j) {
      FigurePanel panel;
      panel.title = std::string(kArm[h]) + " in frame " + describe(m.frame[j], objects);
      const Eigen::Index T = samples.samples;
      for (Eigen::Index i = 0; i * T < data[j].cols(); ++i)
        panel.curves.push_back({data[j].block(1, i * T, D, T), color, 1.0, 0.6, false});
      for (std::size_t k = 0; k < m.components; ++k) {
        const auto& c = m.component[k];
        const auto& conditional = c.in_frame[j];
        const auto mean = conditional.mean_at(c.phase_mean);
        const auto cov = (conditional.covariance +
                          c.phase_variance * conditional.slope * conditional.slope.transpose())
                             .eval();
        const Eigen::VectorXd position = mean.template head<D>();
        panel.gaussians.push_back({position, cov.template topLeftCorner<D, D>(), color});
        if constexpr (kPoses) {
          const Quaternion<double> orientation = exp_at<double>(
              (*arm_bases(model, h))[k][j], mean.template segment<3>(kPoseOrientation));
          add_triads(position, {orientation}, 1, kTriadLength, panel);
        }
      }
      panel.markers.push_back({Eigen::VectorXd::Zero(D), "#000000", ""});
      panels.push_back(std::move(panel));
    }
  }
  return panels;
}

}  // namespace birp::offline
