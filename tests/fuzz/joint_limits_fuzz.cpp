// Fuzz target: birp-sim-arm's joint limits file, for an arm of 1 to 8 joints (the first byte):
// what it accepts makes joints with min below max, a velocity above zero and the initial
// position inside.
#include "fuzz_input.hpp"
#include "joint_limits_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace birp::drivers;
  if (size == 0) return 0;
  SimulatedArmConfig config;
  config.joint_count = 1U + data[0] % kMaxJoints;
  std::string error;
  if (!tools::parse_joint_limits(birp::testing::as_text(data + 1, size - 1), "fuzz.csv", config,
                                 error)) {
    if (error.empty()) birp::testing::violated();
    return 0;
  }
  for (std::size_t j = 0; j < config.joint_count; ++j) {
    const SimulatedJoint& joint = config.joints[j];
    if (!(joint.min_position < joint.max_position) || !(joint.max_velocity > 0.0) ||
        !(joint.min_position <= joint.initial_position &&
          joint.initial_position <= joint.max_position)) {
      birp::testing::violated();
    }
  }
  return 0;
}
