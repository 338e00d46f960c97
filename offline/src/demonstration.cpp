#include <cctype>
#include <cmath>
#include <offline/demonstration.hpp>
#include <stdexcept>

namespace birp::offline {

namespace {

void check_track(const BodyTrack& track, const DemonstrationSet& set, std::size_t samples,
                 const std::string& what) {
  if (track.position.rows() != set.dimension ||
      static_cast<std::size_t>(track.position.cols()) != samples) {
    throw std::invalid_argument(what + ": position is " + std::to_string(track.position.rows()) +
                                " x " + std::to_string(track.position.cols()) + ", expected " +
                                std::to_string(set.dimension) + " x " + std::to_string(samples));
  }
  if (!track.position.allFinite()) throw std::invalid_argument(what + ": non-finite position");
  if (set.has_orientation != !track.orientation.empty()) {
    throw std::invalid_argument(
        what + (set.has_orientation ? ": orientation missing" : ": orientation not expected"));
  }
  if (!track.orientation.empty() && track.orientation.size() != samples) {
    throw std::invalid_argument(what + ": orientation count differs from the sample count");
  }
  for (std::size_t t = 0; t < track.orientation.size(); ++t) {
    const double norm = track.orientation[t].norm();
    if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6) {
      throw std::invalid_argument(what + ": quaternion " + std::to_string(t) + " is not unit");
    }
  }
}

}  // namespace

bool is_valid_object_name(const std::string& name) {
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name[0])) == 0) return false;
  for (const char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return name != "left" && name != "right" && name != "demo" && name != "time";
}

void validate(const DemonstrationSet& set) {
  if (set.dimension != 2 && set.dimension != 3) {
    throw std::invalid_argument("dimension " + std::to_string(set.dimension) + " (2 or 3)");
  }
  if (set.has_orientation && set.dimension != 3) {
    throw std::invalid_argument("orientation is only defined for 3-D positions");
  }
  for (std::size_t i = 0; i < set.object_names.size(); ++i) {
    if (!is_valid_object_name(set.object_names[i])) {
      throw std::invalid_argument("object name '" + set.object_names[i] + "' is not valid");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (set.object_names[i] == set.object_names[j]) {
        throw std::invalid_argument("object '" + set.object_names[i] + "' appears twice");
      }
    }
  }
  if (set.demos.empty()) throw std::invalid_argument("no demonstrations");
  for (const Demonstration& demo : set.demos) {
    const std::string what = "demonstration " + std::to_string(demo.id);
    const std::size_t n = demo.samples();
    if (n < 2) throw std::invalid_argument(what + ": fewer than 2 samples");
    for (std::size_t t = 0; t < n; ++t) {
      if (!std::isfinite(demo.time[t]) || (t > 0 && !(demo.time[t] > demo.time[t - 1]))) {
        throw std::invalid_argument(what + ": time is not strictly increasing at sample " +
                                    std::to_string(t));
      }
    }
    check_track(demo.arm[0], set, n, what + ", left");
    check_track(demo.arm[1], set, n, what + ", right");
    if (demo.objects.size() != set.object_names.size()) {
      throw std::invalid_argument(what + ": " + std::to_string(demo.objects.size()) +
                                  " object tracks for " + std::to_string(set.object_names.size()) +
                                  " objects");
    }
    for (std::size_t o = 0; o < demo.objects.size(); ++o)
      check_track(demo.objects[o], set, n, what + ", " + set.object_names[o]);
  }
}

}  // namespace birp::offline
