#include <algorithm>
#include <cmath>
#include <offline/demonstration_table.hpp>
#include <stdexcept>

namespace birp::offline {

void check_column_names(const std::vector<std::string>& columns, const std::string& source) {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string& name = columns[c];
    const std::string which = source + ": column " + std::to_string(c + 1);
    if (name.empty()) throw std::invalid_argument(which + " has no name");
    const bool printable = std::all_of(name.begin(), name.end(), [](char ch) {
      return ch >= ' ' && ch <= '~' && ch != ',' && ch != '\'' && ch != '"' && ch != '\\';
    });
    if (!printable) {
      throw std::invalid_argument(which + ": its name is not printable ASCII (without commas, " +
                                  "quotes or backslashes)");
    }
    if (std::find(columns.begin(), columns.begin() + static_cast<std::ptrdiff_t>(c), name) !=
        columns.begin() + static_cast<std::ptrdiff_t>(c)) {
      throw std::invalid_argument(which + ": '" + name + "' is named twice");
    }
  }
}

namespace {

constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
constexpr std::array<const char*, 4> kQuaternion{"qx", "qy", "qz", "qw"};

std::vector<std::string> body_names(const DemonstrationSet& set) {
  std::vector<std::string> names{"left", "right"};
  names.insert(names.end(), set.object_names.begin(), set.object_names.end());
  return names;
}

const BodyTrack& body(const Demonstration& demo, std::size_t b) {
  return b < 2 ? demo.arm[b] : demo.objects[b - 2];
}
BodyTrack& body(Demonstration& demo, std::size_t b) {
  return b < 2 ? demo.arm[b] : demo.objects[b - 2];
}

// The columns one body occupies, in order.
std::vector<std::string> body_columns(const std::string& name, int dimension, bool orientation) {
  std::vector<std::string> out;
  for (int a = 0; a < dimension; ++a)
    out.push_back(name + "_" + kAxes[static_cast<std::size_t>(a)]);
  if (orientation) {
    for (const char* q : kQuaternion)
      out.push_back(name + "_" + q);
  }
  return out;
}

}  // namespace

Table to_table(const DemonstrationSet& set) {
  Table table;
  table.columns = {"demo", "time"};
  const std::vector<std::string> names = body_names(set);
  for (const std::string& name : names) {
    for (std::string& c : body_columns(name, set.dimension, set.has_orientation))
      table.columns.push_back(std::move(c));
  }
  Eigen::Index rows = 0;
  for (const Demonstration& demo : set.demos)
    rows += static_cast<Eigen::Index>(demo.samples());
  table.values.resize(rows, static_cast<Eigen::Index>(table.columns.size()));
  Eigen::Index row = 0;
  for (const Demonstration& demo : set.demos) {
    for (std::size_t t = 0; t < demo.samples(); ++t, ++row) {
      const auto sample = static_cast<Eigen::Index>(t);
      Eigen::Index col = 0;
      table.values(row, col++) = demo.id;
      table.values(row, col++) = demo.time[t];
      for (std::size_t b = 0; b < names.size(); ++b) {
        const BodyTrack& track = body(demo, b);
        for (int a = 0; a < set.dimension; ++a)
          table.values(row, col++) = track.position(a, sample);
        if (set.has_orientation) {
          const Eigen::Quaterniond& q = track.orientation[t];
          for (const double v : {q.x(), q.y(), q.z(), q.w()})
            table.values(row, col++) = v;
        }
      }
    }
  }
  return table;
}

DemonstrationSet from_table(const Table& table, const std::string& source) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(source + ": " + what);
  };
  const std::vector<std::string>& cols = table.columns;
  if (cols.size() < 2 || cols[0] != "demo" || cols[1] != "time") {
    fail("the first columns must be 'demo,time' (docs/demonstrations.md)");
  }
  // Bodies in order of appearance: the prefix before the last '_' of each column.
  DemonstrationSet set;
  std::vector<std::string> names;
  for (std::size_t c = 2; c < cols.size(); ++c) {
    const std::size_t cut = cols[c].rfind('_');
    if (cut == std::string::npos || cut == 0) fail("column '" + cols[c] + "' is not <body>_<axis>");
    const std::string name = cols[c].substr(0, cut);
    if (names.empty() || names.back() != name) names.push_back(name);
  }
  if (names.size() < 2 || names[0] != "left" || names[1] != "right") {
    fail("the bodies must start with 'left' then 'right'");
  }
  const auto count = [&](const std::string& name) {
    return static_cast<int>(std::count_if(cols.begin(), cols.end(), [&](const std::string& c) {
      return c.rfind(name + "_", 0) == 0 && c.find('_', name.size() + 1) == std::string::npos;
    }));
  };
  const int left_columns = count("left");
  set.has_orientation = left_columns == 7;
  set.dimension = set.has_orientation ? 3 : left_columns;
  if (set.dimension != 2 && set.dimension != 3) {
    fail("'left' has " + std::to_string(left_columns) + " columns (2, 3 or 7 expected)");
  }
  std::size_t expected_columns = 2;
  for (std::size_t b = 0; b < names.size(); ++b) {
    const std::vector<std::string> want =
        body_columns(names[b], set.dimension, set.has_orientation);
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (expected_columns + i >= cols.size() || cols[expected_columns + i] != want[i]) {
        fail("expected column '" + want[i] + "' (every body has the same columns, in order)");
      }
    }
    expected_columns += want.size();
    if (b >= 2) set.object_names.push_back(names[b]);
  }
  if (expected_columns != cols.size()) fail("unexpected columns after the bodies");
  if (table.values.cols() != static_cast<Eigen::Index>(cols.size())) {
    fail("the values do not have one entry per column");
  }
  // Rows grouped by demonstration id.
  const Eigen::Index rows = table.values.rows();
  Eigen::Index begin = 0;
  while (begin < rows) {
    const double id = table.values(begin, 0);
    if (!std::isfinite(id) || id != std::floor(id) || std::abs(id) > 1e9) {
      fail("row " + std::to_string(begin + 1) + ": demo id is not an integer");
    }
    for (const Demonstration& d : set.demos) {
      if (d.id == static_cast<int>(id)) {
        fail("rows of demo " + std::to_string(d.id) + " are not contiguous");
      }
    }
    Eigen::Index end = begin;
    while (end < rows && table.values(end, 0) == id)
      ++end;
    Demonstration demo;
    demo.id = static_cast<int>(id);
    const auto n = end - begin;
    for (Eigen::Index r = begin; r < end; ++r)
      demo.time.push_back(table.values(r, 1));
    demo.objects.resize(set.object_names.size());
    Eigen::Index col = 2;
    for (std::size_t b = 0; b < names.size(); ++b) {
      BodyTrack& track = body(demo, b);
      track.position = table.values.block(begin, col, n, set.dimension).transpose();
      col += set.dimension;
      if (set.has_orientation) {
        for (Eigen::Index r = begin; r < end; ++r) {
          // Eigen's constructor order is (w, x, y, z); the columns are qx, qy, qz, qw.
          track.orientation.emplace_back(table.values(r, col + 3), table.values(r, col),
                                         table.values(r, col + 1), table.values(r, col + 2));
        }
        col += 4;
      }
    }
    set.demos.push_back(std::move(demo));
    begin = end;
  }
  try {
    validate(set);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  return set;
}

}  // namespace birp::offline
