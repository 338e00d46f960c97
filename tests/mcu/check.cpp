#include "check.hpp"

#include <cstddef>

#include "console.hpp"

namespace birp::mcu {

bool Checker::at_most(const char* what, double value, double bound) {
  print("    ");
  print(what);
  print(": ");
  print_scientific(value);
  print(" (at most ");
  print_scientific(bound);
  print(")");
  return record(value <= bound);  // false for NaN, as it should be
}

bool Checker::status(const char* what, Status got, Status expected) {
  print("    ");
  print(what);
  print(": ");
  print(to_string(got));
  if (got != expected) {
    print(" (expected ");
    print(to_string(expected));
    print(")");
  }
  return record(got == expected);
}

bool Checker::holds(const char* what, bool condition) {
  print("    ");
  print(what);
  return record(condition);
}

bool Checker::record(bool passed) {
  print(passed ? "\n" : "  <-- FAILED\n");
  if (!passed) ++failures_;
  return passed;
}

int run_checks(std::span<const Check> checks) {
  std::size_t failed = 0;
  for (const Check& check : checks) {
    print(check.name);
    print("\n");
    Checker checker;
    check.run(checker);
    const bool passed = checker.failures() == 0;
    print(passed ? "PASS " : "FAIL ");
    print(check.name);
    print("\n");
    if (!passed) ++failed;
  }
  print_count(checks.size());
  print(" checks, ");
  print_count(failed);
  print(" failed\n");
  return static_cast<int>(failed);
}

}  // namespace birp::mcu
