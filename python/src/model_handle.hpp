#pragma once

#include <memory>
#include <offline/model_file.hpp>
#include <offline/model_fitting.hpp>
#include <offline/task.hpp>
#include <optional>
#include <string>
#include <variant>

namespace birp::python {

// D of an offline model type, inside ModelHandle::visit's lambdas.
template <typename M>
struct model_dimension;
template <int D>
struct model_dimension<offline::OfflineModel<D>> {
  static constexpr int value = D;
};
template <>
struct model_dimension<offline::OfflineBimanualPoseModel> {
  static constexpr int value = 3;  // positions; the orientations are the pose model's own
};
template <typename M>
inline constexpr int model_dimension_v = model_dimension<std::decay_t<M>>::value;

// birp.Model: a validated blob and the model read from it, positions or poses (the numbers the
// robot's reader reads), with the demonstrations' mean task and the EM report when it was fitted
// in this process.
struct ModelHandle {
  offline::ModelFile file;
  std::variant<std::shared_ptr<const offline::OfflineModel<2>>,
               std::shared_ptr<const offline::OfflineModel<3>>,
               std::shared_ptr<const offline::OfflineBimanualPoseModel>>
      model;
  std::optional<offline::Task> task;
  std::optional<offline::FitReport> report;

  [[nodiscard]] int dimension() const { return file.dimension; }
  [[nodiscard]] bool poses() const { return file.poses; }
  // f(model) for an OfflineModel<D> or the OfflineBimanualPoseModel.
  template <typename F>
  decltype(auto) visit(F&& f) const {
    return std::visit([&](const auto& m) -> decltype(auto) { return f(*m); }, model);
  }
};

// Validates the bytes (raises birp.Error through InvalidBlob); `source` names them in messages.
[[nodiscard]] ModelHandle model_from_bytes(std::vector<std::byte> bytes, const std::string& source);

}  // namespace birp::python
