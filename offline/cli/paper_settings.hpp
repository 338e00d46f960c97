#pragma once

#include <offline/paper_experiments.hpp>
#include <vector>

#include "arguments.hpp"

namespace birp::cli {

// The options `birp paper` and `birp sweep` share (the fit and generation settings of the
// experiments), appended to `own`.
[[nodiscard]] std::vector<OptionSpec> paper_setting_options(std::vector<OptionSpec> own);
[[nodiscard]] offline::PaperSettings paper_settings(const Arguments& args);

}  // namespace birp::cli
