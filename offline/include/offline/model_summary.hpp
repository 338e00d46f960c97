#pragma once

#include <offline/model_capacity.hpp>
#include <offline/model_file.hpp>
#include <string>

namespace birp::offline {

// What `birp inspect --json` prints and Python's Model.inspect() returns, as JSON text: the
// format, size and CRC-32, label, dimension, timing, tracking parameters, each model's frames
// (with `components` also every component: prior, phase, positions at the phase mean and their
// standard deviations), and whether the runtime's default build can hold the model.
template <int D>
[[nodiscard]] std::string model_summary_json(const ModelFile& file, const OfflineModel<D>& model,
                                             bool components);

// Whether the runtime's default build (kRuntimeComponents, kRuntimeFrames) holds the model.
template <int D>
[[nodiscard]] bool fits_runtime_capacity(const OfflineModel<D>& model) {
  std::size_t k = model.relative.components;
  std::size_t p = model.relative.frames;
  for (const auto& arm : model.arm) {
    k = std::max(k, arm.components);
    p = std::max(p, arm.frames);
  }
  return k <= static_cast<std::size_t>(kRuntimeComponents) &&
         p <= static_cast<std::size_t>(kRuntimeFrames);
}

}  // namespace birp::offline
