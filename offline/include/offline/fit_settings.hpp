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

// Whether a fit learns the hands' orientations, a pose model (docs/model-blob.md, 2.0): on, off,
// or auto (when the demonstrations are 3-D and carry quaternions).
enum class OrientationSetting { Auto, On, Off };

// "auto", "on" or "off"; throws InvalidSetting("orientation", ...) for anything else.
[[nodiscard]] OrientationSetting parse_orientation_setting(const std::string& name);

// Before anything is read: orientation on with ctrl or all throws InvalidSetting (control-level
// coordination is positional).
void check_orientation_setting(OrientationSetting setting, Coordination coordination);

// Once the demonstrations are read: whether to fit a pose model. Throws InvalidSetting when on
// and they carry no hand orientations, or when auto would give a pose model with ctrl or all.
[[nodiscard]] bool learns_orientation(OrientationSetting setting, Coordination coordination,
                                      const DemonstrationSet& set);

// The label `birp fit` stores unless given one: "birp fit repr K=5".
[[nodiscard]] std::string default_fit_label(Coordination coordination, int components);

}  // namespace birp::offline
