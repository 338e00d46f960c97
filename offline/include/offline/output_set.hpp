#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <span>
#include <vector>

namespace birp::offline {

// A command's output files, written as one unit. Each is staged complete and flushed in a
// temporary beside its path; commit() renames them all over their paths with SIGINT, SIGTERM and
// SIGHUP held back meanwhile. An error or one of those signals before the commit leaves every
// earlier file as it was and no temporary behind (once remove_temporaries_on_signals() ran);
// only SIGKILL or a power loss during the renames can leave some outputs new and others old (a
// rename is atomic per file, not across files). Throws std::runtime_error naming the path.
class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();  // removes the temporaries of a set not committed

  void stage(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
  void stage_bytes(const std::filesystem::path& path, std::span<const std::byte> bytes);
  void commit();

 private:
  struct Staged {
    std::filesystem::path path;
    std::filesystem::path temporary;
    std::size_t slot;  // in the signal handler's list of temporaries
  };
  void discard();
  std::vector<Staged> staged_;
};

// One output: an OutputSet of one file.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);
void write_bytes_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes);

// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove every staged temporary, then let
// the signal end the process as it would have. birp's main installs them first thing.
void remove_temporaries_on_signals();

}  // namespace birp::offline
