#pragma once

#include <string>

namespace birp::cli {

// Progress of long work on stderr: on a terminal each update overwrites the line; elsewhere
// (logs, CI) only the finishing lines appear.
class Progress {
 public:
  Progress();
  void update(const std::string& line);
  void done(const std::string& line);

 private:
  bool terminal_;
  std::size_t width_ = 0;
};

}  // namespace birp::cli
