#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace birp::offline {

// The comma-separated fields of one line, without surrounding spaces or a trailing '\r'.
[[nodiscard]] std::vector<std::string_view> split_fields(std::string_view line,
                                                         char separator = ',');

// A finite number as written by a person or a program ("1", "-2.5e-3"); false when the whole
// field is not one (empty, garbage, trailing characters, nan, inf, out of range).
[[nodiscard]] bool parse_number(std::string_view field, double& out);

// The shortest text that reads back as exactly `value`.
[[nodiscard]] std::string format_number(double value);

// "1,2,3" into exactly `count` numbers; throws std::invalid_argument naming `what`.
[[nodiscard]] std::vector<double> parse_numbers(std::string_view text, std::size_t count,
                                                const std::string& what);

}  // namespace birp::offline
