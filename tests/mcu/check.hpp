#pragma once

#include <span>

#include <birp/status.hpp>

// The check harness of the emulated-MCU image: a check is one function that computes on the
// target and reports through a Checker; checks_main.cpp lists them.

namespace birp::mcu {

class Checker {
 public:
  // Each prints one line, with the value it judged; a false one counts as a failure.
  bool at_most(const char* what, double value, double bound);
  bool status(const char* what, Status got, Status expected);
  bool holds(const char* what, bool condition);

  [[nodiscard]] int failures() const { return failures_; }

 private:
  bool record(bool passed);

  int failures_ = 0;
};

struct Check {
  const char* name;
  void (*run)(Checker&);
};

// Runs every check, prints a PASS or FAIL line for each and a summary; returns how many failed.
[[nodiscard]] int run_checks(std::span<const Check> checks);

}  // namespace birp::mcu
