#pragma once

// Reads the JSON that tests/golden/make_model_blob.py writes beside each golden blob into a
// BimanualModel, so that the reader (and the offline writer) can be compared with content
// produced independently of the C++ code.

#include <fstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include <birp/bimanual_model.hpp>
#include <birp/bimanual_pose_model.hpp>

namespace birp::testing {

inline FrameKind frame_kind_from_name(const std::string& name) {
  if (name == "start") return FrameKind::Start;
  if (name == "end") return FrameKind::End;
  if (name == "object") return FrameKind::Object;
  if (name == "relative") return FrameKind::Relative;
  if (name == "relative_start") return FrameKind::RelativeStart;
  if (name == "relative_end") return FrameKind::RelativeEnd;
  throw std::runtime_error("unknown frame kind " + name);
}

inline nlohmann::json load_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return nlohmann::json::parse(in);
}

// One section's frames and components; a pose model's arm section also its base orientations.
template <typename S, int D, int K, int P>
void section_from_json(const nlohmann::json& section, PhaseModel<S, D, K, P>& model,
                       typename PoseModel<S, K, P>::Bases* bases) {
  const auto& frames = section.at("frames");
  const auto& components = section.at("components");
  model.frames = frames.size();
  model.components = components.size();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    model.frame[f] = {frame_kind_from_name(frames[f].at("kind")),
                      frames[f].at("object").get<std::uint8_t>(), frames[f].at("weight").get<S>()};
  }
  for (std::size_t k = 0; k < components.size(); ++k) {
    const auto& c = components[k];
    auto& mc = model.component[k];
    mc.prior = c.at("prior").get<S>();
    mc.phase_mean = c.at("phase_mean").get<S>();
    mc.phase_variance = c.at("phase_variance").get<S>();
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const auto& cf = c.at("in_frame")[f];
      for (int i = 0; i < 2 * D; ++i) {
        mc.in_frame[f].offset[i] = cf.at("offset")[static_cast<std::size_t>(i)].get<S>();
        mc.in_frame[f].slope(i, 0) = cf.at("slope")[static_cast<std::size_t>(i)].get<S>();
        for (int r = 0; r < 2 * D; ++r) {
          mc.in_frame[f].covariance(i, r) =
              cf.at("covariance")[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)]
                  .get<S>();
        }
      }
      if (bases != nullptr) {
        for (int i = 0; i < 4; ++i)
          (*bases)[k][f].coeffs()[i] = cf.at("base")[static_cast<std::size_t>(i)].get<S>();
      }
    }
  }
}

// The header's fields and the sections, into a BimanualModel or a BimanualPoseModel.
template <typename Model>
void model_from_json(const nlohmann::json& j, Model& out) {
  out.timing.duration = j.at("duration").template get<decltype(out.timing.duration)>();
  out.timing.time_step = j.at("time_step").template get<decltype(out.timing.time_step)>();
  out.timing.phase_samples = j.at("phase_samples").template get<std::uint16_t>();
  auto& t = out.tracking;
  using S = decltype(t.control_cost);
  t.control_cost = j.at("control_cost").template get<S>();
  t.sigma_ctrl = j.at("sigma_ctrl").template get<S>();
  t.min_precision = j.at("min_precision").template get<S>();
  t.max_precision = j.at("max_precision").template get<S>();
  out.label.fill('\0');
  const std::string label = j.at("label").template get<std::string>();
  std::copy(label.begin(), label.end(), out.label.begin());
  const auto& sections = j.at("sections");
  out.has_relative_model = sections.size() == 3;
  for (std::size_t s = 0; s < sections.size() && s < 2; ++s) {
    section_from_json(sections[s], arm_chart(out, s), arm_bases(out, s));
  }
  if (out.has_relative_model) section_from_json(sections[2], out.relative, nullptr);
}

}  // namespace birp::testing
