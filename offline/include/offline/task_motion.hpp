#pragma once

#include <offline/motion_generation.hpp>
#include <offline/task.hpp>
#include <offline/trajectory_file.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace birp::offline {

// Both arms' motions for a task, as `birp generate` makes them. A given leader trajectory
// (leader-follower mode only, else std::invalid_argument) is resampled on the model's grid and
// moves the leader's start to its first sample. Throws what to_task_parameters throws; returns
// the generator's status.
template <int D>
[[nodiscard]] Status generate_task_motion(const OfflineModel<D>& model, Task task,
                                          const GenerationOptions& options,
                                          const Trajectory* leader, GeneratedMotion<D>& out) {
  std::vector<Vec<double, 2 * D>> leader_grid;
  if (leader != nullptr) {
    if (options.mode != GenerationMode::LeaderFollower) {
      throw std::invalid_argument("a leader trajectory needs the leader-follower mode");
    }
    const Eigen::MatrixXd states =
        leader_states(*leader, model.timing.time_step, model.timing.phase_samples);
    for (Eigen::Index t = 0; t < states.cols(); ++t)
      leader_grid.emplace_back(states.col(t));
    task.start[index(options.leader)] = leader->position.col(0);
  }
  return generate_motion<D>(model, to_task_parameters<D>(task), options, leader_grid, out);
}

// "generation (all) failed: InvalidArgument (does the model support ...?)".
[[nodiscard]] std::string describe_generation_failure(GenerationMode mode, Status status);

extern template Status generate_task_motion<2>(const OfflineModel<2>&, Task,
                                               const GenerationOptions&, const Trajectory*,
                                               GeneratedMotion<2>&);
extern template Status generate_task_motion<3>(const OfflineModel<3>&, Task,
                                               const GenerationOptions&, const Trajectory*,
                                               GeneratedMotion<3>&);

}  // namespace birp::offline
