#include <cstring>
#include <offline/model_file.hpp>
#include <offline/whole_file.hpp>
#include <stdexcept>

#include <birp/model_blob_format.hpp>

namespace birp::offline {

std::filesystem::path model_task_path(const std::filesystem::path& model) {
  return std::filesystem::path(model).replace_extension(".task.json");
}

ModelFile parse_model_file(std::vector<std::byte> bytes, const std::string& source) {
  ModelFile file{std::move(bytes), 0};
  const auto& b = file.bytes;
  if (b.size() <= blob::kDimensionOffset ||
      std::memcmp(b.data() + blob::kMagicOffset, blob::kMagic.data(), blob::kMagic.size()) != 0) {
    throw InvalidBlob({Status::BadMagic, blob::kMagicOffset, "magic"},
                      source + ": " + to_string(Status::BadMagic));
  }
  file.dimension = std::to_integer<int>(b[blob::kDimensionOffset]);
  if (b.size() > blob::kStateOffset) {
    file.major = std::to_integer<int>(b[blob::kVersionMajorOffset]) |
                 std::to_integer<int>(b[blob::kVersionMajorOffset + 1]) << 8;
    file.minor = std::to_integer<int>(b[blob::kVersionMinorOffset]) |
                 std::to_integer<int>(b[blob::kVersionMinorOffset + 1]) << 8;
    file.poses =
        file.major == blob::kVersionMajor &&
        b[blob::kStateOffset] == std::byte{static_cast<std::uint8_t>(blob::StateKind::Poses)};
  }
  if (file.dimension != 2 && file.dimension != 3) {
    throw InvalidBlob({Status::DimensionMismatch, blob::kDimensionOffset, "dimension"},
                      source + ": position dimension " + std::to_string(file.dimension) +
                          " (this tool handles 2 and 3)");
  }
  return file;
}

ModelFile read_model_file(const std::filesystem::path& path) {
  const std::string text = read_whole_file(path);
  std::vector<std::byte> bytes(text.size());
  std::memcpy(bytes.data(), text.data(), text.size());
  return parse_model_file(std::move(bytes), path.string());
}

std::string describe(const BlobReport& report) {
  std::string out = std::string("invalid model blob: ") + to_string(report.status) + ", field '" +
                    report.field + "' at byte " + std::to_string(report.offset);
  if (report.section >= 0) out += ", section " + std::to_string(report.section);
  if (report.component >= 0) out += ", component " + std::to_string(report.component);
  if (report.frame >= 0) out += ", frame " + std::to_string(report.frame);
  return out;
}

}  // namespace birp::offline
