#include <cstdio>
#include <iostream>
#include <memory>
#include <offline/frame_layout.hpp>
#include <offline/model_file.hpp>
#include <offline/model_summary.hpp>
#include <string>

#include <birp/crc32.hpp>

#include "arguments.hpp"
#include "commands.hpp"

namespace birp::cli {

namespace {

void print_vector(const char* name, const Eigen::VectorXd& v) {
  std::printf("%s [", name);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    std::printf("%s%.4g", i == 0 ? "" : ", ", v[i]);
  std::printf("]");
}

template <int D>
void print_section(const char* role, const offline::OfflinePhaseModel<D>& m,
                   const offline::OfflinePoseModel::Bases* bases, bool components) {
  std::printf("%s: %zu components, %zu frames\n", role, m.components, m.frames);
  for (std::size_t j = 0; j < m.frames; ++j)
    std::printf("  frame %zu: %s\n", j, offline::describe(m.frame[j], {}).c_str());
  if (!components) return;
  for (std::size_t k = 0; k < m.components; ++k) {
    const auto& c = m.component[k];
    std::printf("  component %zu: prior %.4f, phase mean %.4f, phase std %.4f\n", k, c.prior,
                c.phase_mean, std::sqrt(c.phase_variance));
    for (std::size_t j = 0; j < m.frames; ++j) {
      const offline::ComponentSummary summary = offline::summarize<D>(
          c.in_frame[j], c.phase_mean, bases == nullptr ? nullptr : &(*bases)[k][j]);
      std::printf("    frame %zu: ", j);
      print_vector("position at the phase mean", summary.position);
      print_vector(", std", summary.position_std);
      if (bases != nullptr) {
        print_vector(", orientation (x y z w)", summary.orientation.coeffs());
        print_vector(", std (deg)", summary.orientation_std_deg);
      }
      std::printf("\n");
    }
  }
}

template <typename Model>
int inspect(const offline::ModelFile& file, const std::string& source, bool components, bool json) {
  auto loaded = std::make_unique<Model>();  // large: not on the stack
  const Model& model = *loaded;
  offline::load_model(file, source, *loaded);
  if (json) {
    std::printf("%s\n", offline::model_summary_json(file, model, components).c_str());
    return 0;
  }
  const std::string label(model.label.data());
  std::printf("%s: valid birp model blob, format %d.%d, %zu bytes, CRC-32 %08x\n", source.c_str(),
              file.major, file.minor, file.bytes.size(),
              crc32(std::span<const std::byte>(file.bytes).first(file.bytes.size() - 4)));
  std::printf("label: \"%s\"\n", label.c_str());
  if (file.poses) {
    std::printf("state: poses (position and orientation, 12 tangent coordinates per hand)\n");
  } else {
    std::printf("position dimension D = %d (state 2D = %d)\n", file.dimension, 2 * file.dimension);
  }
  std::printf("timing: duration %.4f s, %u phase samples, time step %.6f s\n",
              model.timing.duration, model.timing.phase_samples, model.timing.time_step);
  std::printf("tracking: control cost %.4g, sigma_ctrl %.4g, precision bounds [%.4g, %.4g]\n",
              model.tracking.control_cost, model.tracking.sigma_ctrl, model.tracking.min_precision,
              model.tracking.max_precision);
  const char* names[] = {"left arm", "right arm"};
  for (std::size_t h = 0; h < 2; ++h) {
    print_section(names[h], arm_chart(model, h), arm_bases(model, h), components);
  }
  if (model.has_relative_model)
    print_section("relative motion", model.relative, nullptr, components);
  if (file.poses) {
    std::printf("birp-runtime runs position models only: this one is for birp generate\n");
    return 0;
  }
  const bool fits = offline::fits_runtime_capacity(model);
  std::printf("runtime default capacity (K <= %d, P <= %d): %s\n", offline::kRuntimeComponents,
              offline::kRuntimeFrames, fits ? "fits" : "EXCEEDED");
  return 0;
}

}  // namespace

int inspect_command(std::span<char* const> arguments) {
  Arguments args("birp inspect MODEL.birp [--components]",
                 "Validates a model blob with the runtime's validator (libbirp read_model_blob)\n"
                 "and prints its header, frames and, with --components, every component. Exit\n"
                 "status 1 and the reason (field, byte offset, section) if it is refused.",
                 {{"--components", "", "print every component's prior, phase and positions"},
                  {"--json", "", "print one JSON object instead of text"}},
                 1, 1);
  if (!args.parse(arguments)) return 0;
  const std::string source = args.positionals()[0];
  const offline::ModelFile file = offline::read_model_file(source);
  const bool components = args.given("--components");
  const bool json = args.given("--json");
  if (file.poses) {
    return inspect<offline::OfflineBimanualPoseModel>(file, source, components, json);
  }
  return file.dimension == 2 ? inspect<offline::OfflineModel<2>>(file, source, components, json)
                             : inspect<offline::OfflineModel<3>>(file, source, components, json);
}

}  // namespace birp::cli
