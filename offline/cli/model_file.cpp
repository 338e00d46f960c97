#include "model_file.hpp"

#include <cstring>
#include <offline/whole_file.hpp>
#include <stdexcept>

#include <birp/model_blob_format.hpp>

namespace birp::cli {

std::filesystem::path model_task_path(const std::filesystem::path& model) {
  return std::filesystem::path(model).replace_extension(".task.json");
}

ModelFile read_model_file(const std::filesystem::path& path) {
  const std::string bytes = offline::read_whole_file(path);
  ModelFile file;
  file.bytes.resize(bytes.size());
  std::memcpy(file.bytes.data(), bytes.data(), bytes.size());
  if (bytes.size() <= blob::kDimensionOffset ||
      bytes.compare(blob::kMagicOffset, blob::kMagic.size(), blob::kMagic.data(),
                    blob::kMagic.size()) != 0) {
    throw std::runtime_error(path.string() + ": " + to_string(Status::BadMagic));
  }
  file.dimension = static_cast<unsigned char>(bytes[blob::kDimensionOffset]);
  if (file.dimension != 2 && file.dimension != 3) {
    throw std::runtime_error(path.string() + ": position dimension " +
                             std::to_string(file.dimension) + " (this tool handles 2 and 3)");
  }
  return file;
}

std::string describe(const BlobReport& report) {
  std::string out = std::string("invalid model blob: ") + to_string(report.status) + ", field '" +
                    report.field + "' at byte " + std::to_string(report.offset);
  if (report.section >= 0) out += ", section " + std::to_string(report.section);
  if (report.component >= 0) out += ", component " + std::to_string(report.component);
  if (report.frame >= 0) out += ", frame " + std::to_string(report.frame);
  return out;
}

}  // namespace birp::cli
