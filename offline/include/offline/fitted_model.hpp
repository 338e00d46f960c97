#pragma once

#include <cstddef>
#include <offline/model_blob_writer.hpp>
#include <offline/model_fitting.hpp>
#include <string>
#include <vector>

#include <birp/model_blob_reader.hpp>

namespace birp::offline {

// A fitted model as the robot will read it: EM, then encoded as a blob and read back through the
// robot's validator, so that what is used offline is what the robot runs.
template <int D>
struct FittedModel {
  std::vector<std::byte> blob;
  OfflineModel<D> model;  // read back from `blob`
  FitReport report;
  BlobReport validation;  // why the blob was refused, when it was
};

// EM's status, the encoder's, or the validator's (its details in out.validation).
template <int D>
[[nodiscard]] Status fit_validated_model(const DemonstrationSet& set, const FrameLayout& layout,
                                         const FitOptions& options, FittedModel<D>& out) {
  OfflineModel<D> fitted;
  if (const Status s = fit_bimanual_model<D>(set, layout, options, fitted, out.report); !is_ok(s)) {
    return s;
  }
  if (const Status s = write_model_blob(fitted, out.blob); !is_ok(s)) return s;
  out.validation = read_model_blob<double, D, kMaxComponents, kMaxFrames>(out.blob, out.model);
  return out.validation.status;
}

// "fitting failed: <status>", or the validator's finding when it refused the fitted blob.
[[nodiscard]] std::string describe_fit_failure(Status status, const BlobReport& validation);

extern template Status fit_validated_model<2>(const DemonstrationSet&, const FrameLayout&,
                                              const FitOptions&, FittedModel<2>&);
extern template Status fit_validated_model<3>(const DemonstrationSet&, const FrameLayout&,
                                              const FitOptions&, FittedModel<3>&);

}  // namespace birp::offline
