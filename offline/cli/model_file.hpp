#pragma once

#include <cstddef>
#include <filesystem>
#include <offline/model_capacity.hpp>
#include <string>
#include <vector>

#include <birp/model_blob_reader.hpp>

namespace birp::cli {

// A model blob's bytes and its position dimension (byte 20), read before choosing the
// instantiation; throws std::runtime_error for unreadable files and dimensions other than 2, 3.
struct ModelFile {
  std::vector<std::byte> bytes;
  int dimension = 0;
};
[[nodiscard]] ModelFile read_model_file(const std::filesystem::path& path);

// Where `birp fit` writes a model's task file unless told otherwise: MODEL.task.json.
[[nodiscard]] std::filesystem::path model_task_path(const std::filesystem::path& model);

// "checksum (BadChecksum) at byte 2084" style text of a refused blob.
[[nodiscard]] std::string describe(const BlobReport& report);

// The blob validated into the offline model; throws std::runtime_error with describe().
template <int D>
[[nodiscard]] offline::OfflineModel<D> load_model(const ModelFile& file,
                                                  const std::string& source) {
  offline::OfflineModel<D> model;
  const BlobReport report =
      read_model_blob<double, D, offline::kMaxComponents, offline::kMaxFrames>(file.bytes, model);
  if (!is_ok(report.status)) throw std::runtime_error(source + ": " + describe(report));
  return model;
}

}  // namespace birp::cli
