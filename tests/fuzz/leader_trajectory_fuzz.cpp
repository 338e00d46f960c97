// Fuzz target: birp-leader's trajectory file, read, then sampled where birp-leader samples it
// (at and between the samples, before and after): every pose it would send is finite with a
// unit quaternion.
#include <cmath>

#include "fuzz_input.hpp"
#include "trajectory_csv.hpp"

namespace {

bool sendable(const birp::drivers::LeaderPose& pose) {
  double norm = 0.0;
  for (const double q : pose.orientation)
    norm += q * q;
  for (const double p : pose.position)
    if (!std::isfinite(p)) return false;
  return std::abs(norm - 1.0) < 1e-9;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace birp::drivers::tools;
  std::vector<TrajectorySample> samples;
  std::string error;
  if (!parse_trajectory_csv(birp::testing::as_text(data, size), "fuzz.csv", samples, error)) {
    if (error.empty()) birp::testing::violated();
    return 0;
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double t = samples[i].time;
    const double next = i + 1 < samples.size() ? samples[i + 1].time : t + 1.0;
    for (const double at : {t, t + 0.5 * (next - t), t - 1.0}) {
      if (!sendable(sample_trajectory(samples, at))) birp::testing::violated();
    }
  }
  return 0;
}
