#include "distinct_paths.hpp"

#include <system_error>

#include "arguments.hpp"

namespace birp::cli {
namespace {

bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code error;
  if (std::filesystem::exists(a, error) && std::filesystem::exists(b, error)) {
    return std::filesystem::equivalent(a, b, error);
  }
  // An output that does not exist yet: where it would be, symbolic links resolved.
  // (Absolute first: the weak form of a relative path with no existing prefix stays relative.)
  const std::filesystem::path x =
      std::filesystem::weakly_canonical(std::filesystem::absolute(a, error), error);
  const std::filesystem::path y =
      std::filesystem::weakly_canonical(std::filesystem::absolute(b, error), error);
  return !error && x == y;
}

}  // namespace

void require_distinct_outputs(const std::vector<NamedPath>& inputs,
                              const std::vector<NamedPath>& outputs) {
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const NamedPath& out = outputs[o];
    for (const NamedPath& in : inputs) {
      if (same_file(out.path, in.path)) {
        throw UsageError(out.option + " " + out.path.string() + " is the input " + in.option +
                         ": it would be overwritten");
      }
    }
    for (std::size_t p = 0; p < o; ++p) {
      if (same_file(out.path, outputs[p].path)) {
        throw UsageError(out.option + " and " + outputs[p].option + " are the same file " +
                         out.path.string());
      }
    }
  }
}

std::vector<NamedPath> given_paths(const Arguments& args,
                                   std::initializer_list<const char*> options) {
  std::vector<NamedPath> paths;
  for (const char* option : options) {
    if (args.given(option)) paths.push_back({option, args.value(option)});
  }
  return paths;
}

}  // namespace birp::cli
