#pragma once

#include <array>
#include <offline/figure.hpp>
#include <offline/model_fitting.hpp>
#include <stdexcept>
#include <string>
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

// The hand's axes (x, y, z in kAxisColors, `length` long) at every `every`-th sample of a track
// with orientations, as 2-point curves.
void add_triads(const Eigen::MatrixXd& positions,
                const std::vector<Eigen::Quaterniond>& orientations, int every, double length,
                FigurePanel& panel);

// Each hand's rotation away from its first orientation (the angle of q_0^-1 q_t, radians) over
// the phase: one curve per hand of each demonstration with orientations.
[[nodiscard]] FigurePanel rotation_panel(const DemonstrationSet& set, const std::string& title);

// The frames of a model's layout as fitted: which frames and objects (the layout `birp fit`
// built), recovered from a model's frames and the task's object names.
template <int D>
[[nodiscard]] FrameLayout layout_of(const OfflineModel<D>& model,
                                    const std::vector<ObjectSpec>& objects) {
  FrameLayout layout;
  for (std::size_t h = 0; h < 2; ++h) {
    layout.arm[h].assign(model.arm[h].frame.begin(),
                         model.arm[h].frame.begin() + static_cast<long>(model.arm[h].frames));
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
// mean offset + slope mu_s, covariance Sigma + slope sigma_s^2 slope^T). Throws
// std::invalid_argument when `objects` (the task file's) lacks an object a frame is attached to,
// or the demonstrations cannot be seen from a frame: a figure without those panels would look
// complete.
template <int D>
[[nodiscard]] std::vector<FigurePanel> frame_panels(const OfflineModel<D>& model,
                                                    const DemonstrationSet& set,
                                                    const std::vector<ObjectSpec>& objects) {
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
    std::vector<Eigen::MatrixXd> data;
    if (const Status s = frame_observations<D>(set, samples, layout, h, data); !is_ok(s)) {
      throw std::invalid_argument(std::string("the demonstrations cannot be seen from the ") +
                                  kArm[h] + " arm's frames: " + to_string(s));
    }
    const auto& m = model.arm[h];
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
        const Vec<double, 2 * D> mean = conditional.mean_at(c.phase_mean);
        const Mat<double, 2 * D, 2 * D> cov =
            conditional.covariance +
            c.phase_variance * conditional.slope * conditional.slope.transpose();
        panel.gaussians.push_back(
            {mean.template head<D>(), cov.template topLeftCorner<D, D>(), color});
      }
      panel.markers.push_back({Eigen::VectorXd::Zero(D), "#000000", ""});
      panels.push_back(std::move(panel));
    }
  }
  return panels;
}

}  // namespace birp::offline
