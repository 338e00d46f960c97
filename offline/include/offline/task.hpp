#pragma once

#include <array>
#include <filesystem>
#include <offline/demonstration.hpp>
#include <offline/model_capacity.hpp>
#include <offline/output_set.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace birp::offline {

// A model's object: a body of the demonstrations at their first sample ("box") or at their
// last ("box@end", e.g. where the box was put down).
struct ObjectSpec {
  std::string body;
  bool at_end = false;
  [[nodiscard]] std::string label() const { return at_end ? body + "@end" : body; }
};

struct TaskObject {
  std::string name;  // ObjectSpec::label(), for people: the model knows objects by index
  Eigen::VectorXd position;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// The situation a model is used in (docs/demonstrations.md, "Task files"): where each hand
// starts and ends and where the objects are, robot frame, SI. Object i is the model's object i.
struct Task {
  int dimension = 3;
  std::array<Eigen::VectorXd, 2> start;  // indexed by birp::index(Arm)
  std::array<Eigen::VectorXd, 2> end;
  // The hands' orientations there, for pose models (docs/method-notes.md "Orientation"): set
  // when the demonstrations carry them or the task file gives them.
  bool has_hand_orientation = false;
  std::array<Eigen::Quaterniond, 2> start_orientation{Eigen::Quaterniond::Identity(),
                                                      Eigen::Quaterniond::Identity()};
  std::array<Eigen::Quaterniond, 2> end_orientation{Eigen::Quaterniond::Identity(),
                                                    Eigen::Quaterniond::Identity()};
  std::vector<TaskObject> objects;
};

// The task of demonstration `demo` (its first and last samples, the hands' orientations when the
// set has them), or the mean over all of them (positions averaged, orientations by the
// normalised mean of sign-aligned quaternions).
[[nodiscard]] Task demonstration_task(const DemonstrationSet& set, std::size_t demo,
                                      const std::vector<ObjectSpec>& objects);
[[nodiscard]] Task mean_task(const DemonstrationSet& set, const std::vector<ObjectSpec>& objects);

// JSON task files; reading throws std::invalid_argument naming the file and field, writing is
// atomic.
[[nodiscard]] Task read_task(const std::filesystem::path& path);
// The same from the file's text; `source` names it in messages.
[[nodiscard]] Task parse_task(std::string_view text, const std::string& source);
void write_task(const Task& task, const std::filesystem::path& path);
// The file's text (what parse_task reads back).
[[nodiscard]] std::string task_json(const Task& task);
// The same as one of a command's outputs, written when `outputs` is committed.
void stage_task(const Task& task, const std::filesystem::path& path, OutputSet& outputs);

// As libbirp's task parameters: frames at the positions, rotated by the objects' orientations
// (3-D; hands' start and end frames and 2-D objects are not rotated: docs/method-notes.md).
// Throws std::invalid_argument when the dimension differs from D or there are too many objects.
template <int D>
[[nodiscard]] OfflineTask<D> to_task_parameters(const Task& task) {
  if (task.dimension != D) {
    throw std::invalid_argument("the task is " + std::to_string(task.dimension) + "-D, the model " +
                                std::to_string(D) + "-D");
  }
  if (task.objects.size() > static_cast<std::size_t>(kMaxObjects)) {
    throw std::invalid_argument("more than " + std::to_string(kMaxObjects) + " task objects");
  }
  OfflineTask<D> out;
  for (std::size_t h = 0; h < 2; ++h) {
    out.start[h] = TaskFrame<double, D>::at(task.start[h]);
    out.end[h] = TaskFrame<double, D>::at(task.end[h]);
  }
  for (std::size_t i = 0; i < task.objects.size(); ++i) {
    Mat<double, D, D> rotation = Mat<double, D, D>::Identity();
    if constexpr (D == 3) rotation = task.objects[i].orientation.normalized().toRotationMatrix();
    out.objects[i] = TaskFrame<double, D>::fixed(rotation, task.objects[i].position);
  }
  out.object_count = task.objects.size();
  return out;
}

}  // namespace birp::offline
