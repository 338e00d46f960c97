#include "runtime_config.hpp"

#include <cmath>
#include <drivers/bounded_file.hpp>
#include <filesystem>
#include <string_view>

#include "task_file.hpp"
#include "toml.hpp"

namespace birp::runtime::app {

namespace {

// A configuration is a few kilobytes; a bound keeps a device or a huge file from being read.
constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20U;

std::string format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

// Walks the document, keeping the first error with its place.
class ConfigReader {
 public:
  explicit ConfigReader(std::string path) : path_(std::move(path)) {}

  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }

  void fail(const toml::source_region& where, const std::string& key, const std::string& what) {
    if (!ok()) return;
    error_ = path_ + ":" + std::to_string(where.begin.line) + ":" +
             std::to_string(where.begin.column) + ": " + key + ": " + what;
  }

  // Every key of `table` must be one of `known`: a misspelt key must not silently do nothing.
  void only(const toml::table& table, const std::string& prefix,
            std::initializer_list<std::string_view> known) {
    for (const auto& [key, node] : table) {
      bool found = false;
      for (const std::string_view k : known)
        found = found || key.str() == k;
      if (!found) fail(key.source(), prefix + std::string(key.str()), "unknown key");
    }
  }

  [[nodiscard]] const toml::node* find(const toml::table& table, std::string_view key) const {
    return ok() ? table.get(key) : nullptr;
  }

  // A key naming one of a few values: `parse` maps its text to one (nullopt: none of them).
  template <typename Out, typename Parse>
  void choice(const toml::table& table, std::string_view key, Parse parse, const char* allowed,
              Out& out) {
    const toml::node* node = find(table, key);
    if (node == nullptr) return;
    if (const auto value = parse(node->value<std::string_view>().value_or("")); value) {
      out = *value;
    } else {
      fail(node->source(), std::string(key), std::string("must be ") + allowed);
    }
  }

  void text(const toml::table& table, const std::string& prefix, std::string_view key,
            std::string& out) {
    const toml::node* node = find(table, key);
    if (node == nullptr) return;
    if (const auto* s = node->as_string(); s != nullptr && !s->get().empty()) {
      out = s->get();
    } else {
      fail(node->source(), prefix + std::string(key), "must be a non-empty string");
    }
  }

  void path(const toml::table& table, const std::string& prefix, std::string_view key,
            std::string& out) {
    std::string value;
    text(table, prefix, key, value);
    if (value.empty()) return;
    const std::filesystem::path p(value);
    out = p.is_absolute() ? value : (std::filesystem::path(path_).parent_path() / p).string();
  }

  void flag(const toml::table& table, const std::string& prefix, std::string_view key, bool& out) {
    const toml::node* node = find(table, key);
    if (node == nullptr) return;
    if (const auto* b = node->as_boolean()) {
      out = b->get();
    } else {
      fail(node->source(), prefix + std::string(key), "must be true or false");
    }
  }

  // A number (an integer where `integral`) within `range`.
  [[nodiscard]] bool number(const toml::node& node, const std::string& key, Range range,
                            bool integral, double& out) {
    double value = 0.0;
    if (const auto* i = node.as_integer()) {
      value = static_cast<double>(i->get());
    } else if (const auto* f = node.as_floating_point(); f != nullptr && !integral) {
      value = f->get();
    } else {
      fail(node.source(), key, integral ? "must be an integer" : "must be a number");
      return false;
    }
    if (!std::isfinite(value)) {
      fail(node.source(), key, "must be a finite number");
      return false;
    }
    if (value < range.min || value > range.max) {
      fail(node.source(), key,
           format(value) + " is outside [" + format(range.min) + ", " + format(range.max) + "]");
      return false;
    }
    out = value;
    return true;
  }

  template <typename T>
  void number(const toml::table& table, const std::string& prefix, std::string_view key,
              Range range, T& out) {
    const toml::node* node = find(table, key);
    double value = 0.0;
    if (node != nullptr &&
        number(*node, prefix + std::string(key), range, std::is_integral_v<T>, value)) {
      out = static_cast<T>(value);
    }
  }

  // An array of N numbers (positions within 1 km of the origin).
  template <int N>
  [[nodiscard]] bool numbers(const toml::node& node, const std::string& key, Vec<double, N>& out) {
    const auto* array = node.as_array();
    if (array == nullptr || array->size() != static_cast<std::size_t>(N)) {
      fail(node.source(), key, "must be an array of " + std::to_string(N) + " numbers");
      return false;
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      double value = 0.0;
      if (!number((*array)[i], key, {-1e3, 1e3}, false, value)) return false;
      out[static_cast<int>(i)] = value;
    }
    return true;
  }

  [[nodiscard]] bool vector3(const toml::node& node, const std::string& key, Vec<double, 3>& out) {
    if (const auto* array = node.as_array(); array == nullptr || array->size() != 3) {
      fail(node.source(), key, "must be an array of 3 numbers (x, y, z in m)");
      return false;
    }
    return numbers(node, key, out);
  }

  // [x, y, z] or [x, y, z, qx, qy, qz, qw].
  [[nodiscard]] bool object(const toml::node& node, const std::string& key, ObjectFrame& out) {
    const auto* array = node.as_array();
    if (array != nullptr && array->size() == 7) {
      Vec<double, 7> v;
      if (!numbers(node, key, v)) return false;
      const std::optional<Eigen::Quaterniond> orientation = unit_quaternion(v.tail<4>());
      if (!orientation) {
        fail(node.source(), key, "its quaternion [qx, qy, qz, qw] is not a unit one");
        return false;
      }
      out.position = v.head<3>();
      out.orientation = *orientation;
      return true;
    }
    if (array == nullptr || array->size() != 3) {
      fail(node.source(), key, "must be [x, y, z] or [x, y, z, qx, qy, qz, qw] (m)");
      return false;
    }
    out.orientation = Eigen::Quaterniond::Identity();
    return numbers(node, key, out.position);
  }

 private:
  std::string path_;
  std::string error_;
};

constexpr Range kAnyPositive{1e-9, 1e12};

void read_task(ConfigReader& r, const toml::table& task, RuntimeOptions& o) {
  r.only(task, "task.", {"file", "start_left", "start_right", "end_left", "end_right", "objects"});
  // The task file first, so that the frames given beside it replace its own.
  std::string file;
  r.path(task, "task.", "file", file);
  if (std::string error; !file.empty() && !read_task_file(file, o, error)) {
    r.fail(task.get("file")->source(), "task.file", error);
  }
  const std::array<std::pair<std::string_view, std::optional<Vec<double, 3>>*>, 4> frames{
      {{"start_left", &o.start[index(Arm::Left)]},
       {"start_right", &o.start[index(Arm::Right)]},
       {"end_left", &o.end[index(Arm::Left)]},
       {"end_right", &o.end[index(Arm::Right)]}}};
  for (const auto& [key, frame] : frames) {
    Vec<double, 3> v;
    if (const toml::node* node = r.find(task, key);
        node != nullptr && r.vector3(*node, "task." + std::string(key), v)) {
      *frame = v;
    }
  }
  const toml::node* node = r.find(task, "objects");
  if (node == nullptr) return;
  const auto* objects = node->as_array();
  if (objects == nullptr) {
    r.fail(node->source(), "task.objects", "must be an array of [x, y, z] arrays");
    return;
  }
  o.objects.clear();
  for (std::size_t i = 0; i < objects->size(); ++i) {
    ObjectFrame object;
    if (!r.object((*objects)[i], "task.objects[" + std::to_string(i) + "]", object)) return;
    o.objects.push_back(object);
  }
}

void read_joints(ConfigReader& r, const toml::node& node, RuntimeOptions& o) {
  const auto* joints = node.as_array();
  if (joints == nullptr || !joints->is_array_of_tables() ||
      joints->size() != static_cast<std::size_t>(curi::kArmJoints)) {
    r.fail(node.source(), "joints", "must be 7 [[joints]] tables, shoulder to wrist");
    return;
  }
  std::array<JointSettings, curi::kArmJoints> settings{};
  const auto& description = curi::arm_joints(curi::Side::Left);
  for (std::size_t j = 0; j < settings.size(); ++j) {
    const toml::table& joint = *(*joints)[j].as_table();
    const std::string prefix = "joints[" + std::to_string(j) + "].";
    r.only(joint, prefix,
           {"node_id", "counts_per_radian", "gear_ratio", "offset", "direction", "lower", "upper"});
    // All of them: a drive scaled by a forgotten default would move a joint by the wrong amount.
    for (const std::string_view key :
         {"node_id", "counts_per_radian", "gear_ratio", "offset", "direction", "lower", "upper"}) {
      if (r.ok() && r.find(joint, key) == nullptr) {
        r.fail(joint.source(), prefix + std::string(key), "is required");
      }
    }
    JointSettings& s = settings[j];
    r.number(joint, prefix, "node_id", kNodeId, s.node_id);
    r.number(joint, prefix, "counts_per_radian", kAnyPositive, s.scaling.counts_per_radian);
    r.number(joint, prefix, "gear_ratio", kAnyPositive, s.scaling.gear_ratio);
    r.number(joint, prefix, "offset", {-10.0, 10.0}, s.scaling.offset);
    r.number(joint, prefix, "direction", {-1, 1}, s.scaling.direction);
    // Tighter than the robot description's limits, never wider.
    const Range limits{description[j].lower, description[j].upper};
    r.number(joint, prefix, "lower", limits, s.lower);
    r.number(joint, prefix, "upper", limits, s.upper);
    if (r.ok() && s.scaling.direction == 0) {
      r.fail(joint.get("direction")->source(), prefix + "direction", "must be 1 or -1");
    }
    if (r.ok() && !(s.lower < s.upper)) {
      r.fail(joint.get("upper")->source(), prefix + "upper", "must exceed lower");
    }
  }
  if (r.ok()) o.joints = settings;
}

// Debian 12's toml++ 3.3 reaches __builtin_unreachable() on some non-ASCII characters where
// whitespace may stand (found by the runtime_settings fuzz target; marzer/tomlplusplus#190 and
// #295, fixed upstream after 3.3): undefined behaviour. Every key and value of the file is ASCII,
// so non-ASCII text is refused before toml++ sees it.
bool ascii_only(std::string_view text, const std::string& path, std::string& error) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (const char c : text) {
    if (static_cast<unsigned char>(c) >= 0x80) {
      error = path + ":" + std::to_string(line) + ":" + std::to_string(column) +
              ": non-ASCII text (the configuration is ASCII only)";
      return false;
    }
    ++column;
    if (c == '\n') {
      ++line;
      column = 1;
    }
  }
  return true;
}

}  // namespace

bool read_runtime_config(const std::string& path, RuntimeOptions& o, std::string& error) {
  std::string text;
  if (!drivers::read_bounded_file(path.c_str(), kMaxConfigBytes, text, error)) {
    error = "cannot read the configuration: " + error;
    return false;
  }
  return parse_runtime_config(text, path, o, error);
}

bool parse_runtime_config(std::string_view text, const std::string& path, RuntimeOptions& o,
                          std::string& error) {
  if (!ascii_only(text, path, error)) return false;
  toml::parse_result parsed = toml::parse(text, path);
  if (!parsed) {
    const toml::parse_error& e = parsed.error();
    error = path + ":" + std::to_string(e.source().begin.line) + ":" +
            std::to_string(e.source().begin.column) + ": " + std::string(e.description());
    return false;
  }
  const toml::table& root = parsed.table();
  ConfigReader r(path);
  r.only(root, "",
         {"model",
          "mode",
          "arm",
          "coordination",
          "follower_bus",
          "leader_bus",
          "left_bus",
          "right_bus",
          "cycle_us",
          "horizon",
          "duration",
          "until_finished",
          "log",
          "stale_ms",
          "leader_rate",
          "leader_format",
          "leader_base_id",
          "bitrate",
          "heartbeat_ms",
          "heartbeat_timeout_ms",
          "feedback_miss_limit",
          "realtime",
          "priority",
          "task",
          "joints"});
  r.path(root, "", "model", o.model);
  r.path(root, "", "log", o.log);
  r.text(root, "", "follower_bus", o.follower_bus);
  r.text(root, "", "leader_bus", o.leader_bus);
  r.text(root, "", "left_bus", o.arm_bus[index(Arm::Left)]);
  r.text(root, "", "right_bus", o.arm_bus[index(Arm::Right)]);
  r.choice(root, "mode", robot_mode, "\"leader-follower\" or \"synergistic\"", o.mode);
  r.choice(
      root, "arm",
      [](std::string_view arm) -> std::optional<Arm> {
        if (arm == "left") return Arm::Left;
        if (arm == "right") return Arm::Right;
        return std::nullopt;
      },
      "\"left\" or \"right\"", o.follower);
  r.choice(root, "coordination", online_coordination,
           "\"as-fitted\", \"relative-frames\" or \"independent\"", o.coordination);
  r.choice(
      root, "leader_format",
      [](std::string_view format) -> std::optional<drivers::FrameFormat> {
        if (format == "classic") return drivers::FrameFormat::Classic;
        if (format == "fd") return drivers::FrameFormat::Fd;
        return std::nullopt;
      },
      "\"classic\" or \"fd\"", o.leader_format);
  std::int64_t cycle_us = o.cycle_ns / 1000;
  r.number(root, "", "cycle_us", kCycleUs, cycle_us);
  o.cycle_ns = cycle_us * 1000;
  r.number(root, "", "horizon", kHorizon, o.horizon);
  r.number(root, "", "duration", kAnyPositive, o.duration_s);
  r.flag(root, "", "until_finished", o.until_finished);
  r.number(root, "", "stale_ms", kAnyPositive, o.stale_ms);
  r.number(root, "", "leader_rate", kAnyPositive, o.leader_rate_hz);
  r.number(root, "", "leader_base_id", kLeaderBaseId, o.leader_base_id);
  r.number(root, "", "bitrate", kBitrate, o.bitrate);
  r.number(root, "", "heartbeat_ms", kHeartbeatMs, o.heartbeat_ms);
  r.number(root, "", "heartbeat_timeout_ms", kHeartbeatMs, o.heartbeat_timeout_ms);
  r.number(root, "", "feedback_miss_limit", kFeedbackMissLimit, o.feedback_miss_limit);
  r.flag(root, "", "realtime", o.realtime);
  r.number(root, "", "priority", kPriority, o.priority);
  if (const toml::node* node = r.find(root, "task")) {
    if (const auto* task = node->as_table()) {
      read_task(r, *task, o);
    } else {
      r.fail(node->source(), "task", "must be a table ([task])");
    }
  }
  if (const toml::node* node = r.find(root, "joints")) read_joints(r, *node, o);
  error = r.error();
  if (r.ok()) o.config = path;
  return r.ok();
}

}  // namespace birp::runtime::app
