#include <array>
#include <cmath>
#include <limits>
#include <offline/motive_take.hpp>
#include <offline/text_fields.hpp>
#include <offline/whole_file.hpp>
#include <sstream>
#include <stdexcept>

namespace birp::offline {

namespace {

// The seven data columns of one rigid body, in the order MotiveTake::samples stores them.
constexpr std::array<std::pair<const char*, const char*>, 7> kBodyColumns{{{"Rotation", "X"},
                                                                           {"Rotation", "Y"},
                                                                           {"Rotation", "Z"},
                                                                           {"Rotation", "W"},
                                                                           {"Position", "X"},
                                                                           {"Position", "Y"},
                                                                           {"Position", "Z"}}};

double metres_per(const std::string& units, const std::string& where) {
  if (units == "Millimeters") return 1e-3;
  if (units == "Centimeters") return 1e-2;
  if (units == "Meters") return 1.0;
  throw std::invalid_argument(where + ": length units '" + units +
                              "' (Millimeters, Centimeters or Meters expected)");
}

}  // namespace

MotiveTake read_motive_take(const std::filesystem::path& path,
                            const std::vector<std::string>& bodies) {
  return parse_motive_take(read_whole_file(path), path.string(), bodies);
}

MotiveTake parse_motive_take(std::string_view bytes, const std::string& source,
                             const std::vector<std::string>& bodies) {
  std::istringstream in{std::string(bytes)};
  MotiveTake take;
  take.source = source;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(std::move(line));
  const auto at = [&](std::size_t i) { return take.source + ":" + std::to_string(i + 1); };
  const auto fail = [&](std::size_t i, const std::string& what) {
    throw std::invalid_argument(at(i) + ": " + what);
  };
  if (lines.empty()) throw std::invalid_argument(take.source + ": empty file");
  if (lines[0].rfind("\xEF\xBB\xBF", 0) == 0) lines[0].erase(0, 3);

  // Line 1: key,value,key,value,...
  const std::vector<std::string_view> info = split_fields(lines[0]);
  if (info.empty() || info[0] != "Format Version") {
    fail(0, "not a Motive CSV export (line 1 does not start with 'Format Version')");
  }
  for (std::size_t i = 0; i + 1 < info.size(); i += 2)
    take.info[std::string(info[i])] = std::string(info[i + 1]);
  const auto value = [&](const std::string& key) {
    const auto it = take.info.find(key);
    if (it == take.info.end()) fail(0, "line 1 has no '" + key + "'");
    return it->second;
  };
  if (value("Rotation Type") != "Quaternion") {
    fail(0, "rotation type '" + value("Rotation Type") +
                "': export the take with Rotation Type = Quaternion");
  }
  take.length_units = value("Length Units");
  take.metres_per_unit = metres_per(take.length_units, at(0));
  const std::string rate_key =
      take.info.count("Export Frame Rate") != 0 ? "Export Frame Rate" : "Capture Frame Rate";
  if (!parse_number(value(rate_key), take.frame_rate) || !(take.frame_rate > 0.0) ||
      !std::isfinite(take.frame_rate)) {
    fail(0, rate_key + " '" + value(rate_key) + "' is not a positive number");
  }

  // The header rows, recognised by their second field; the data header by "Frame,Time...".
  std::size_t axis_row = 0;
  std::size_t type_row = 0;
  std::size_t name_row = 0;
  std::size_t kind_row = 0;
  for (std::size_t i = 1; i < lines.size() && axis_row == 0; ++i) {
    const std::vector<std::string_view> f = split_fields(lines[i]);
    if (f.size() < 2) continue;
    if (f[0] == "Frame" && f[1].rfind("Time", 0) == 0) axis_row = i;
    if (f[0].empty() && f[1] == "Type") type_row = i;
    if (f[0].empty() && f[1] == "Name") name_row = i;
    if (f[0].empty() && f[1].empty() && f.size() > 2) kind_row = i;
  }
  if (axis_row == 0) fail(lines.size() - 1, "no 'Frame,Time' header line: not a Motive export?");
  if (type_row == 0 || name_row == 0 || kind_row == 0) {
    fail(axis_row, "the Type, Name and Rotation/Position header rows must precede this line");
  }
  const std::vector<std::string_view> types = split_fields(lines[type_row]);
  const std::vector<std::string_view> names = split_fields(lines[name_row]);
  const std::vector<std::string_view> kinds = split_fields(lines[kind_row]);
  const std::vector<std::string_view> axes = split_fields(lines[axis_row]);
  const std::size_t columns = axes.size();
  std::map<std::string, std::array<std::size_t, 7>> body_columns;
  std::map<std::string, std::size_t> repeated;  // a name given to two bodies: its second column
  for (std::size_t c = 2; c < columns; ++c) {
    if (c >= types.size() || c >= names.size() || c >= kinds.size()) break;
    if (types[c] != "Rigid Body") continue;
    const std::string name(names[c]);
    if (body_columns.count(name) == 0) {
      body_columns[name].fill(0);
      take.rigid_bodies.push_back(name);
    }
    for (std::size_t k = 0; k < kBodyColumns.size(); ++k) {
      if (kinds[c] == kBodyColumns[k].first && axes[c] == kBodyColumns[k].second) {
        if (body_columns[name][k] != 0) repeated.emplace(name, c);
        body_columns[name][k] = c;
      }
    }
  }
  for (const std::string& body : bodies) {
    const auto it = body_columns.find(body);
    if (it == body_columns.end()) {
      std::string known;
      for (const std::string& b : take.rigid_bodies)
        known += (known.empty() ? "" : ", ") + b;
      fail(name_row, "no rigid body '" + body + "' (rigid bodies: " + known + ")");
    }
    // Which of the two was meant cannot be told: taking either would be a silent guess.
    if (const auto twice = repeated.find(body); twice != repeated.end()) {
      fail(name_row, "two rigid bodies are named '" + body + "' (the second from column " +
                         std::to_string(twice->second + 1) + "): rename one in Motive");
    }
    for (std::size_t k = 0; k < kBodyColumns.size(); ++k) {
      if (it->second[k] == 0) {
        fail(axis_row, "rigid body '" + body + "' has no " + kBodyColumns[k].first + " " +
                           kBodyColumns[k].second + " column");
      }
    }
  }

  // Data rows.
  std::vector<std::vector<std::array<double, 7>>> rows(bodies.size());
  double first_time = 0.0;
  for (std::size_t i = axis_row + 1; i < lines.size(); ++i) {
    const std::vector<std::string_view> f = split_fields(lines[i]);
    if (f.size() == 1 && f[0].empty()) continue;
    if (f.size() != columns) {
      fail(i, std::to_string(f.size()) + " fields, the header has " + std::to_string(columns) +
                  " (truncated file?)");
    }
    double frame = 0.0;
    double time = 0.0;
    // Within the integers a double holds exactly, so that the conversion below is defined (a
    // frame of 1e50 was undefined behaviour: found by the Motive fuzz target).
    if (!parse_number(f[0], frame) || frame != std::floor(frame) || frame < 0.0 ||
        frame > 9007199254740992.0) {
      fail(i, "frame number '" + std::string(f[0]) + "' is not an integer in [0, 2^53]");
    }
    if (!parse_number(f[1], time)) fail(i, "time '" + std::string(f[1]) + "' is not a number");
    if (take.frame.empty()) first_time = time;
    const long frame_number = static_cast<long>(frame);
    if (!take.frame.empty() && frame_number <= take.frame.back()) {
      fail(i, "frame " + std::to_string(frame_number) + " does not follow frame " +
                  std::to_string(take.frame.back()));
    }
    take.frame.push_back(frame_number);
    const double t = static_cast<double>(frame_number - take.frame.front()) / take.frame_rate;
    // The time column is truncated to milliseconds: it may lag frame / rate by up to 1 ms.
    if (std::abs((time - first_time) - t) > 1.5e-3) {
      fail(i, "time " + std::string(f[1]) + " s disagrees with frame " + std::string(f[0]) +
                  " at " + format_number(take.frame_rate) + " Hz");
    }
    take.time.push_back(t);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      std::array<double, 7> sample{};
      const std::array<std::size_t, 7>& cols = body_columns[bodies[b]];
      for (std::size_t k = 0; k < 7; ++k) {
        const std::string_view cell = f[cols[k]];
        if (cell.empty()) {
          sample[k] = std::numeric_limits<double>::quiet_NaN();
        } else if (!parse_number(cell, sample[k]) || !std::isfinite(sample[k])) {
          fail(i, "column " + std::to_string(cols[k] + 1) + " (" + bodies[b] + " " +
                      kBodyColumns[k].first + " " + kBodyColumns[k].second + "): '" +
                      std::string(cell) + "' is not a number");
        }
      }
      rows[b].push_back(sample);
    }
  }
  if (take.frame.size() < 2) fail(lines.size() - 1, "fewer than two data rows");
  if (const auto it = take.info.find("Total Exported Frames"); it != take.info.end()) {
    double expected = 0.0;
    if (parse_number(it->second, expected) && expected != static_cast<double>(take.frame.size())) {
      fail(lines.size() - 1, std::to_string(take.frame.size()) + " data rows, line 1 says " +
                                 it->second + " exported frames (truncated file?)");
    }
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    Eigen::Matrix<double, 7, Eigen::Dynamic> m(7, static_cast<Eigen::Index>(rows[b].size()));
    for (std::size_t t = 0; t < rows[b].size(); ++t) {
      for (std::size_t k = 0; k < 7; ++k)
        m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(t)) = rows[b][t][k];
    }
    take.samples[bodies[b]] = std::move(m);
  }
  return take;
}

}  // namespace birp::offline
