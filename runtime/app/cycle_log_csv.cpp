#include "cycle_log_csv.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace birp::runtime::app {

bool write_cycle_log_csv(const std::string& path, std::span<const CycleRecord> records) {
  const std::string temporary = path + ".partial";
  std::FILE* file = std::fopen(temporary.c_str(), "w");
  if (file == nullptr) {
    std::fprintf(stderr, "error: cannot write %s: %s\n", temporary.c_str(), std::strerror(errno));
    return false;
  }
  std::fputs(
      "time_s,phase,status,arm_phase,leader_fresh,leader_x,leader_y,leader_z,ref_x,ref_y,"
      "ref_z,ref_vx,ref_vy,ref_vz,cmd_x,cmd_y,cmd_z",
      file);
  for (int j = 1; j <= 7; ++j)
    std::fprintf(file, ",target_q%d", j);
  for (int j = 1; j <= 7; ++j)
    std::fprintf(file, ",measured_q%d", j);
  std::fputs(",compute_us,loop_us\n", file);
  for (const CycleRecord& r : records) {
    std::fprintf(file, "%.9f,%.6f,%s,%s,%d", 1e-9 * static_cast<double>(r.time_ns), r.phase,
                 to_string(r.status), to_string(r.arm_phase), r.leader_fresh ? 1 : 0);
    for (const double v : r.leader)
      std::fprintf(file, ",%.6f", v);
    for (const double v : r.reference)
      std::fprintf(file, ",%.6f", v);
    for (const double v : r.commanded)
      std::fprintf(file, ",%.6f", v);
    for (const double v : r.targets)
      std::fprintf(file, ",%.7f", v);
    for (const double v : r.measured)
      std::fprintf(file, ",%.7f", v);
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
