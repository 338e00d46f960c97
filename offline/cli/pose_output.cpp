#include "pose_output.hpp"

#include <cmath>
#include <cstdio>
#include <offline/arm_pose.hpp>

namespace birp::cli {

nlohmann::json pose_json(const RigidTransform<double>& pose) {
  const Eigen::Quaterniond q = offline::canonical_quaternion(pose.rotation);
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    rows.push_back({pose.rotation(r, 0), pose.rotation(r, 1), pose.rotation(r, 2)});
  return {{"position", {pose.translation.x(), pose.translation.y(), pose.translation.z()}},
          {"quaternion", {q.x(), q.y(), q.z(), q.w()}},
          {"rotation", rows}};
}

std::string pose_text(const RigidTransform<double>& pose) {
  // Round-off below the printed digits would print as "-0.000000".
  const auto shown = [](double v) { return std::abs(v) < 5e-7 ? 0.0 : v; };
  const Eigen::Quaterniond quaternion = offline::canonical_quaternion(pose.rotation);
  const Vec<double, 4> q = quaternion.coeffs().unaryExpr(shown);
  const Vec<double, 3> p = pose.translation.unaryExpr(shown);
  const Mat<double, 3, 3> r = pose.rotation.unaryExpr(shown);
  char text[512];
  std::snprintf(text, sizeof text,
                "position    %10.6f %10.6f %10.6f   m\n"
                "quaternion  %10.6f %10.6f %10.6f %10.6f   x y z w\n"
                "rotation    %10.6f %10.6f %10.6f\n"
                "            %10.6f %10.6f %10.6f\n"
                "            %10.6f %10.6f %10.6f\n",
                p.x(), p.y(), p.z(), q[0], q[1], q[2], q[3], r(0, 0), r(0, 1), r(0, 2), r(1, 0),
                r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return text;
}

}  // namespace birp::cli
