#include <fstream>
#include <offline/atomic_file.hpp>
#include <random>
#include <stdexcept>
#include <string>

namespace birp::offline {

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  std::random_device entropy;
  const std::filesystem::path temporary =
      path.string() + ".tmp" + std::to_string(entropy() % 1000000U);
  try {
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error("cannot create " + temporary.string());
      write(out);
      out.flush();
      if (!out) throw std::runtime_error("writing " + temporary.string() + " failed");
    }
    std::filesystem::rename(temporary, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

void write_bytes_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace birp::offline
