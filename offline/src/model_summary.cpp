#include <cmath>
#include <offline/frame_layout.hpp>
#include <offline/json_array.hpp>
#include <offline/model_summary.hpp>

#include <nlohmann/json.hpp>

#include <birp/crc32.hpp>
#include <birp/model_blob_format.hpp>

namespace birp::offline {

namespace {

// A section's frames and components: positions (and in a pose model's arm section the
// orientation, x y z w, with its per-axis standard deviation in degrees) at each component's
// phase mean.
template <int D>
nlohmann::json section(const OfflinePhaseModel<D>& m, const OfflinePoseModel::Bases* bases,
                       bool components) {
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
      const ComponentSummary summary =
          summarize<D>(c.in_frame[j], c.phase_mean, bases == nullptr ? nullptr : &(*bases)[k][j]);
      nlohmann::json entry{{"position", json_array(summary.position)},
                           {"std", json_array(summary.position_std)}};
      if (bases != nullptr) {
        entry["orientation"] = json_array(summary.orientation.coeffs());
        entry["orientation_std_deg"] = json_array(summary.orientation_std_deg);
      }
      in_frames.push_back(entry);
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

template <typename Model>
std::string model_summary_json(const ModelFile& file, const Model& model, bool components) {
  const auto bytes = std::span<const std::byte>(file.bytes);
  nlohmann::json out{{"format", std::to_string(file.major) + "." + std::to_string(file.minor)},
                     {"state", file.poses ? "poses" : "positions"},
                     {"bytes", file.bytes.size()},
                     {"crc32", crc32(bytes.first(bytes.size() - 4))},
                     {"label", std::string(model.label.data())},
                     {"dimension", file.dimension},
                     {"timing",
                      {{"duration", model.timing.duration},
                       {"phase_samples", model.timing.phase_samples},
                       {"time_step", model.timing.time_step}}},
                     {"tracking",
                      {{"control_cost", model.tracking.control_cost},
                       {"sigma_ctrl", model.tracking.sigma_ctrl},
                       {"min_precision", model.tracking.min_precision},
                       {"max_precision", model.tracking.max_precision}}},
                     {"fits_runtime_capacity", fits_runtime_capacity(model)}};
  const char* names[] = {"left", "right"};
  for (std::size_t h = 0; h < 2; ++h) {
    out[names[h]] = section(arm_chart(model, h), arm_bases(model, h), components);
  }
  if (model.has_relative_model) out["relative"] = section(model.relative, nullptr, components);
  return out.dump();
}

template std::string model_summary_json(const ModelFile&, const OfflineModel<2>&, bool);
template std::string model_summary_json(const ModelFile&, const OfflineModel<3>&, bool);
template std::string model_summary_json(const ModelFile&, const OfflineBimanualPoseModel&, bool);

}  // namespace birp::offline
