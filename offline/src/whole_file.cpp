#include <fstream>
#include <offline/whole_file.hpp>
#include <stdexcept>
#include <system_error>

namespace birp::offline {

std::string read_whole_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error) throw std::runtime_error("cannot open " + name + ": " + error.message());
  // A directory makes the stream's size nonsense (a bad_alloc), a device or a pipe may never end.
  if (status.type() == std::filesystem::file_type::directory) {
    throw std::runtime_error(name + " is a directory, not a file");
  }
  if (status.type() != std::filesystem::file_type::regular) {
    throw std::runtime_error(name + " is not a regular file (a device or a pipe?)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + name);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw std::runtime_error("cannot read " + name);
  if (static_cast<std::uintmax_t>(size) > kMaxInputFileBytes) {
    throw std::runtime_error(name + " is larger than " + std::to_string(kMaxInputFileBytes >> 20U) +
                             " MiB");
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0, std::ios::beg);
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (!in) throw std::runtime_error("cannot read " + name);
  return bytes;
}

}  // namespace birp::offline
