// birp ik: joint angles that put CURI's tool at a pose, by the solver the robot runs.
#include <cstdio>
#include <offline/arm_pose.hpp>
#include <offline/output_set.hpp>
#include <offline/text_fields.hpp>
#include <stdexcept>
#include <string>

#include <birp/inverse_kinematics.hpp>

#include "arm_selection.hpp"
#include "commands.hpp"
#include "pose_output.hpp"

namespace birp::cli {

namespace {

IkTarget<double> read_target(const Arguments& args, const ArmSelection& arm) {
  const std::string text = args.value("--pose");
  const std::size_t count = offline::split_fields(text).size();
  std::vector<double> v;
  try {
    v = offline::parse_numbers(text, count == 7 ? 7 : 3, "--pose");
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(e.what()) + " (X,Y,Z or X,Y,Z,QX,QY,QZ,QW)");
  }
  RigidTransform<double> pose;
  pose.translation = {v[0], v[1], v[2]};
  if (count == 7) {
    Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    if (std::abs(q.norm() - 1.0) > offline::kQuaternionNormTolerance) {
      throw UsageError("--pose: the quaternion's norm is " + offline::format_number(q.norm()) +
                       ", not 1");
    }
    pose.rotation = q.normalized().toRotationMatrix();
  }
  const RigidTransform<double> in_base = to_base_frame(arm, pose);
  return {in_base.translation, in_base.rotation, count == 7};
}

std::string describe_error(const IkResult<double, curi::kArmJoints>& result, bool with_angle) {
  return offline::describe_ik_error(result.position_error, result.orientation_error, with_angle);
}

void print_result(const ArmSelection& arm, const IkTarget<double>& target, bool converged,
                  const IkResult<double, curi::kArmJoints>& result, bool json) {
  const char* status = converged ? "converged" : "unreachable";
  if (json) {
    nlohmann::json q = nlohmann::json::array();
    for (int i = 0; i < result.q.size(); ++i)
      q.push_back(result.q[i]);
    std::printf("%s\n", nlohmann::json{{"status", status},
                                       {"q", q},
                                       {"position_error", result.position_error},
                                       {"orientation_error", result.orientation_error},
                                       {"iterations", result.iterations}}
                            .dump()
                            .c_str());
    return;
  }
  std::printf("%s: %s after %d iterations\nq          ", arm.description.c_str(), status,
              result.iterations);
  for (int i = 0; i < result.q.size(); ++i)
    std::printf(" %10.6f", result.q[i]);
  std::printf("   rad\nerror       %s%s\n",
              describe_error(result, target.constrain_orientation).c_str(),
              target.constrain_orientation ? "" : " (orientation free)");
}

// min,max,max_velocity,initial per joint (drivers/tools/joint_limits_csv.hpp), from the robot
// description: a simulated arm standing at `q`.
void write_sim_arm_limits(const std::string& path, curi::Side side, const JointAngles& q) {
  offline::write_file_atomically(path, [&](std::ostream& out) {
    out << "min,max,max_velocity,initial\n";
    for (int j = 0; j < curi::kArmJoints; ++j) {
      const JointDescription& joint = curi::arm_joints(side)[static_cast<std::size_t>(j)];
      out << offline::format_number(joint.lower) << "," << offline::format_number(joint.upper)
          << "," << offline::format_number(joint.velocity) << "," << offline::format_number(q[j])
          << "\n";
    }
  });
}

}  // namespace

int ik_command(std::span<char* const> arguments) {
  std::vector<OptionSpec> options{
      {"--pose", "X,Y,Z[,QX,QY,QZ,QW]",
       "the tool's position in m, and its orientation as a unit quaternion (x, y, z, w); "
       "without one the orientation is free"},
      {"--seed", "Q1,...,Q7|ready",
       "where the solver starts, in rad; among the solutions it prefers those near it", "ready"},
      {"--iterations", "N", "the solver's iteration budget", "500"},
      {"--sim-arm-limits", "FILE",
       "also write birp-sim-arm's --limits file: the arm's joint limits and velocities, the "
       "joints starting at the solution"}};
  for (OptionSpec& o : arm_selection_options())
    options.push_back(std::move(o));
  Arguments args("birp ik --pose X,Y,Z[,QX,QY,QZ,QW] [options]",
                 "Inverse kinematics of one of CURI's arms by the runtime's solver (damped least\n"
                 "squares within the joint limits). Exits 1, printing the closest posture found,\n"
                 "when the pose is out of reach.",
                 std::move(options), 0, 0);
  if (!args.parse(arguments)) return 0;
  if (!args.given("--pose")) throw UsageError("--pose is required");
  const ArmSelection arm = read_arm_selection(args);
  const IkTarget<double> target = read_target(args, arm);
  IkOptions<double, curi::kArmJoints> ik;
  ik.max_iterations = args.integer("--iterations");
  if (ik.max_iterations < 1 || ik.max_iterations > offline::kMaxIkIterations) {
    throw UsageError("--iterations must be in [1, " + std::to_string(offline::kMaxIkIterations) +
                     "]");
  }
  ik.posture = read_joint_angles(args, "--seed", arm);
  ik.use_posture = true;
  IkResult<double, curi::kArmJoints> result;
  const Status status = solve_ik(arm.chain, target, ik.posture, ik, result);
  if (status != Status::Ok && status != Status::Unreachable) {
    throw std::logic_error(std::string("the solver failed: ") + to_string(status));
  }
  print_result(arm, target, status == Status::Ok, result, args.given("--json"));
  if (status == Status::Unreachable) {
    throw std::runtime_error("the pose is out of reach: the closest posture found is " +
                             describe_error(result, target.constrain_orientation) + " away");
  }
  if (args.given("--sim-arm-limits")) {
    write_sim_arm_limits(args.value("--sim-arm-limits"), arm.side, result.q);
  }
  return 0;
}

}  // namespace birp::cli
