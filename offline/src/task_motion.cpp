#include <offline/task_motion.hpp>
#include <offline/text_fields.hpp>

namespace birp::offline {

std::string describe_generation_failure(GenerationMode mode, Status status) {
  std::string text =
      std::string("generation (") + to_string(mode) + ") failed: " + birp::to_string(status);
  if (status == Status::InvalidArgument || status == Status::NonFinite) {
    text.append(
            " (does the model support this mode and task, and are the task and the leader "
            "within ")
        .append(format_number(kMaxPlausiblePosition))
        .append(" of the origin?)");
  }
  return text;
}

template Status generate_task_motion<2>(const OfflineModel<2>&, Task, const GenerationOptions&,
                                        const Trajectory*, GeneratedMotion<2>&);
template Status generate_task_motion<3>(const OfflineModel<3>&, Task, const GenerationOptions&,
                                        const Trajectory*, GeneratedMotion<3>&);

}  // namespace birp::offline
