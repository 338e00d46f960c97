// The image that runs libbirp's core checks on an emulated microcontroller (ctest: mcu.checks).
// Its exit code is the number of checks that failed. Adding a check: write a function
// void(Checker&) in its own file and list it here.

#include <array>

#include "checks.hpp"

int main() {
  using birp::mcu::Check;
  static constexpr std::array kChecks{
      Check{"product_of_experts<float>", birp::mcu::check_product_of_experts<float>},
      Check{"product_of_experts<double>", birp::mcu::check_product_of_experts<double>},
      Check{"pose_product<float>", birp::mcu::check_pose_product<float>},
      Check{"pose_product<double>", birp::mcu::check_pose_product<double>},
      Check{"tracking<float>", birp::mcu::check_tracking<float>},
      Check{"tracking<double>", birp::mcu::check_tracking<double>},
      Check{"inverse_kinematics<float>", birp::mcu::check_inverse_kinematics<float>},
      Check{"inverse_kinematics<double>", birp::mcu::check_inverse_kinematics<double>},
      Check{"model_blob<float>", birp::mcu::check_model_blob<float>},
      Check{"model_blob<double>", birp::mcu::check_model_blob<double>},
      Check{"controller float against double", birp::mcu::check_controller_precision},
  };
  return birp::mcu::run_checks(kChecks);
}
