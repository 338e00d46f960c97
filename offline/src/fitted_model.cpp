#include <memory>
#include <offline/fitted_model.hpp>
#include <offline/model_file.hpp>

namespace birp::offline {

std::string describe_fit_failure(Status status, const BlobReport& validation) {
  if (!is_ok(validation.status)) return "the fitted model: " + describe(validation);
  return std::string("fitting failed: ") + to_string(status);
}

Status fit_validated_pose_model(const DemonstrationSet& set, const FrameLayout& layout,
                                const FitOptions& options, FittedPoseModel& out) {
  auto fitted = std::make_unique<OfflineBimanualPoseModel>();  // large: not on the stack
  if (const Status s = fit_bimanual_pose_model(set, layout, options, *fitted, out.report);
      !is_ok(s)) {
    return s;
  }
  return validate_fitted(*fitted, out);
}

template Status fit_validated_model<2>(const DemonstrationSet&, const FrameLayout&,
                                       const FitOptions&, FittedModel<2>&);
template Status fit_validated_model<3>(const DemonstrationSet&, const FrameLayout&,
                                       const FitOptions&, FittedModel<3>&);

}  // namespace birp::offline
