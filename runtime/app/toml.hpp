#pragma once

// toml++ as the runtime reads its configuration. Debian 12's toml++ 3.3 asserts a precondition
// that malformed input breaks (a table header such as "[[[1]]]", found by the runtime_settings
// fuzz target; fixed upstream, marzer/tomlplusplus#301): in a debug build the assertion aborts the
// program, in an NDEBUG build with clang it is __builtin_assume, undefined behaviour. The parser
// has an error for that input right after the assertion. So its assertions and assumptions are
// off here, in every build, as GCC's release builds have them: a bad file is refused with the
// parser's message. (Only runtime_config.cpp includes toml++; it also keeps non-ASCII text from
// the parser, for another defect of 3.3.)
#pragma push_macro("NDEBUG")
#undef NDEBUG
#define TOML_ASSERT(expr) static_cast<void>(0)
#include <toml++/toml.h>
#undef TOML_ASSERT
#pragma pop_macro("NDEBUG")
