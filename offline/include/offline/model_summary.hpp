#pragma once

#include <numbers>
#include <offline/model_capacity.hpp>
#include <offline/model_file.hpp>
#include <string>

#include <Eigen/Geometry>

#include <birp/pose_state.hpp>
#include <birp/unit_quaternion.hpp>

namespace birp::offline {

// What `birp inspect --json` prints (and Python's Model.inspect() for position models), as JSON
// text: the
// format, state (positions or poses), size and CRC-32, label, dimension, timing, tracking
// parameters, each model's frames (with `components` also every component: prior, phase,
// positions at the phase mean and their standard deviations, and for a pose model the
// orientation there and its spread), and whether the runtime's default build can hold the model.
// For an OfflineModel<2>, OfflineModel<3> or OfflineBimanualPoseModel.
template <typename Model>
[[nodiscard]] std::string model_summary_json(const ModelFile& file, const Model& model,
                                             bool components);

// One component's conditional at its phase mean, as inspect shows it: the position and its
// standard deviations, and with a base (a pose model) the orientation Exp_base(u) and the
// standard deviations of u in degrees.
struct ComponentSummary {
  Eigen::VectorXd position;
  Eigen::VectorXd position_std;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d orientation_std_deg = Eigen::Vector3d::Zero();
};
template <int D>
[[nodiscard]] ComponentSummary summarize(const AffineConditional<double, 1, 2 * D>& conditional,
                                         double phase, const Quaternion<double>* base) {
  const Vec<double, 2 * D> mean = conditional.mean_at(phase);
  const Vec<double, 2 * D> stddev = conditional.covariance.diagonal().cwiseSqrt();
  constexpr int kPosition = D < 3 ? D : 3;
  ComponentSummary out{mean.template head<kPosition>(), stddev.template head<kPosition>()};
  if constexpr (D == 6) {
    if (base != nullptr) {
      out.orientation = exp_at<double>(*base, mean.template segment<3>(kPoseOrientation));
      out.orientation_std_deg =
          stddev.template segment<3>(kPoseOrientation) * 180.0 / std::numbers::pi;
    }
  }
  return out;
}

// Whether the runtime's default build (kRuntimeComponents, kRuntimeFrames) holds the model; never
// for a pose model, which the runtime does not read yet.
template <typename Model>
[[nodiscard]] bool fits_runtime_capacity(const Model& model) {
  if constexpr (is_pose_model<Model>) {
    return false;
  } else {
    std::size_t k = model.relative.components;
    std::size_t p = model.relative.frames;
    for (const auto& arm : model.arm) {
      k = std::max(k, arm.components);
      p = std::max(p, arm.frames);
    }
    return k <= static_cast<std::size_t>(kRuntimeComponents) &&
           p <= static_cast<std::size_t>(kRuntimeFrames);
  }
}

}  // namespace birp::offline
