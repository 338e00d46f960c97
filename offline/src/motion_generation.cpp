#include <offline/motion_generation.hpp>
#include <stdexcept>

namespace birp::offline {

GenerationMode parse_generation_mode(const std::string& name) {
  if (name == "independent") return GenerationMode::Independent;
  if (name == "leader-follower") return GenerationMode::LeaderFollower;
  if (name == "synergistic") return GenerationMode::Synergistic;
  if (name == "coordinated") return GenerationMode::Coordinated;
  if (name == "all") return GenerationMode::All;
  throw std::invalid_argument("mode '" + name +
                              "' (independent, leader-follower, synergistic, coordinated or all)");
}

const char* to_string(GenerationMode mode) {
  switch (mode) {
    case GenerationMode::Independent:
      return "independent";
    case GenerationMode::LeaderFollower:
      return "leader-follower";
    case GenerationMode::Synergistic:
      return "synergistic";
    case GenerationMode::Coordinated:
      return "coordinated";
    case GenerationMode::All:
      return "all";
  }
  return "?";
}

template Status generate_motion<2>(const OfflineModel<2>&, const OfflineTask<2>&,
                                   const GenerationOptions&, const std::vector<Vec<double, 4>>&,
                                   GeneratedMotion<2>&);
template Status generate_motion<3>(const OfflineModel<3>&, const OfflineTask<3>&,
                                   const GenerationOptions&, const std::vector<Vec<double, 6>>&,
                                   GeneratedMotion<3>&);

}  // namespace birp::offline
