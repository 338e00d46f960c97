#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <drivers/bounded_file.hpp>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace birp::drivers {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a pipe";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every way out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

bool read_bounded_file(const char* path, std::size_t max_bytes, std::string& bytes,
                       std::string& error) {
  const std::string name(path);
  // O_NONBLOCK: opening a FIFO without a writer must not wait; it is refused just below.
  const Descriptor file{::open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  struct stat status {};
  if (file.fd < 0 || ::fstat(file.fd, &status) != 0) {
    const int cause = errno;  // before the strings below allocate
    error = "cannot open " + name + ": " + std::strerror(cause);
    return false;
  }
  if (!S_ISREG(status.st_mode)) {
    error = name + " is " + kind_of(status.st_mode) + ", not a file";
    return false;
  }
  // Compared in the widest type: st_size is 64 bits on 32-bit ARM too, size_t is not.
  if (static_cast<std::uintmax_t>(status.st_size) > max_bytes) {
    error = name + " is larger than " + std::to_string(max_bytes) + " bytes";
    return false;
  }
  std::string read(static_cast<std::size_t>(status.st_size), '\0');
  std::size_t have = 0;
  for (;;) {
    if (have == read.size()) {  // at the size fstat gave, or past it: the file grew
      if (have > max_bytes) break;
      read.resize(std::min(max_bytes + 1, std::max<std::size_t>(2 * have, 4096)));
    }
    const ssize_t got = ::read(file.fd, read.data() + have, read.size() - have);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int cause = errno;
      error = "cannot read " + name + ": " + std::strerror(cause);
      return false;
    }
    if (got == 0) break;
    have += static_cast<std::size_t>(got);
  }
  if (have > max_bytes) {
    error = name + " grew past " + std::to_string(max_bytes) + " bytes while it was read";
    return false;
  }
  read.resize(have);
  bytes = std::move(read);
  return true;
}

}  // namespace birp::drivers
