#include "progress.hpp"

#include <iostream>
#include <unistd.h>

namespace birp::cli {

Progress::Progress() : terminal_(isatty(STDERR_FILENO) != 0) {}

void Progress::update(const std::string& line) {
  if (!terminal_) return;
  std::cerr << "\r" << line << std::string(width_ > line.size() ? width_ - line.size() : 0, ' ')
            << std::flush;
  width_ = line.size();
}

void Progress::done(const std::string& line) {
  if (terminal_ && width_ > 0) {
    std::cerr << "\r" << std::string(width_, ' ') << "\r";
  }
  width_ = 0;
  std::cerr << line << "\n";
}

}  // namespace birp::cli
