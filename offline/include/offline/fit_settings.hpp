#pragma once

#include <offline/frame_layout.hpp>
#include <offline/model_fitting.hpp>
#include <stdexcept>
#include <string>

namespace birp::offline {

// A fit setting outside its range. `setting` is its name as `birp fit`'s option spells it,
// without the dashes ("max-iterations"); what() is "<setting> must be <rule>".
struct InvalidSetting : std::invalid_argument {
  InvalidSetting(std::string name, const std::string& rule)
      : std::invalid_argument(name + " must be " + rule), setting(std::move(name)) {}
  std::string setting;
};

// What the blob's validator would refuse only after the whole EM run (docs/model-blob.md), and
// capacities: throws InvalidSetting before anything is read or fitted.
void check_fit_options(const FitOptions& options, double sigma_repr);

// The label `birp fit` stores unless given one: "birp fit repr K=5".
[[nodiscard]] std::string default_fit_label(Coordination coordination, int components);

}  // namespace birp::offline
