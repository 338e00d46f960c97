#pragma once

#include <cstddef>
#include <filesystem>
#include <offline/model_capacity.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include <birp/model_blob_reader.hpp>

namespace birp::offline {

// A refused blob: what() is "<source>: invalid model blob: ..." (describe()), `report` the
// validator's finding.
struct InvalidBlob : std::runtime_error {
  InvalidBlob(const BlobReport& found, const std::string& message)
      : std::runtime_error(message), report(found) {}
  BlobReport report;
};

// A model blob's bytes, format version, position dimension (byte 20) and kind (byte 23 of a 2.0
// blob), read before choosing the instantiation.
struct ModelFile {
  std::vector<std::byte> bytes;
  int dimension = 0;
  int major = 0;
  int minor = 0;
  bool poses = false;  // a pose model (format 2.0, state 1)
};
// Throws InvalidBlob, prefixed with `source`, for bytes that are not a blob or whose dimension is
// not 2 or 3 (the full check is load_model's).
[[nodiscard]] ModelFile parse_model_file(std::vector<std::byte> bytes, const std::string& source);
// The same for a file; also throws std::runtime_error for unreadable files.
[[nodiscard]] ModelFile read_model_file(const std::filesystem::path& path);

// Where `birp fit` writes a model's task file unless told otherwise: MODEL.task.json.
[[nodiscard]] std::filesystem::path model_task_path(const std::filesystem::path& model);

// "checksum (BadChecksum) at byte 2084" style text of a refused blob.
[[nodiscard]] std::string describe(const BlobReport& report);

// The blob validated into `model` (an OfflineModel<D> or OfflineBimanualPoseModel); throws
// InvalidBlob.
template <typename Model>
void load_model(const ModelFile& file, const std::string& source, Model& model) {
  const BlobReport report = read_model_blob(file.bytes, model);
  if (!is_ok(report.status)) throw InvalidBlob(report, source + ": " + describe(report));
}
template <int D>
[[nodiscard]] OfflineModel<D> load_model(const ModelFile& file, const std::string& source) {
  OfflineModel<D> model;
  load_model(file, source, model);
  return model;
}

}  // namespace birp::offline
