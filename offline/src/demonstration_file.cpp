#include <offline/csv_table.hpp>
#include <offline/demonstration_file.hpp>
#include <offline/npy_table.hpp>
#include <offline/output_set.hpp>
#include <stdexcept>

namespace birp::offline {

namespace {
bool is_npy(const std::filesystem::path& path) {
  return path.extension() == ".npy";
}
void check_extension(const std::filesystem::path& path) {
  if (path.extension() != ".csv" && !is_npy(path)) {
    throw std::invalid_argument(path.string() + ": demonstration files are .csv or .npy");
  }
}
}  // namespace

DemonstrationSet read_demonstrations(const std::filesystem::path& path) {
  check_extension(path);
  return from_table(is_npy(path) ? read_npy_table(path) : read_csv_table(path), path.string());
}

void write_demonstrations(const DemonstrationSet& set, const std::filesystem::path& path) {
  OutputSet outputs;
  stage_demonstrations(set, path, outputs);
  outputs.commit();
}

void stage_demonstrations(const DemonstrationSet& set, const std::filesystem::path& path,
                          OutputSet& outputs) {
  check_extension(path);
  validate(set);
  const Table table = to_table(set);
  outputs.stage(path, [&](std::ostream& out) {
    if (is_npy(path)) {
      write_npy_table(table, {"demo"}, out);
    } else {
      write_csv_table(table, out);
    }
  });
}

}  // namespace birp::offline
