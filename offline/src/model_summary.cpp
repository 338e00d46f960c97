#include <cmath>
#include <offline/frame_layout.hpp>
#include <offline/json_array.hpp>
#include <offline/model_summary.hpp>

#include <nlohmann/json.hpp>

#include <birp/crc32.hpp>
#include <birp/model_blob_format.hpp>

namespace birp::offline {

namespace {

template <int D>
nlohmann::json section(const OfflinePhaseModel<D>& m, bool components) {
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t j = 0; j < m.frames; ++j)
    frames.push_back(describe(m.frame[j], {}));
  nlohmann::json out{{"components", m.components}, {"frames", frames}};
  if (!components) return out;
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < m.components; ++k) {
    const auto& c = m.component[k];
    nlohmann::json in_frames = nlohmann::json::array();
    for (std::size_t j = 0; j < m.frames; ++j) {
      const auto& conditional = c.in_frame[j];
      in_frames.push_back(
          {{"position", json_array(conditional.mean_at(c.phase_mean).template head<D>())},
           {"std", json_array(conditional.covariance.diagonal().template head<D>().cwiseSqrt())}});
    }
    list.push_back({{"prior", c.prior},
                    {"phase_mean", c.phase_mean},
                    {"phase_std", std::sqrt(c.phase_variance)},
                    {"in_frames", in_frames}});
  }
  out["component"] = list;
  return out;
}

}  // namespace

template <int D>
std::string model_summary_json(const ModelFile& file, const OfflineModel<D>& model,
                               bool components) {
  const auto bytes = std::span<const std::byte>(file.bytes);
  nlohmann::json out{
      {"format", std::to_string(blob::kVersionMajor) + "." + std::to_string(blob::kVersionMinor)},
      {"bytes", file.bytes.size()},
      {"crc32", crc32(bytes.first(bytes.size() - 4))},
      {"label", std::string(model.label.data())},
      {"dimension", D},
      {"timing",
       {{"duration", model.timing.duration},
        {"phase_samples", model.timing.phase_samples},
        {"time_step", model.timing.time_step}}},
      {"tracking",
       {{"control_cost", model.tracking.control_cost},
        {"sigma_ctrl", model.tracking.sigma_ctrl},
        {"min_precision", model.tracking.min_precision},
        {"max_precision", model.tracking.max_precision}}},
      {"left", section<D>(model.arm[0], components)},
      {"right", section<D>(model.arm[1], components)},
      {"fits_runtime_capacity", fits_runtime_capacity(model)}};
  if (model.has_relative_model) out["relative"] = section<D>(model.relative, components);
  return out.dump();
}

template std::string model_summary_json<2>(const ModelFile&, const OfflineModel<2>&, bool);
template std::string model_summary_json<3>(const ModelFile&, const OfflineModel<3>&, bool);

}  // namespace birp::offline
