#pragma once

#include "check.hpp"

// libbirp's core checks, each instantiated for float and double (in its own file).

namespace birp::mcu {

template <typename S>
void check_product_of_experts(Checker& checker);
template <typename S>
void check_pose_product(Checker& checker);
template <typename S>
void check_tracking(Checker& checker);
template <typename S>
void check_inverse_kinematics(Checker& checker);
template <typename S>
void check_model_blob(Checker& checker);
// The compact configuration's Controller in float against the same one in double.
void check_controller_precision(Checker& checker);

}  // namespace birp::mcu
