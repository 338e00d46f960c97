#include <algorithm>
#include <offline/fit_settings.hpp>
#include <offline/model_capacity.hpp>

#include <birp/model_blob_format.hpp>

namespace birp::offline {

void check_fit_options(const FitOptions& options, double sigma_repr) {
  const auto require = [](bool ok, const char* setting, const std::string& rule) {
    if (!ok) throw InvalidSetting(setting, rule);
  };
  require(options.em.components >= 1 && options.em.components <= kMaxComponents, "components",
          "in [1, " + std::to_string(kMaxComponents) + "]");
  require(
      options.label.size() < BimanualModel<double, 2, 1, 1>::kLabelSize, "label",
      "shorter than " + std::to_string(BimanualModel<double, 2, 1, 1>::kLabelSize) + " characters");
  require(std::all_of(options.label.begin(), options.label.end(),
                      [](char c) { return c >= ' ' && c <= '~'; }),
          "label", "printable ASCII");
  require(options.samples >= 2 && options.samples <= 65535, "samples", "in [2, 65535]");
  require(options.em.regularizer >= 0.0, "regularizer", ">= 0");
  require(options.em.tolerance > 0.0, "tolerance", "> 0");
  require(options.em.max_iterations >= 1, "max-iterations", ">= 1");
  const TrackingParameters<double>& t = options.tracking;
  require(t.control_cost >= blob::kMinControlCost && t.control_cost <= blob::kMaxControlCost,
          "control-cost", "in [1e-9, 1e6]");
  require(t.sigma_ctrl >= 0.0 && t.sigma_ctrl <= blob::kMaxWeight, "sigma-ctrl", "in [0, 1e6]");
  require(t.min_precision >= blob::kMinPrecision && t.min_precision <= blob::kMaxPrecision,
          "min-precision", "in [1e-12, 1e12]");
  require(t.max_precision >= t.min_precision && t.max_precision <= blob::kMaxPrecision,
          "max-precision", "in [min-precision, 1e12]");
  require(sigma_repr > 0.0 && sigma_repr <= blob::kMaxWeight, "sigma-repr", "in (0, 1e6]");
}

OrientationSetting parse_orientation_setting(const std::string& name) {
  if (name == "auto") return OrientationSetting::Auto;
  if (name == "on") return OrientationSetting::On;
  if (name == "off") return OrientationSetting::Off;
  throw InvalidSetting("orientation", "auto, on or off, not '" + name + "'");
}

namespace {

// What generate and the runtime could not use.
void refuse_pose_model_in_control(Coordination coordination) {
  if (uses_relative_model(coordination)) {
    throw InvalidSetting("orientation",
                         "off for coordination ctrl or all: ctrl and all are positional (a pose "
                         "model coordinates by the relative frame: none or repr)");
  }
}

}  // namespace

void check_orientation_setting(OrientationSetting setting, Coordination coordination) {
  if (setting == OrientationSetting::On) refuse_pose_model_in_control(coordination);
}

bool learns_orientation(OrientationSetting setting, Coordination coordination,
                        const DemonstrationSet& set) {
  const bool available = set.dimension == 3 && set.has_orientation;
  if (setting == OrientationSetting::Off || (setting == OrientationSetting::Auto && !available)) {
    return false;
  }
  if (!available) {
    throw InvalidSetting("orientation",
                         "off or auto: the demonstrations carry no hand orientations (3-D with "
                         "quaternions needed)");
  }
  refuse_pose_model_in_control(coordination);
  return true;
}

std::string default_fit_label(Coordination coordination, int components) {
  return std::string("birp fit ") + to_string(coordination) + " K=" + std::to_string(components);
}

}  // namespace birp::offline
