#pragma once

#include <array>
#include <cmath>
#include <cstddef>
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

#include "runtime_task.hpp"

namespace birp::integration {

using Vec3 = Vec<double, 3>;

// The pouring task end to end on the workstation's side: synthetic demonstrations (the left hand
// carries the cup, the right one follows it to pour), a leader-follower model (the follower, the
// right arm, has a start frame and the relative frame, no end frame: only the leader tells it
// where to go), its blob, a new task whose cup is served somewhere the demonstrations never went,
// and `birp generate`'s motion for it (the leader from its own frames, the follower after it).
struct PouringTask {
  offline::DemonstrationSet demos;
  offline::OfflineModel<3> model;
  std::vector<std::byte> blob;
  offline::OfflineTask<3> task;
  offline::GeneratedMotion<3> motion;
  Vec3 served_offset = Vec3::Zero();  // right - left at the end, the demonstrations' mean
  double offset_spread = 0.0;         // largest deviation of one demonstration from that mean
  Vec3 cup_moved_by = Vec3::Zero();   // the new serving pose minus the demonstrations' mean one

  PouringTask() {
    demos = offline::pouring_demonstrations(8, 20261213);
    const offline::FrameLayout layout =
        offline::make_frame_layout("start,end", "start,relative", "", offline::Coordination::None,
                                   offline::kDefaultSigmaRepr, demos);
    offline::FitOptions options;
    options.em.components = 6;
    options.label = "pouring closed loop";
    offline::FitReport report;
    EXPECT_EQ(offline::fit_bimanual_model<3>(demos, layout, options, model, report), Status::Ok);
    EXPECT_EQ(offline::write_model_blob(model, blob), Status::Ok);

    for (const offline::Demonstration& d : demos.demos) {
      served_offset += d.arm[1].position.col(d.arm[1].position.cols() - 1) -
                       d.arm[0].position.col(d.arm[0].position.cols() - 1);
    }
    served_offset /= static_cast<double>(demos.demos.size());
    for (const offline::Demonstration& d : demos.demos) {
      const Vec3 offset = d.arm[1].position.col(d.arm[1].position.cols() - 1) -
                          d.arm[0].position.col(d.arm[0].position.cols() - 1);
      offset_spread = std::max(offset_spread, (offset - served_offset).norm());
    }

    offline::Task t = offline::mean_task(demos, layout.objects);
    cup_moved_by = Vec3(0.02, -0.12, 0.06);  // beyond the demonstrations' +-8 cm in y
    t.end[0] += cup_moved_by;
    task = offline::to_task_parameters<3>(t);
    offline::GenerationOptions generation;
    generation.mode = offline::GenerationMode::LeaderFollower;
    generation.leader = Arm::Left;
    EXPECT_EQ(offline::generate_motion<3>(model, task, generation, {}, motion), Status::Ok);
  }

  [[nodiscard]] const std::vector<Vec<double, 6>>& leader() const { return motion.states[0]; }
  [[nodiscard]] const std::vector<Vec<double, 6>>& follower() const { return motion.states[1]; }
  [[nodiscard]] double duration() const {
    return motion.time_step * static_cast<double>(leader().size() - 1);
  }

  [[nodiscard]] TaskParameters<double, 3> runtime_task() const {
    return integration::runtime_task(task);
  }
};

// One shared instance: fitting takes a second.
inline const PouringTask& pouring_task() {
  static const PouringTask task;
  return task;
}

// A trajectory sampled every `time_step`, linearly interpolated at t (held beyond its end).
inline Vec<double, 6> sample_at(const std::vector<Vec<double, 6>>& states, double time_step,
                                double t) {
  const double position = std::clamp(t / time_step, 0.0, static_cast<double>(states.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(position), states.size() - 2);
  const double a = position - static_cast<double>(i);
  return (1 - a) * states[i] + a * states[i + 1];
}

// Joints that put the right hand at `position`, from the ready posture (the arm is brought there
// before the task starts, as the operator would).
inline Vec<double, 7> joints_at(const runtime::CuriChains& chains, const Vec3& position) {
  IkTarget<double> target;
  target.position = position;
  IkResult<double, 7> result;
  EXPECT_EQ(solve_ik(chains[index(Arm::Right)], target, runtime::curi_ready_posture(Arm::Right),
                     IkOptions<double, 7>{}, result),
            Status::Ok);
  return result.q;
}

}  // namespace birp::integration
