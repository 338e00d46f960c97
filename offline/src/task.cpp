#include <offline/arm_pose.hpp>
#include <offline/json_array.hpp>
#include <offline/output_set.hpp>
#include <offline/task.hpp>
#include <offline/whole_file.hpp>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace birp::offline {

namespace {

std::size_t object_index(const DemonstrationSet& set, const std::string& body) {
  for (std::size_t i = 0; i < set.object_names.size(); ++i) {
    if (set.object_names[i] == body) return i;
  }
  throw std::invalid_argument("the demonstrations have no object '" + body + "'");
}

TaskObject object_pose(const DemonstrationSet& set, const Demonstration& demo,
                       const ObjectSpec& spec) {
  const BodyTrack& track = demo.objects[object_index(set, spec.body)];
  const Eigen::Index t = spec.at_end ? track.position.cols() - 1 : 0;
  TaskObject o{spec.label(), track.position.col(t), Eigen::Quaterniond::Identity()};
  if (!track.orientation.empty()) o.orientation = track.orientation[static_cast<std::size_t>(t)];
  return o;
}

Eigen::VectorXd vector_from(const nlohmann::json& j, int size, const std::string& what) {
  if (!j.is_array() || j.size() != static_cast<std::size_t>(size)) {
    throw std::invalid_argument(what + ": expected " + std::to_string(size) + " numbers");
  }
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) {
    const nlohmann::json& x = j[static_cast<std::size_t>(i)];
    if (!x.is_number()) throw std::invalid_argument(what + ": not a number");
    v[i] = x.get<double>();
  }
  if (!v.allFinite()) throw std::invalid_argument(what + ": not finite");
  return v;
}

// [qx, qy, qz, qw], a unit quaternion to kQuaternionNormTolerance.
Eigen::Quaterniond quaternion_from(const nlohmann::json& j, const std::string& what) {
  const Eigen::VectorXd q = vector_from(j, 4, what);
  if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
    throw std::invalid_argument(what + " is not a unit quaternion [qx, qy, qz, qw]");
  }
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
}

nlohmann::json quaternion_json(const Eigen::Quaterniond& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}

// The normalised sum of sign-aligned quaternions: the mean of a tight set.
struct QuaternionSum {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  void add(const Eigen::Quaterniond& q) {
    sum += q.coeffs().dot(sum) < 0 ? -q.coeffs() : q.coeffs();
  }
  [[nodiscard]] Eigen::Quaterniond mean() const {
    Eigen::Quaterniond q;
    q.coeffs() = sum.normalized();
    return q;
  }
};

}  // namespace

Task demonstration_task(const DemonstrationSet& set, std::size_t demo,
                        const std::vector<ObjectSpec>& objects) {
  const Demonstration& d = set.demos.at(demo);
  Task task;
  task.dimension = set.dimension;
  for (std::size_t h = 0; h < 2; ++h) {
    task.start[h] = d.arm[h].position.col(0);
    task.end[h] = d.arm[h].position.col(d.arm[h].position.cols() - 1);
    if (set.has_orientation && !d.arm[h].orientation.empty()) {
      task.start_orientation[h] = d.arm[h].orientation.front();
      task.end_orientation[h] = d.arm[h].orientation.back();
    }
  }
  task.has_hand_orientation = set.has_orientation && set.dimension == 3;
  for (const ObjectSpec& spec : objects)
    task.objects.push_back(object_pose(set, d, spec));
  return task;
}

Task mean_task(const DemonstrationSet& set, const std::vector<ObjectSpec>& objects) {
  Task mean = demonstration_task(set, 0, objects);
  std::vector<QuaternionSum> objects_orientation(objects.size());
  std::array<QuaternionSum, 2> start_orientation;
  std::array<QuaternionSum, 2> end_orientation;
  for (std::size_t i = 0; i < set.demos.size(); ++i) {
    const Task t = demonstration_task(set, i, objects);
    for (std::size_t h = 0; h < 2; ++h) {
      if (i > 0) {
        mean.start[h] += t.start[h];
        mean.end[h] += t.end[h];
      }
      start_orientation[h].add(t.start_orientation[h]);
      end_orientation[h].add(t.end_orientation[h]);
    }
    for (std::size_t o = 0; o < objects.size(); ++o) {
      if (i > 0) mean.objects[o].position += t.objects[o].position;
      objects_orientation[o].add(t.objects[o].orientation);
    }
  }
  const auto n = static_cast<double>(set.demos.size());
  for (std::size_t h = 0; h < 2; ++h) {
    mean.start[h] /= n;
    mean.end[h] /= n;
    mean.start_orientation[h] = start_orientation[h].mean();
    mean.end_orientation[h] = end_orientation[h].mean();
  }
  for (std::size_t o = 0; o < objects.size(); ++o) {
    mean.objects[o].position /= n;
    mean.objects[o].orientation = objects_orientation[o].mean();
  }
  return mean;
}

Task read_task(const std::filesystem::path& path) {
  return parse_task(read_whole_file(path), path.string());
}

Task parse_task(std::string_view text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  Task task;
  try {
    // An integer, checked before it is converted: a float was truncated (2.5 read as 2) and one
    // beyond int's range was undefined behaviour (found by the task fuzz target).
    const nlohmann::json& dimension = j.at("dimension");
    if (!dimension.is_number_integer() || dimension.get<std::int64_t>() < 1 ||
        dimension.get<std::int64_t>() > 16) {
      throw std::invalid_argument(source + ": dimension must be an integer in [1, 16]");
    }
    task.dimension = dimension.get<int>();
    const char* arms[] = {"left", "right"};
    for (std::size_t h = 0; h < 2; ++h) {
      task.start[h] =
          vector_from(j.at("start").at(arms[h]), task.dimension, source + ": start." + arms[h]);
      task.end[h] =
          vector_from(j.at("end").at(arms[h]), task.dimension, source + ": end." + arms[h]);
    }
    // Both or neither: a pose model needs the hands' start and end orientations.
    task.has_hand_orientation = j.contains("start_orientation") || j.contains("end_orientation");
    if (task.has_hand_orientation &&
        !(j.contains("start_orientation") && j.contains("end_orientation"))) {
      throw std::invalid_argument(source + ": start_orientation and end_orientation come together");
    }
    if (task.has_hand_orientation && task.dimension != 3) {
      throw std::invalid_argument(source + ": hand orientations need dimension 3");
    }
    for (std::size_t h = 0; h < 2 && task.has_hand_orientation; ++h) {
      task.start_orientation[h] = quaternion_from(j.at("start_orientation").at(arms[h]),
                                                  source + ": start_orientation." + arms[h]);
      task.end_orientation[h] = quaternion_from(j.at("end_orientation").at(arms[h]),
                                                source + ": end_orientation." + arms[h]);
    }
    if (j.contains("objects")) {
      for (const nlohmann::json& o : j.at("objects")) {
        TaskObject object;
        object.name = o.value("name", "");
        object.position = vector_from(o.at("position"), task.dimension,
                                      source + ": object " + object.name + " position");
        if (o.contains("orientation")) {
          object.orientation = quaternion_from(o.at("orientation"),
                                               source + ": object " + object.name + " orientation");
        }
        task.objects.push_back(std::move(object));
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return task;
}

void write_task(const Task& task, const std::filesystem::path& path) {
  OutputSet outputs;
  stage_task(task, path, outputs);
  outputs.commit();
}

std::string task_json(const Task& task) {
  nlohmann::json j;
  j["dimension"] = task.dimension;
  j["start"] = {{"left", json_array(task.start[0])}, {"right", json_array(task.start[1])}};
  j["end"] = {{"left", json_array(task.end[0])}, {"right", json_array(task.end[1])}};
  if (task.has_hand_orientation) {
    for (const auto& [name, q] : {std::pair{"start_orientation", &task.start_orientation},
                                  std::pair{"end_orientation", &task.end_orientation}}) {
      j[name] = {{"left", quaternion_json((*q)[0])}, {"right", quaternion_json((*q)[1])}};
    }
  }
  j["objects"] = nlohmann::json::array();
  for (const TaskObject& o : task.objects) {
    j["objects"].push_back({{"name", o.name},
                            {"position", json_array(o.position)},
                            {"orientation", quaternion_json(o.orientation)}});
  }
  return j.dump(1);
}

void stage_task(const Task& task, const std::filesystem::path& path, OutputSet& outputs) {
  const std::string text = task_json(task);
  outputs.stage(path, [&](std::ostream& out) { out << text << '\n'; });
}

}  // namespace birp::offline
