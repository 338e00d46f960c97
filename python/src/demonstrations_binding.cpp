// birp.Demonstrations and its readers and writers: canonical CSV/NPY, Motive takes, synthetic sets.
#include <offline/demonstration_file.hpp>
#include <offline/demonstration_table.hpp>
#include <offline/motive_import.hpp>
#include <offline/motive_take.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "numpy_arrays.hpp"

namespace birp::python {

namespace py = pybind11;
using offline::BodyTrack;
using offline::DemonstrationSet;

namespace {

BodyTrack track_from(const py::dict& demo, const std::string& key,
                     const std::string& orientation_key, const std::string& name, int dimension,
                     Eigen::Index samples) {
  BodyTrack track;
  track.position = columns_from(demo[key.c_str()], name, dimension);
  if (track.position.cols() != samples) {
    throw py::value_error(name + ": " + std::to_string(track.position.cols()) +
                          " samples, time has " + std::to_string(samples));
  }
  if (demo.contains(orientation_key)) {
    track.orientation =
        quaternions_from(demo[orientation_key.c_str()], name + " orientation", samples);
  }
  return track;
}

py::dict demo_dict(const DemonstrationSet& set, std::size_t i) {
  const offline::Demonstration& d = set.demos.at(i);
  py::dict out;
  out["id"] = d.id;
  out["time"] = array_of(
      Eigen::Map<const Eigen::VectorXd>(d.time.data(), static_cast<Eigen::Index>(d.time.size())));
  const char* names[] = {"left", "right"};
  for (std::size_t h = 0; h < 2; ++h) {
    out[names[h]] = rows_of(d.arm[h].position);
    if (set.has_orientation) {
      out[(std::string(names[h]) + "_orientation").c_str()] = quaternion_rows(d.arm[h].orientation);
    }
  }
  py::dict objects;
  py::dict orientations;
  for (std::size_t j = 0; j < set.object_names.size(); ++j) {
    objects[set.object_names[j].c_str()] = rows_of(d.objects[j].position);
    if (set.has_orientation) {
      orientations[set.object_names[j].c_str()] = quaternion_rows(d.objects[j].orientation);
    }
  }
  out["objects"] = objects;
  if (set.has_orientation) out["object_orientations"] = orientations;
  return out;
}

// From a list of dicts in demo_dict's layout; offline::validate checks what is left.
DemonstrationSet set_from(const py::list& demos, const std::vector<std::string>& object_names,
                          int dimension) {
  if (dimension != 2 && dimension != 3) throw py::value_error("dimension must be 2 or 3");
  DemonstrationSet set;
  set.dimension = dimension;
  set.object_names = object_names;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const auto demo = demos[i].cast<py::dict>();
    const std::string where = "demonstration " + std::to_string(i);
    offline::Demonstration d;
    d.id = demo.contains("id") ? demo["id"].cast<int>() : static_cast<int>(i);
    const Eigen::VectorXd time = any_vector_from(demo["time"], where + " time");
    d.time.assign(time.data(), time.data() + time.size());
    d.arm[0] =
        track_from(demo, "left", "left_orientation", where + " left", dimension, time.size());
    d.arm[1] =
        track_from(demo, "right", "right_orientation", where + " right", dimension, time.size());
    const py::dict objects =
        demo.contains("objects") ? demo["objects"].cast<py::dict>() : py::dict();
    const py::dict orientations = demo.contains("object_orientations")
                                      ? demo["object_orientations"].cast<py::dict>()
                                      : py::dict();
    if (objects.size() != object_names.size()) {
      throw py::value_error(where + ": " + std::to_string(objects.size()) + " objects, " +
                            std::to_string(object_names.size()) + " object names");
    }
    for (const std::string& name : object_names) {
      py::dict one;
      if (!objects.contains(name)) throw py::value_error(where + ": no object '" + name + "'");
      one["position"] = objects[name.c_str()];
      if (orientations.contains(name)) one["orientation"] = orientations[name.c_str()];
      d.objects.push_back(track_from(one, "position", "orientation", where + " object " + name,
                                     dimension, time.size()));
    }
    set.demos.push_back(std::move(d));
  }
  set.has_orientation = !set.demos.empty() && !set.demos.front().arm[0].orientation.empty();
  offline::validate(set);
  return set;
}

DemonstrationSet import_motive_file(const std::filesystem::path& path, const std::string& left,
                                    const std::string& right,
                                    const std::vector<std::string>& objects,
                                    const std::optional<std::string>& segments,
                                    const std::string& rotation, const std::vector<double>& offset,
                                    double max_gap, double rest_speed, double rest_time) {
  offline::MotiveImportOptions options;
  options.left = left;
  options.right = right;
  for (const std::string& spec : objects)
    options.objects.push_back(offline::parse_motive_object(spec));
  options.mapping.rotation = offline::parse_rotation(rotation);
  if (offset.size() != 3) throw py::value_error("offset: expected 3 numbers (x, y, z)");
  options.mapping.offset =
      Eigen::Vector3d(finite_number(offset[0], "offset"), finite_number(offset[1], "offset"),
                      finite_number(offset[2], "offset"));
  options.max_gap = finite_number(max_gap, "max_gap");
  const offline::MotiveTake take = offline::read_motive_take(path, offline::motive_bodies(options));
  DemonstrationSet set = offline::import_motive(take, options);
  if (!segments) return set;
  offline::RestRule rule;
  rule.rest_speed = finite_number(rest_speed, "rest_speed");
  rule.min_rest = finite_number(rest_time, "rest_time");
  return offline::segment_take(set, *segments, rule).set;
}

// The canonical table (docs/demonstrations.md) as a numpy structured array, one record per sample:
// the layout of the .npy files (`demo` an integer, the other fields float64).
py::array table_records(const DemonstrationSet& set) {
  const offline::Table table = offline::to_table(set);
  py::list fields;
  for (const std::string& name : table.columns)
    fields.append(py::make_tuple(name, name == "demo" ? "<i8" : "<f8"));
  const py::module_ np = py::module_::import("numpy");
  py::object records = np.attr("empty")(table.values.rows(), np.attr("dtype")(fields));
  for (std::size_t j = 0; j < table.columns.size(); ++j) {
    records[py::str(table.columns[j])] = array_of(table.values.col(static_cast<Eigen::Index>(j)));
  }
  return records;
}

DemonstrationSet from_records(const py::array& records) {
  const py::object names = records.dtype().attr("names");
  if (names.is_none()) throw py::type_error("records: expected a structured array (named fields)");
  offline::Table table;
  for (const py::handle name : names)
    table.columns.push_back(name.cast<std::string>());
  const Eigen::Index rows = records.size();
  table.values.resize(rows, static_cast<Eigen::Index>(table.columns.size()));
  for (std::size_t j = 0; j < table.columns.size(); ++j) {
    const std::string& name = table.columns[j];
    table.values.col(static_cast<Eigen::Index>(j)) =
        any_vector_from(records[py::str(name)], "records field " + name);
  }
  offline::check_column_names(table.columns, "records");
  return offline::from_table(table, "records");
}

}  // namespace

void bind_demonstrations(py::module_& m) {
  py::class_<DemonstrationSet>(m, "Demonstrations",
                               "Demonstrations of one task (docs/demonstrations.md): per "
                               "demonstration a time vector and both hands' (and the objects') "
                               "positions, time-major (n, D), robot frame, SI units.")
      .def(py::init(&set_from), py::arg("demos"),
           py::arg("object_names") = std::vector<std::string>{}, py::arg("dimension") = 3,
           "From a list of dicts with 'time' (n,), 'left' and 'right' (n, D), optionally\n"
           "'left_orientation', 'right_orientation' (n, 4: qx, qy, qz, qw), 'objects' {name: (n, "
           "D)}\n"
           "and 'object_orientations'. Raises ValueError naming the first inconsistency.")
      .def_static("from_records", &from_records, py::arg("records"),
                  "From a structured array in the canonical table's layout (what np.load gives\n"
                  "for a .npy demonstration file: fields demo, time, left_x, ...).")
      .def("to_records", &table_records,
           "The canonical table as a structured array, one record per sample (the .npy layout).")
      .def_readonly("dimension", &DemonstrationSet::dimension)
      .def_readonly("has_orientation", &DemonstrationSet::has_orientation)
      .def_readonly("object_names", &DemonstrationSet::object_names)
      .def("__len__", [](const DemonstrationSet& s) { return s.demos.size(); })
      .def(
          "__getitem__",
          [](const DemonstrationSet& s, py::ssize_t i) {
            const auto n = static_cast<py::ssize_t>(s.demos.size());
            if (i < 0) i += n;
            if (i < 0 || i >= n) throw py::index_error("demonstration index out of range");
            return demo_dict(s, static_cast<std::size_t>(i));
          },
          "Demonstration i as a dict in the constructor's layout (copies).")
      .def(
          "save",
          [](const DemonstrationSet& s, const std::filesystem::path& path) {
            offline::write_demonstrations(s, path);
          },
          py::arg("path"), "Writes the canonical .csv or .npy file (atomically).")
      .def("__repr__", [](const DemonstrationSet& s) {
        return "<birp.Demonstrations: " + std::to_string(s.demos.size()) + " demonstrations, " +
               std::to_string(s.dimension) + "-D" +
               (s.has_orientation ? ", with orientation" : "") + ">";
      });

  m.def("load_demonstrations", &offline::read_demonstrations, py::arg("path"),
        "Reads canonical demonstrations (.csv or .npy, docs/demonstrations.md).");
  m.def("import_motive", &import_motive_file, py::arg("path"), py::arg("left"), py::arg("right"),
        py::arg("objects") = std::vector<std::string>{}, py::arg("segments") = std::nullopt,
        py::arg("rotation") = "yup-to-zup", py::arg("offset") = std::vector<double>{0, 0, 0},
        py::arg("max_gap") = 0.1, py::arg("rest_speed") = 0.05, py::arg("rest_time") = 0.4,
        "An OptiTrack Motive CSV take, as `birp import motive` reads it: rigid bodies by name\n"
        "(objects 'BODY' or 'BODY=NAME'), segments None (one demonstration), 'auto' or\n"
        "'B:E,...' (s).");
  m.def(
      "synthesize",
      [](const std::string& kind, std::optional<int> demos, std::optional<std::uint64_t> seed) {
        // The paper's fixed sets: an argument that could not change them must not look as if it
        // did.
        if (offline::is_fixed_synthetic_set(kind) && (demos || seed)) {
          throw py::value_error("demos and seed are for pouring and box");
        }
        return offline::synthetic_demonstrations(kind,
                                                 demos.value_or(offline::kDefaultSyntheticDemos),
                                                 seed.value_or(offline::kDefaultSyntheticSeed));
      },
      py::arg("kind"), py::arg("demos") = std::nullopt, py::arg("seed") = std::nullopt,
      "The synthetic demonstrations of `birp synth`: bezier2d, bezier3d (the paper's), pouring\n"
      "and box (demos, seed: default 6, 1).");
}

}  // namespace birp::python
