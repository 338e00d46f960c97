#pragma once

#include <array>
#include <functional>
#include <offline/frame_layout.hpp>
#include <offline/model_capacity.hpp>
#include <offline/phase_samples.hpp>
#include <offline/tp_gmm.hpp>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <birp/affine_conditional.hpp>
#include <birp/task_parameters.hpp>

namespace birp::offline {

struct FitOptions {
  EmOptions em;                        // its progress is replaced by `progress` below
  int samples = kDefaultPhaseSamples;  // T, the phase grid
  // Stored in the blob for generation and the runtime.
  TrackingParameters<double> tracking{kDefaultControlCost, kDefaultSigmaCtrl, kDefaultMinPrecision,
                                      kDefaultMaxPrecision};
  std::string label;
  // model: "left", "right" or "relative".
  std::function<void(const char* model, int iteration, double log_likelihood)> progress;
};

struct FitReport {
  std::array<EmReport, 3> em;  // left, right, relative motion
};

// The observations of one model in its frames, for EM: per frame a (1 + 2D) x (demos T) matrix,
// row 0 the phase. `role` 0, 1 are the arms, 2 the relative motion c = xi_left - xi_right (the
// relative frame of an arm is the other arm's state at the same step: method.md section 3).
template <int D>
[[nodiscard]] Status frame_observations(const DemonstrationSet& set, const PhaseSamples& samples,
                                        const FrameLayout& layout, std::size_t role,
                                        std::vector<Eigen::MatrixXd>& out) {
  constexpr int N = 2 * D;
  const std::vector<ModelFrame<double>>& frames = role < 2 ? layout.arm[role] : layout.relative;
  const Eigen::Index T = samples.samples;
  const auto demos = static_cast<Eigen::Index>(samples.states.size());
  out.assign(frames.size(), Eigen::MatrixXd(1 + N, demos * T));
  const Arm arm = role == 1 ? Arm::Right : Arm::Left;
  for (Eigen::Index i = 0; i < demos; ++i) {
    const auto& states = samples.states[static_cast<std::size_t>(i)];
    const OfflineTask<D> task =
        to_task_parameters<D>(demonstration_task(set, static_cast<std::size_t>(i), layout.objects));
    for (std::size_t j = 0; j < frames.size(); ++j) {
      TaskFrame<double, D> frame;
      if (frames[j].kind != FrameKind::Relative) {
        const Status s = role < 2 ? fixed_frame(task, arm, frames[j], frame)
                                  : relative_motion_frame(task, frames[j], frame);
        if (!is_ok(s)) return s;
      }
      for (Eigen::Index t = 0; t < T; ++t) {
        const Vec<double, N> xi = role < 2 ? Vec<double, N>(states[role].col(t))
                                           : Vec<double, N>(states[0].col(t) - states[1].col(t));
        if (frames[j].kind == FrameKind::Relative) {
          frame.origin = states[index(other(arm))].col(t);
        }
        const Eigen::Index column = i * T + t;
        out[j](0, column) = static_cast<double>(t) / static_cast<double>(T - 1);
        out[j].col(column).tail(N) = to_frame(frame, xi);
      }
    }
  }
  return Status::Ok;
}

// The GMR form of a fitted TP-GMM (method.md section 4): per component and frame the
// conditional p(zeta_j | s), and the phase marginal. CapacityExceeded beyond the offline
// capacity; the condition's status when a covariance is not positive definite.
template <int D>
[[nodiscard]] Status to_phase_model(const TpGmm& gmm, const std::vector<ModelFrame<double>>& frames,
                                    OfflinePhaseModel<D>& out) {
  constexpr int N = 2 * D;
  if (gmm.components() > static_cast<std::size_t>(kMaxComponents) ||
      frames.size() > static_cast<std::size_t>(kMaxFrames)) {
    return Status::CapacityExceeded;
  }
  if (gmm.frames() != frames.size() || gmm.components() == 0) return Status::InvalidArgument;
  out = {};
  out.components = gmm.components();
  out.frames = frames.size();
  for (std::size_t j = 0; j < frames.size(); ++j)
    out.frame[j] = frames[j];
  for (std::size_t k = 0; k < gmm.components(); ++k) {
    PhaseComponent<double, D, kMaxFrames>& c = out.component[k];
    c.prior = gmm.prior[static_cast<Eigen::Index>(k)];
    for (std::size_t j = 0; j < frames.size(); ++j) {
      if (gmm.mean[k][j].size() != 1 + N) return Status::InvalidArgument;
      const Gaussian<double, 1 + N> joint{gmm.mean[k][j], gmm.covariance[k][j]};
      Gaussian<double, 1> phase;
      if (const Status s = condition_on_input<double, 1, N>(joint, c.in_frame[j], &phase);
          !is_ok(s)) {
        return s;
      }
      c.phase_mean = phase.mean[0];
      c.phase_variance = phase.covariance(0, 0);
    }
  }
  return Status::Ok;
}

// What every model blob holds besides its models: the phase grid of `samples`, the tracking
// parameters (sigma_ctrl 0 without a relative-motion model) and the label of `options`.
template <typename Model>
void set_model_settings(const PhaseSamples& samples, const FitOptions& options,
                        bool has_relative_model, Model& out) {
  out.timing.duration = samples.mean_duration;
  out.timing.phase_samples = static_cast<std::uint16_t>(options.samples);
  out.timing.time_step = samples.mean_duration / (options.samples - 1);
  out.tracking = options.tracking;
  out.has_relative_model = has_relative_model;
  if (!out.has_relative_model) out.tracking.sigma_ctrl = 0.0;
  out.label.fill('\0');
  std::copy_n(options.label.begin(), std::min(options.label.size(), out.label.size() - 1),
              out.label.begin());
}

// EM for one position model of the layout (`role` as frame_observations'), then its GMR form.
template <int D>
[[nodiscard]] Status fit_phase_model(const DemonstrationSet& set, const PhaseSamples& samples,
                                     const FrameLayout& layout, std::size_t role,
                                     const FitOptions& options, OfflinePhaseModel<D>& out,
                                     EmReport& report) {
  constexpr std::array<const char*, 3> kNames{"left", "right", "relative"};
  std::vector<Eigen::MatrixXd> data;
  if (const Status s = frame_observations<D>(set, samples, layout, role, data); !is_ok(s)) {
    return s;
  }
  EmOptions em = options.em;
  em.progress = [&](int iteration, double ll) {
    if (options.progress) options.progress(kNames[role], iteration, ll);
  };
  TpGmm gmm;
  if (const Status s = fit_tp_gmm(data, em, gmm, report); !is_ok(s)) return s;
  return to_phase_model<D>(gmm, role < 2 ? layout.arm[role] : layout.relative, out);
}

// EM for every model of the layout, then the fixed-capacity form that blobs hold.
template <int D>
[[nodiscard]] Status fit_bimanual_model(const DemonstrationSet& set, const FrameLayout& layout,
                                        const FitOptions& options, OfflineModel<D>& out,
                                        FitReport& report) {
  if (set.dimension != D || options.samples < 2 || options.samples > 65535) {
    return Status::InvalidArgument;
  }
  const PhaseSamples samples = resample_demonstrations(set, options.samples);
  out = {};
  set_model_settings(samples, options, !layout.relative.empty(), out);
  for (std::size_t role = 0; role < (out.has_relative_model ? 3U : 2U); ++role) {
    auto& model = role < 2 ? out.arm[role] : out.relative;
    if (const Status s =
            fit_phase_model<D>(set, samples, layout, role, options, model, report.em[role]);
        !is_ok(s)) {
      return s;
    }
  }
  return Status::Ok;
}

extern template Status fit_bimanual_model<2>(const DemonstrationSet&, const FrameLayout&,
                                             const FitOptions&, OfflineModel<2>&, FitReport&);
extern template Status fit_bimanual_model<3>(const DemonstrationSet&, const FrameLayout&,
                                             const FitOptions&, OfflineModel<3>&, FitReport&);

}  // namespace birp::offline
