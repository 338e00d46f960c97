#pragma once

#include <memory>
#include <runtime/curi_controller.hpp>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../support/file_bytes.hpp"

namespace birp::runtime::testing {

inline std::vector<std::byte> golden_blob() {
  return birp::testing::golden_model_blob();
}

// A CURI controller on the golden model (left arm: start, end and relative frames; right arm:
// start and an object), arms at the ready posture, frames in front of the robot. The golden
// model is random content, so its references are not a meaningful motion: these tests are
// about the controller's mechanics and reactions, not about the task.
struct CuriControllerFixture {
  std::unique_ptr<CuriController> controller = std::make_unique<CuriController>();
  CuriChains chains{};
  ControllerConfig<double, 7> config = curi_default_config();
  TaskParameters<double, 3> task{};
  CycleInput<double, 7> input{};
  double now = 0.0;
  std::uint32_t sequence = 0;

  CuriControllerFixture() {
    EXPECT_EQ(make_curi_chains({}, chains), Status::Ok);
    config.follower = Arm::Left;  // the golden model's relative-motion cost runs too (as fitted)
    config.horizon = 25;
    for (const Arm a : {Arm::Left, Arm::Right}) {
      RigidTransform<double> pose;
      EXPECT_EQ(forward_kinematics(chains[index(a)], curi_ready_posture(a), pose), Status::Ok);
      task.start[index(a)] = TaskFrame<double, 3>::at(pose.translation);
      task.end[index(a)] =
          TaskFrame<double, 3>::at(pose.translation + Vec<double, 3>(-0.1, 0, 0.1));
      input.joints[index(a)] = {true, curi_ready_posture(a)};
    }
    task.objects[1] = TaskFrame<double, 3>::at({0.7, 0.0, 1.0});
    task.object_count = 2;
  }

  [[nodiscard]] BlobReport configure(const std::vector<std::byte>& blob) {
    return controller->configure(blob, task, config, chains);
  }

  // One cycle, optionally with a fresh leader sample at `leader` (stamped now).
  CycleOutput<double, 3, 7> step(const Vec<double, 3>* leader) {
    now += config.control_period;
    input.now = now;
    if (leader != nullptr) {
      input.leader = {true, ++sequence, now, now, *leader};
    }
    return controller->cycle(input);
  }
};

}  // namespace birp::runtime::testing
