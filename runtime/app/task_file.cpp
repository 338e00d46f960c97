#include "task_file.hpp"

#include <cmath>
#include <drivers/bounded_file.hpp>

#include <nlohmann/json.hpp>

namespace birp::runtime::app {
namespace {

// A task is a few hundred bytes; the bound keeps a device or a huge file from being read.
constexpr std::size_t kMaxTaskBytes = std::size_t{1} << 20U;

// The fields are checked before they are read, so that nlohmann::json never throws past here.
class TaskReader {
 public:
  explicit TaskReader(const std::string& path) : path_(path) {}

  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }

  void fail(const std::string& field, const std::string& what) {
    if (ok()) error_ = path_ + ": " + field + ": " + what;
  }

  [[nodiscard]] const nlohmann::json* member(const nlohmann::json& object, const char* key,
                                             const std::string& field) {
    if (!ok()) return nullptr;
    if (!object.is_object() || !object.contains(key)) {
      fail(field, "is missing");
      return nullptr;
    }
    return &object[key];
  }

  template <int N>
  [[nodiscard]] bool numbers(const nlohmann::json* array, const std::string& field,
                             Vec<double, N>& out) {
    if (array == nullptr) return false;
    if (!array->is_array() || array->size() != static_cast<std::size_t>(N)) {
      fail(field, "must be an array of " + std::to_string(N) + " numbers");
      return false;
    }
    for (int i = 0; i < N; ++i) {
      const nlohmann::json& x = (*array)[static_cast<std::size_t>(i)];
      if (!x.is_number() || !std::isfinite(x.get<double>())) {
        fail(field, "must be an array of " + std::to_string(N) + " finite numbers");
        return false;
      }
      out[i] = x.get<double>();
    }
    return true;
  }

 private:
  std::string path_;
  std::string error_;
};

void read_objects(TaskReader& r, const nlohmann::json& task, RuntimeOptions& o) {
  o.objects.clear();
  if (!task.contains("objects")) return;
  const nlohmann::json& objects = task["objects"];
  if (!objects.is_array()) return r.fail("objects", "must be an array");
  for (std::size_t i = 0; i < objects.size() && r.ok(); ++i) {
    const std::string field = "objects[" + std::to_string(i) + "]";
    ObjectFrame object;
    if (!r.numbers(r.member(objects[i], "position", field + ".position"), field + ".position",
                   object.position)) {
      return;
    }
    if (objects[i].contains("orientation")) {
      Vec<double, 4> q;  // x, y, z, w as the file writes it
      if (!r.numbers(&objects[i]["orientation"], field + ".orientation", q)) return;
      const std::optional<Eigen::Quaterniond> orientation = unit_quaternion(q);
      if (!orientation) {
        return r.fail(field + ".orientation", "is not a unit quaternion [qx, qy, qz, qw]");
      }
      object.orientation = *orientation;
    }
    o.objects.push_back(object);
  }
}

}  // namespace

bool read_task_file(const std::string& path, RuntimeOptions& o, std::string& error) {
  std::string text;
  if (!drivers::read_bounded_file(path.c_str(), kMaxTaskBytes, text, error)) {
    error = "cannot read the task: " + error;
    return false;
  }
  return parse_task_file(text, path, o, error);
}

bool parse_task_file(std::string_view text, const std::string& path, RuntimeOptions& o,
                     std::string& error) {
  nlohmann::json task;
  try {
    task = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, a number out of range
    error = path + ": not JSON: " + e.what();
    return false;
  }
  TaskReader r(path);
  if (const nlohmann::json* dimension = r.member(task, "dimension", "dimension");
      dimension != nullptr && *dimension != 3) {
    r.fail("dimension", "the runtime runs 3-D models, this task is " + dimension->dump() + "-D");
  }
  for (const auto& [key, frames] : {std::pair{"start", &o.start}, std::pair{"end", &o.end}}) {
    const nlohmann::json* hands = r.member(task, key, key);
    for (const Arm a : {Arm::Left, Arm::Right}) {
      const char* arm = a == Arm::Left ? "left" : "right";
      const std::string field = std::string(key) + "." + arm;
      Vec<double, 3> position;
      if (hands != nullptr && r.numbers(r.member(*hands, arm, field), field, position)) {
        (*frames)[index(a)] = position;
      }
    }
  }
  if (r.ok()) read_objects(r, task, o);
  error = r.error();
  return r.ok();
}

}  // namespace birp::runtime::app
