#include <offline/fitted_model.hpp>
#include <offline/model_file.hpp>

namespace birp::offline {

std::string describe_fit_failure(Status status, const BlobReport& validation) {
  if (!is_ok(validation.status)) return "the fitted model: " + describe(validation);
  return std::string("fitting failed: ") + to_string(status);
}

template Status fit_validated_model<2>(const DemonstrationSet&, const FrameLayout&,
                                       const FitOptions&, FittedModel<2>&);
template Status fit_validated_model<3>(const DemonstrationSet&, const FrameLayout&,
                                       const FitOptions&, FittedModel<3>&);

}  // namespace birp::offline
