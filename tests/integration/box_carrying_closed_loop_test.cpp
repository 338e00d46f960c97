// The robot side of the box-carrying task, in-process (no bus): a synergistic model fitted on
// `birp synth box` demonstrations, the CURI controller commanding both simulated arms every
// cycle, the box picked up and placed where no demonstration had it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <offline/frame_layout.hpp>
#include <offline/model_blob_writer.hpp>
#include <offline/model_fitting.hpp>
#include <offline/motion_generation.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <offline/task.hpp>
#include <runtime/curi_controller.hpp>
#include <vector>

#include <gtest/gtest.h>

#include <birp/inverse_kinematics.hpp>

#include "../support/box_carrying.hpp"
#include "runtime_task.hpp"

namespace birp::integration {
namespace {

using Vec3 = Vec<double, 3>;
using birp::testing::WidthDeviation;

struct BoxTask {
  offline::DemonstrationSet demos;
  birp::testing::DemonstratedCarry demonstrated;
  offline::OfflineModel<3> model;
  std::vector<std::byte> blob;
  TaskParameters<double, 3> task;
  std::array<Vec3, 2> pick{};          // where each hand holds the moved box when it is lifted
  std::array<Vec3, 2> place{};         // and when it is placed
  offline::GeneratedMotion<3> motion;  // `birp generate`'s motion for the same task

  BoxTask() {
    demos = offline::box_carrying_demonstrations(6, 20261224);
    std::vector<birp::testing::CarryDemonstration> carried;
    for (const offline::Demonstration& d : demos.demos) {
      birp::testing::CarryDemonstration& c = carried.emplace_back();
      c.box_orientation = d.objects[0].orientation;
      for (Eigen::Index k = 0; k < d.objects[0].position.cols(); ++k) {
        c.box.emplace_back(d.objects[0].position.col(k));
        for (std::size_t h = 0; h < 2; ++h)
          c.hand[h].emplace_back(d.arm[h].position.col(k));
      }
    }
    demonstrated = birp::testing::demonstrated_carry(carried);
    const offline::FrameLayout layout = offline::make_frame_layout(
        "start,box,box@end", "start,box,box@end", "", offline::Coordination::Representation,
        offline::kDefaultSigmaRepr, demos);
    offline::FitOptions options;
    options.label = "box carrying closed loop";
    offline::FitReport report;
    EXPECT_EQ(offline::fit_bimanual_model<3>(demos, layout, options, model, report), Status::Ok);
    EXPECT_EQ(offline::write_model_blob(model, blob), Status::Ok);
    offline::Task t = offline::mean_task(demos, layout.objects);
    for (offline::TaskObject& object : t.objects)
      object.position += Vec3(0.03, 0.06, 0.02);  // the box served and placed elsewhere
    for (std::size_t h = 0; h < 2; ++h) {
      pick[h] = demonstrated.hold(h, t.objects[0].position, t.objects[0].orientation);
      place[h] = demonstrated.hold(h, t.objects[1].position, t.objects[1].orientation);
    }
    const offline::OfflineTask<3> offline_task = offline::to_task_parameters<3>(t);
    task = runtime_task(offline_task);
    EXPECT_EQ(offline::generate_motion<3>(model, offline_task, {}, {}, motion), Status::Ok);
  }
};

struct CarryRun {
  WidthDeviation carried;  // while the box is carried (DemonstratedCarry)
  WidthDeviation grasped;  // from the hands' closing on it (the controller's phase kGrasped)
  std::array<double, 2> pick_error{-1.0, -1.0};   // m, each hand to its hold when lifted
  std::array<double, 2> place_error{-1.0, -1.0};  // and when placed (-1: never)
  double offline_rms = 0.0;  // m, the commanded hands against `birp generate`'s, both arms
  double offline_max = 0.0;
  std::size_t not_tracking_cycles = 0;
  bool finished = false;
};

// The synthetic demonstrations' hands reach their holds on the box at this phase.
constexpr double kGrasped = 0.4;

// The drives' position loops as the controller sees them: each joint follows its target as a
// first-order lag (time constant 5 ms), read back a period later.
CarryRun carry(const BoxTask& box, runtime::OnlineCoordination coordination) {
  auto controller = std::make_unique<runtime::CuriController>();
  runtime::CuriChains chains{};
  EXPECT_EQ(runtime::make_curi_chains({}, chains), Status::Ok);
  runtime::ControllerConfig<double, 7> config = runtime::curi_default_config();
  config.mode = runtime::ControlMode::Synergistic;
  config.control_period = 0.004;  // the buses' 250 Hz
  config.coordination = coordination;
  const BlobReport report = controller->configure(box.blob, box.task, config, chains);
  EXPECT_EQ(report.status, Status::Ok) << report.field;

  const double gain = 1.0 - std::exp(-config.control_period / 0.005);
  std::array<Vec<double, 7>, 2> q{};
  runtime::CycleInput<double, 7> input{};
  for (const Arm a : {Arm::Left, Arm::Right}) {
    IkResult<double, 7> ik;
    EXPECT_EQ(
        solve_ik(chains[index(a)], IkTarget<double>::at(box.task.start[index(a)].origin.head<3>()),
                 runtime::curi_ready_posture(a), IkOptions<double, 7>{}, ik),
        Status::Ok);
    q[index(a)] = ik.q;
    input.joints[index(a)] = {true, ik.q};
  }
  EXPECT_EQ(controller->start(input), Status::Ok);

  CarryRun run;
  double offline_squares = 0.0;
  std::size_t offline_samples = 0;
  bool lifted = false;
  bool placed = false;
  const double per_grid_step = box.motion.time_step / config.control_period;
  for (int k = 1; k < 5000 && !run.finished; ++k) {
    input.now = k * config.control_period;
    for (const Arm a : {Arm::Left, Arm::Right})
      input.joints[index(a)] = {true, q[index(a)]};
    const runtime::CycleOutput<double, 3, 7> out = controller->cycle(input);
    run.finished = out.status == runtime::CycleStatus::Finished;
    if (!run.finished && out.status != runtime::CycleStatus::Tracking) ++run.not_tracking_cycles;
    std::array<Vec3, 2> hand;
    for (const Arm a : {Arm::Left, Arm::Right}) {
      q[index(a)] += gain * (out.arm[index(a)].joint_targets - q[index(a)]);
      RigidTransform<double> pose;
      EXPECT_EQ(forward_kinematics(chains[index(a)], q[index(a)], pose), Status::Ok);
      hand[index(a)] = pose.translation;
    }
    const birp::testing::DemonstratedCarry& demonstrated = box.demonstrated;
    for (std::size_t h = 0; h < 2; ++h) {
      if (!lifted && out.phase >= demonstrated.lifted)
        run.pick_error[h] = (hand[h] - box.pick[h]).norm();
      if (!placed && out.phase >= demonstrated.placed)
        run.place_error[h] = (hand[h] - box.place[h]).norm();
    }
    lifted = lifted || out.phase >= demonstrated.lifted;
    placed = placed || out.phase >= demonstrated.placed;
    const double deviation = (hand[0] - hand[1]).norm() - demonstrated.width;
    if (out.phase >= kGrasped && out.phase <= demonstrated.placed) run.grasped.add(deviation);
    if (out.phase >= demonstrated.lifted && out.phase <= demonstrated.placed)
      run.carried.add(deviation);
    // The commanded hands on the offline motion's time grid, while the phase runs.
    const double grid = k / per_grid_step;
    const auto t = static_cast<std::size_t>(std::lround(grid));
    if (out.phase < 1.0 && std::abs(grid - static_cast<double>(t)) < 0.5 / per_grid_step) {
      for (const Arm a : {Arm::Left, Arm::Right}) {
        const double gap =
            (out.arm[index(a)].commanded.head<3>() - box.motion.states[index(a)][t].head<3>())
                .norm();
        offline_squares += gap * gap;
        run.offline_max = std::max(run.offline_max, gap);
        ++offline_samples;
      }
    }
  }
  run.offline_rms = std::sqrt(offline_squares / static_cast<double>(offline_samples));
  return run;
}

void print_run(const char* name, const CarryRun& run) {
  std::printf(
      "%s: hands' distance - demonstrated: carried rms %.4f max %.4f m (%zu cycles), from the "
      "grasp rms %.4f max %.4f m; lifted %.4f, %.4f m and placed %.4f, %.4f m from the holds; "
      "vs birp generate rms %.4f max %.4f m\n",
      name, run.carried.rms(), run.carried.max, run.carried.samples, run.grasped.rms(),
      run.grasped.max, run.pick_error[0], run.pick_error[1], run.place_error[0], run.place_error[1],
      run.offline_rms, run.offline_max);
}

// The paper's box carrying on the robot's controller: both arms planned every cycle, each with
// the other's plan as its relative frame, against `birp generate`'s synergistic motion for the
// same moved box (Gauss-Seidel over the whole motion, to convergence).
TEST(BoxCarryingClosedLoop, BothHandsCarryTheMovedBoxAtTheDemonstratedWidth) {
  const BoxTask box;
  std::printf("demonstrated: the hands %.4f m apart while the box is carried, phases %.3f-%.3f\n",
              box.demonstrated.width, box.demonstrated.lifted, box.demonstrated.placed);
  const CarryRun run = carry(box, runtime::OnlineCoordination::AsFitted);
  print_run("coordinated", run);
  EXPECT_TRUE(run.finished);
  EXPECT_EQ(run.not_tracking_cycles, 0U);
  EXPECT_GT(run.carried.samples, 100U);
  EXPECT_LT(run.carried.max, 0.01);
  // Both hands at their holds on the moved box (it moved 7 cm) when it is lifted and placed.
  for (std::size_t h = 0; h < 2; ++h) {
    EXPECT_GE(run.pick_error[h], 0.0) << "the box was never lifted";
    EXPECT_LT(run.pick_error[h], 0.02) << h;
    EXPECT_GE(run.place_error[h], 0.0) << "the box was never placed";
    EXPECT_LT(run.place_error[h], 0.02) << h;
  }
  EXPECT_LT(run.offline_rms, 0.01);
  // Each arm alone (the relative frames left out): the hands hold the box less steadily.
  const CarryRun alone = carry(box, runtime::OnlineCoordination::Independent);
  print_run("independent", alone);
  EXPECT_GT(alone.carried.rms(), 1.5 * run.carried.rms());
}

}  // namespace
}  // namespace birp::integration
