#pragma once

#include <array>
#include <offline/demonstration.hpp>
#include <offline/task.hpp>
#include <string>
#include <vector>

#include <birp/phase_model.hpp>

namespace birp::offline {

// The coordination methods of the paper (method.md section 6): `none`, two independent arms;
// `repr`, the relative frame in each arm's representation; `ctrl`, a relative-motion model for
// the coordinated controller; `all`, both.
enum class Coordination { None, Representation, Control, All };

[[nodiscard]] Coordination parse_coordination(const std::string& name);  // none|repr|ctrl|all
[[nodiscard]] const char* to_string(Coordination coordination);
[[nodiscard]] bool uses_relative_frame(Coordination coordination);
[[nodiscard]] bool uses_relative_model(Coordination coordination);

// Which frames each model of a fit has, and the objects they refer to.
struct FrameLayout {
  std::array<std::vector<ModelFrame<double>>, 2> arm;  // indexed by birp::index(Arm)
  std::vector<ModelFrame<double>> relative;            // the relative-motion model's; empty: none
  std::vector<ObjectSpec> objects;                     // ModelFrame::object indexes this
};

// From comma-separated lists. Arm frames: start, end, relative, OBJECT or OBJECT@end (an object of
// the demonstrations at their first or last sample). Relative-motion frames: relative_start,
// relative_end, OBJECT, OBJECT@end. `repr` and `all` add the relative frame to each arm that
// lacks it (weight sigma_repr; an explicit `relative` also gets it, so a leader-follower model
// is `none` with `relative` in the follower's list); `ctrl` and `all` add the relative-motion
// model. Throws std::invalid_argument for unknown names, repeats or more than kMaxFrames frames.
[[nodiscard]] FrameLayout make_frame_layout(const std::string& left, const std::string& right,
                                            const std::string& relative, Coordination coordination,
                                            double sigma_repr, const DemonstrationSet& set);

// "start", "relative (weight 7)", "object 0 (box@end)", ... for reports.
[[nodiscard]] std::string describe(const ModelFrame<double>& frame,
                                   const std::vector<ObjectSpec>& objects);

}  // namespace birp::offline
