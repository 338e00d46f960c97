#include <runtime/curi_controller.hpp>

namespace birp::runtime {

Status make_curi_chains(const CuriArmSetup& setup, CuriChains& out) {
  if (const Status s = curi::make_arm_chain<double>(curi::Side::Left, setup.torso, setup.mount,
                                                    setup.tool, out[index(Arm::Left)]);
      !is_ok(s)) {
    return s;
  }
  return curi::make_arm_chain<double>(curi::Side::Right, setup.torso, setup.mount, setup.tool,
                                      out[index(Arm::Right)]);
}

Vec<double, curi::kArmJoints> curi_ready_posture(Arm arm) {
  Vec<double, curi::kArmJoints> q;
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  if (arm == Arm::Right) {
    const Vec<double, curi::kArmJoints> mirror =
        (Vec<double, curi::kArmJoints>() << -1, 1, -1, 1, -1, 1, 1).finished();
    q = q.cwiseProduct(mirror);
  }
  return q;
}

ControllerConfig<double, curi::kArmJoints> curi_default_config() {
  ControllerConfig<double, curi::kArmJoints> config;
  config.rest_posture = {curi_ready_posture(Arm::Left), curi_ready_posture(Arm::Right)};
  return config;
}

}  // namespace birp::runtime
