#include "cycle_log_csv.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace birp::runtime::app {

namespace {

void write_arm_header(std::FILE* file, const char* prefix) {
  std::fprintf(file, ",%sarm_phase", prefix);
  for (const char* name :
       {"ref_x", "ref_y", "ref_z", "ref_vx", "ref_vy", "ref_vz", "cmd_x", "cmd_y", "cmd_z"}) {
    std::fprintf(file, ",%s%s", prefix, name);
  }
  for (int j = 1; j <= 7; ++j)
    std::fprintf(file, ",%starget_q%d", prefix, j);
  for (int j = 1; j <= 7; ++j)
    std::fprintf(file, ",%smeasured_q%d", prefix, j);
}

void write_arm(std::FILE* file, const ArmRecord& arm) {
  std::fprintf(file, ",%s", to_string(arm.phase));
  for (const double v : arm.reference)
    std::fprintf(file, ",%.6f", v);
  for (const double v : arm.commanded)
    std::fprintf(file, ",%.6f", v);
  for (const double v : arm.targets)
    std::fprintf(file, ",%.7f", v);
  for (const double v : arm.measured)
    std::fprintf(file, ",%.7f", v);
}

}  // namespace

bool write_cycle_log_csv(const std::string& path, std::span<const CycleRecord> records,
                         const CycleLogColumns& columns) {
  const std::string temporary = path + ".partial";
  std::FILE* file = std::fopen(temporary.c_str(), "w");
  if (file == nullptr) {
    std::fprintf(stderr, "error: cannot write %s: %s\n", temporary.c_str(), std::strerror(errno));
    return false;
  }
  const bool both = columns.arm[0] && columns.arm[1];
  const std::array<const char*, 2> prefix{both ? "left_" : "", both ? "right_" : ""};
  std::fputs("time_s,phase,status", file);
  if (columns.leader) std::fputs(",leader_fresh,leader_x,leader_y,leader_z", file);
  for (std::size_t a = 0; a < 2; ++a) {
    if (columns.arm[a]) write_arm_header(file, prefix[a]);
  }
  std::fputs(",compute_us,loop_us\n", file);
  for (const CycleRecord& r : records) {
    std::fprintf(file, "%.9f,%.6f,%s", 1e-9 * static_cast<double>(r.time_ns), r.phase,
                 to_string(r.status));
    if (columns.leader) {
      std::fprintf(file, ",%d", r.leader_fresh ? 1 : 0);
      for (const double v : r.leader)
        std::fprintf(file, ",%.6f", v);
    }
    for (std::size_t a = 0; a < 2; ++a) {
      if (columns.arm[a]) write_arm(file, r.arm[a]);
    }
    std::fprintf(file, ",%.3f,%.3f\n", 1e-3 * r.compute_ns, 1e-3 * r.loop_ns);
  }
  const bool written = std::ferror(file) == 0;
  if (std::fclose(file) != 0 || !written || std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::fprintf(stderr, "error: writing %s failed: %s\n", path.c_str(), std::strerror(errno));
    std::remove(temporary.c_str());
    return false;
  }
  return true;
}

}  // namespace birp::runtime::app
