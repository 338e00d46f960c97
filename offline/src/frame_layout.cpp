#include <offline/frame_layout.hpp>
#include <offline/text_fields.hpp>
#include <stdexcept>

namespace birp::offline {

namespace {

std::uint8_t object_slot(const std::string& token, const DemonstrationSet& set,
                         std::vector<ObjectSpec>& objects) {
  const std::size_t at = token.find('@');
  ObjectSpec spec{token.substr(0, at), false};
  if (at != std::string::npos) {
    if (token.substr(at) != "@end") {
      throw std::invalid_argument("frame '" + token + "': only OBJECT@end is defined");
    }
    spec.at_end = true;
  }
  bool known = false;
  for (const std::string& name : set.object_names)
    known = known || name == spec.body;
  if (!known) {
    std::string names;
    for (const std::string& name : set.object_names)
      names += (names.empty() ? "" : ", ") + name;
    throw std::invalid_argument("frame '" + token + "': no such object in the demonstrations (" +
                                (names.empty() ? std::string("they have none") : names) + ")");
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].label() == spec.label()) return static_cast<std::uint8_t>(i);
  }
  if (objects.size() >= static_cast<std::size_t>(kMaxObjects)) {
    throw std::invalid_argument("more than " + std::to_string(kMaxObjects) + " objects");
  }
  objects.push_back(spec);
  return static_cast<std::uint8_t>(objects.size() - 1);
}

std::vector<ModelFrame<double>> parse_frames(const std::string& list, bool relative_model,
                                             double sigma_repr, const DemonstrationSet& set,
                                             std::vector<ObjectSpec>& objects) {
  std::vector<ModelFrame<double>> frames;
  for (const std::string_view field : split_fields(list)) {
    const std::string token(field);
    ModelFrame<double> frame;
    if (!relative_model && token == "start") {
      frame.kind = FrameKind::Start;
    } else if (!relative_model && token == "end") {
      frame.kind = FrameKind::End;
    } else if (!relative_model && token == "relative") {
      frame = {FrameKind::Relative, 0, sigma_repr};
    } else if (relative_model && token == "relative_start") {
      frame.kind = FrameKind::RelativeStart;
    } else if (relative_model && token == "relative_end") {
      frame.kind = FrameKind::RelativeEnd;
    } else if (!token.empty() && token != "start" && token != "end" && token != "relative" &&
               token.rfind("relative_", 0) != 0) {
      frame = {FrameKind::Object, object_slot(token, set, objects), 1.0};
    } else {
      throw std::invalid_argument("frame '" + token + "' is not allowed in " +
                                  (relative_model ? "the relative-motion model (relative_start, "
                                                    "relative_end, OBJECT, OBJECT@end)"
                                                  : "an arm model (start, end, relative, OBJECT, "
                                                    "OBJECT@end)"));
    }
    for (const ModelFrame<double>& f : frames) {
      if (f.kind == frame.kind && f.object == frame.object) {
        throw std::invalid_argument("frame '" + token + "' appears twice");
      }
    }
    frames.push_back(frame);
  }
  if (frames.empty()) throw std::invalid_argument("a model needs at least one frame");
  if (frames.size() > static_cast<std::size_t>(kMaxFrames)) {
    throw std::invalid_argument("'" + list + "': more than " + std::to_string(kMaxFrames) +
                                " frames");
  }
  return frames;
}

}  // namespace

Coordination parse_coordination(const std::string& name) {
  if (name == "none") return Coordination::None;
  if (name == "repr") return Coordination::Representation;
  if (name == "ctrl") return Coordination::Control;
  if (name == "all") return Coordination::All;
  throw std::invalid_argument("coordination '" + name + "' (none, repr, ctrl or all)");
}

const char* to_string(Coordination coordination) {
  switch (coordination) {
    case Coordination::None:
      return "none";
    case Coordination::Representation:
      return "repr";
    case Coordination::Control:
      return "ctrl";
    case Coordination::All:
      return "all";
  }
  return "?";
}

bool uses_relative_frame(Coordination c) {
  return c == Coordination::Representation || c == Coordination::All;
}
bool uses_relative_model(Coordination c) {
  return c == Coordination::Control || c == Coordination::All;
}

FrameLayout make_frame_layout(const std::string& left, const std::string& right,
                              const std::string& relative, Coordination coordination,
                              double sigma_repr, const DemonstrationSet& set) {
  if (!(sigma_repr > 0.0)) throw std::invalid_argument("sigma_repr must be > 0");
  FrameLayout layout;
  const std::array<const std::string*, 2> lists{&left, &right};
  for (std::size_t h = 0; h < 2; ++h) {
    std::string list = *lists[h];
    bool has_relative = false;
    for (const std::string_view f : split_fields(list))
      has_relative = has_relative || f == "relative";
    if (uses_relative_frame(coordination) && !has_relative) list += ",relative";
    layout.arm[h] = parse_frames(list, false, sigma_repr, set, layout.objects);
  }
  if (uses_relative_model(coordination)) {
    layout.relative = parse_frames(relative, true, sigma_repr, set, layout.objects);
  }
  return layout;
}

std::string describe(const ModelFrame<double>& frame, const std::vector<ObjectSpec>& objects) {
  switch (frame.kind) {
    case FrameKind::Start:
      return "start";
    case FrameKind::End:
      return "end";
    case FrameKind::Object:
      return "object " + std::to_string(frame.object) +
             (frame.object < objects.size() ? " (" + objects[frame.object].label() + ")" : "");
    case FrameKind::Relative:
      return "relative (weight " + format_number(frame.weight) + ")";
    case FrameKind::RelativeStart:
      return "relative start";
    case FrameKind::RelativeEnd:
      return "relative end";
  }
  return "?";
}

}  // namespace birp::offline
