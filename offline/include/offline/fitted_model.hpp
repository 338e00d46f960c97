#pragma once

#include <cstddef>
#include <offline/model_blob_writer.hpp>
#include <offline/model_fitting.hpp>
#include <offline/pose_fitting.hpp>
#include <string>
#include <vector>

#include <birp/model_blob_reader.hpp>

namespace birp::offline {

// A fitted model as the robot will read it: EM, then encoded as a blob and read back through the
// robot's validator, so that what is used offline is what the robot runs.
template <typename Model>
struct Fitted {
  std::vector<std::byte> blob;
  Model model;  // read back from `blob`
  FitReport report;
  BlobReport validation;  // why the blob was refused, when it was
};
template <int D>
using FittedModel = Fitted<OfflineModel<D>>;
using FittedPoseModel = Fitted<OfflineBimanualPoseModel>;

// The fitted model encoded and read back into out.model: the encoder's status or the
// validator's (its details in out.validation).
template <typename Model>
[[nodiscard]] Status validate_fitted(const Model& fitted, Fitted<Model>& out) {
  if (const Status s = write_model_blob(fitted, out.blob); !is_ok(s)) return s;
  out.validation = read_model_blob(out.blob, out.model);
  return out.validation.status;
}

// EM's status, the encoder's, or the validator's (its details in out.validation).
template <int D>
[[nodiscard]] Status fit_validated_model(const DemonstrationSet& set, const FrameLayout& layout,
                                         const FitOptions& options, FittedModel<D>& out) {
  OfflineModel<D> fitted;
  if (const Status s = fit_bimanual_model<D>(set, layout, options, fitted, out.report); !is_ok(s)) {
    return s;
  }
  return validate_fitted(fitted, out);
}

// The same for a pose model (fit_bimanual_pose_model).
[[nodiscard]] Status fit_validated_pose_model(const DemonstrationSet& set,
                                              const FrameLayout& layout, const FitOptions& options,
                                              FittedPoseModel& out);

// "fitting failed: <status>", or the validator's finding when it refused the fitted blob.
[[nodiscard]] std::string describe_fit_failure(Status status, const BlobReport& validation);

extern template Status fit_validated_model<2>(const DemonstrationSet&, const FrameLayout&,
                                              const FitOptions&, FittedModel<2>&);
extern template Status fit_validated_model<3>(const DemonstrationSet&, const FrameLayout&,
                                              const FitOptions&, FittedModel<3>&);

}  // namespace birp::offline
