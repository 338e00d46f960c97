#include "console.hpp"

#include <array>
#include <cmath>

#include "semihosting.hpp"

namespace birp::mcu {
namespace {

// Writes the decimal digits of value backwards from `end`; returns the first digit.
char* format_decimal(std::uint64_t value, char* end) {
  *--end = '\0';
  do {
    *--end = static_cast<char>('0' + value % 10U);
    value /= 10U;
  } while (value != 0U);
  return end;
}

}  // namespace

void print(const char* text) {
  write(text);
}

void print_count(std::uint64_t value) {
  std::array<char, 24> buffer{};
  write(format_decimal(value, buffer.data() + buffer.size()));
}

void print_scientific(double value) {
  if (std::isnan(value)) return write("nan");
  if (value < 0.0) {
    write("-");
    value = -value;
  }
  if (std::isinf(value)) return write("inf");
  int exponent = 0;
  if (value != 0.0) {
    for (; value >= 10.0; value /= 10.0)
      ++exponent;
    for (; value < 1.0; value *= 10.0)
      --exponent;
  }
  auto digits = static_cast<unsigned>(value * 100.0 + 0.5);  // 100..1000
  if (digits >= 1000U) {
    digits /= 10U;
    ++exponent;
  }
  const std::array<char, 6> mantissa{
      static_cast<char>('0' + digits / 100U), '.', static_cast<char>('0' + digits / 10U % 10U),
      static_cast<char>('0' + digits % 10U),  'e', '\0'};
  write(mantissa.data());
  if (exponent < 0) write("-");
  print_count(static_cast<std::uint64_t>(exponent < 0 ? -exponent : exponent));
}

}  // namespace birp::mcu
