#pragma once

#include <cstdint>

// Text output of the images over semihosting, without printf (newlib's stdio allocates).

namespace birp::mcu {

void print(const char* text);
void print_count(std::uint64_t value);
// Three significant digits in scientific notation (1.23e-07), or nan / inf.
void print_scientific(double value);

}  // namespace birp::mcu
