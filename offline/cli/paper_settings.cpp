#include "paper_settings.hpp"

#include <offline/text_fields.hpp>

namespace birp::cli {

std::vector<OptionSpec> paper_setting_options(std::vector<OptionSpec> own) {
  const offline::PaperSettings d = offline::default_paper_settings();
  const auto text = [](double v) { return offline::format_number(v); };
  for (OptionSpec o : std::vector<OptionSpec>{
           {"--components", "K", "components per model", std::to_string(d.fit.em.components)},
           {"--regularizer", "L", "EM covariance regulariser", text(d.fit.em.regularizer)},
           {"--sigma-repr", "S", "weight of the relative frame", text(d.sigma_repr)},
           {"--sigma-ctrl", "S", "weight of the relative-motion cost",
            text(d.fit.tracking.sigma_ctrl)},
           {"--control-cost", "R", "acceleration cost r", text(d.fit.tracking.control_cost)}}) {
    own.push_back(std::move(o));
  }
  return own;
}

offline::PaperSettings paper_settings(const Arguments& args) {
  offline::PaperSettings s = offline::default_paper_settings();
  s.fit.em.components = args.integer("--components");
  s.fit.em.regularizer = args.number("--regularizer");
  s.sigma_repr = args.number("--sigma-repr");
  s.fit.tracking.sigma_ctrl = args.number("--sigma-ctrl");
  s.fit.tracking.control_cost = args.number("--control-cost");
  if (s.fit.em.components < 1 || s.fit.em.components > offline::kMaxComponents) {
    throw UsageError("--components must be in [1, " + std::to_string(offline::kMaxComponents) +
                     "]");
  }
  return s;
}

}  // namespace birp::cli
