#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace birp::cli {

class Arguments;

// A path given on the command line, with the option (or argument) that gave it.
struct NamedPath {
  std::string option;  // "--output", "DEMOS"
  std::filesystem::path path;
};

// Throws UsageError, naming both, when an output would overwrite one of the command's inputs or
// another output: compared as files (the same file through any path, link or relative spelling),
// not as strings. Called before any work, so that nothing the user owns is lost.
void require_distinct_outputs(const std::vector<NamedPath>& inputs,
                              const std::vector<NamedPath>& outputs);

// The paths of those of `options` that were given.
[[nodiscard]] std::vector<NamedPath> given_paths(const Arguments& args,
                                                 std::initializer_list<const char*> options);

}  // namespace birp::cli
