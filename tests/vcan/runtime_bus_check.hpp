#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace birp::testing {

// A birp-runtime run's candump -L recording checked against the runtime's own log, with nothing
// of the project's decoders: identifiers, lengths and little-endian fields as CiA 301 / 402 lay
// them out, read from candump's text. In C++ rather than python so that it also runs in the
// arm64 VM, which has no python.
struct RuntimeBusCheck {
  std::vector<std::string> problems;
  std::size_t syncs = 0;
  std::size_t enabled_syncs = 0;      // SYNCs with every drive's latest controlword 0x000F
  std::size_t logged = 0;             // the log's controlled cycles
  std::size_t matched = 0;            // ... found on the bus in order
  std::vector<double> final_targets;  // rad, the last enabled SYNC's targets
};

// CURI's documented map (drivers/README.md): 2^19 increments per motor turn, 100:1 gear.
inline constexpr double kRecordedCountsPerRadian = 524288.0 * 100.0 / (2.0 * std::numbers::pi);

// One line of candump -L: "(seconds) interface ID#DATA" (classic) or "ID##F DATA" (FD), in
// upper-case hex. A parser of its own rather than std::regex, which GCC 12's sanitizer build
// cannot compile warning-free.
struct CandumpFrame {
  std::string ident;
  bool fd = false;
  std::vector<int> data;
};

inline std::optional<CandumpFrame> parse_candump_line(const std::string& line) {
  const auto hex_digit = [](char c) {
    return (c >= '0' && c <= '9') ? c - '0' : (c >= 'A' && c <= 'F') ? c - 'A' + 10 : -1;
  };
  const std::size_t close = line.find(") ");
  const std::size_t space = close == std::string::npos ? close : line.find(' ', close + 2);
  if (line.empty() || line[0] != '(' || space == std::string::npos) return std::nullopt;
  const std::string token = line.substr(space + 1);
  const std::size_t hash = token.find('#');
  if (hash == std::string::npos || hash == 0) return std::nullopt;
  CandumpFrame frame;
  frame.ident = token.substr(0, hash);
  for (const char c : frame.ident) {
    if (hex_digit(c) < 0) return std::nullopt;
  }
  std::string hex = token.substr(hash + 1);
  if (!hex.empty() && hex[0] == '#') {
    frame.fd = true;
    hex = hex.size() >= 2 ? hex.substr(2) : std::string();  // past the flags digit
  }
  if (hex.size() % 2 != 0) return std::nullopt;
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    const int high = hex_digit(hex[i]);
    const int low = hex_digit(hex[i + 1]);
    if (high < 0 || low < 0) return std::nullopt;
    frame.data.push_back(high * 16 + low);
  }
  return frame;
}

// logged_targets: the log's controlled cycles (operation enabled), their targets in rad.
// fault_node 0: an orderly run (bring-up, then disable in the reverse order); otherwise that
// drive sent the one EMCY and every other drive was quick-stopped.
inline RuntimeBusCheck check_runtime_recording(
    const std::string& candump_path, const std::vector<std::array<double, 7>>& logged_targets,
    int fault_node = 0) {
  constexpr int kNodes = 7;
  RuntimeBusCheck check;
  std::vector<std::pair<int, int>> nmt;                // (command, node)
  std::map<int, std::vector<int>> controlwords;        // node -> in order
  std::map<int, std::pair<int, std::int32_t>> latest;  // node -> (controlword, target)
  std::vector<std::array<std::pair<int, std::int32_t>, kNodes>> per_sync;
  std::set<int> enabled_seen;
  std::set<int> emcy;
  std::ifstream file(candump_path);
  for (std::string line; std::getline(file, line);) {
    const std::optional<CandumpFrame> frame = parse_candump_line(line);
    if (!frame) {
      check.problems.push_back("not a candump -L line: " + line);
      continue;
    }
    if (frame->ident.size() != 3 || frame->fd) continue;  // the markers (extended), FD frames
    const int id = static_cast<int>(std::strtol(frame->ident.c_str(), nullptr, 16));
    const std::vector<int>& b = frame->data;
    const auto u16 = [&](std::size_t at) { return b[at] | (b[at + 1] << 8); };
    if (id == 0x000 && b.size() == 2) {
      nmt.emplace_back(b[0], b[1]);
    } else if (id == 0x080 && b.empty()) {
      ++check.syncs;
      if (latest.size() == kNodes) {
        std::array<std::pair<int, std::int32_t>, kNodes> v{};
        for (int n = 1; n <= kNodes; ++n)
          v[static_cast<std::size_t>(n - 1)] = latest[n];
        per_sync.push_back(v);
      }
    } else if (id > 0x080 && id <= 0x080 + kNodes && b.size() == 8) {
      emcy.insert(id - 0x080);
    } else if (id > 0x200 && id <= 0x200 + kNodes && b.size() == 6) {
      const auto raw =
          static_cast<std::uint32_t>(u16(2)) | (static_cast<std::uint32_t>(u16(4)) << 16);
      const auto target = static_cast<std::int32_t>(raw);
      controlwords[id - 0x200].push_back(u16(0));
      latest[id - 0x200] = {u16(0), target};
    } else if (id > 0x180 && id <= 0x180 + kNodes && b.size() == 6) {
      if ((u16(0) & 0x6F) == 0x27) enabled_seen.insert(id - 0x180);
    }
  }

  const std::vector<int> bring_up{0x0000, 0x0006, 0x0007, 0x000F};
  for (int node = 1; node <= kNodes; ++node) {
    const std::string name = "node " + std::to_string(node) + ": ";
    std::vector<int> commands;
    for (const auto& [command, n] : nmt) {
      if (n == 0 || n == node) commands.push_back(command);
    }
    bool started = false;
    for (const int c : commands)
      started = started || c == 0x01;
    if (commands.empty() || commands.front() != 0x82 || !started || commands.back() != 0x80)
      check.problems.push_back(name + "NMT is not reset, start, ..., pre-operational");
    std::vector<int> changes;
    for (const int w : controlwords[node]) {
      if (changes.empty() || changes.back() != w) changes.push_back(w);
    }
    const bool brought_up =
        changes.size() >= 4 && std::equal(bring_up.begin(), bring_up.end(), changes.begin());
    bool ok = brought_up;
    if (fault_node == 0) {
      ok = changes == std::vector<int>{0x0000, 0x0006, 0x0007, 0x000F, 0x0007, 0x0006, 0x0000};
    } else if (node != fault_node) {
      ok = brought_up && changes.back() == 0x0002;  // quick stop
    }
    if (!ok) {
      std::string text = name + "controlword changes";
      for (const int w : changes) {
        text += ' ';  // appended piecewise: GCC 12 -O2 misreads " " + to_string() (-Wrestrict)
        text += std::to_string(w);
      }
      check.problems.push_back(text);
    }
    if (enabled_seen.count(node) == 0)
      check.problems.push_back(name + "never reported operation enabled");
  }
  if (fault_node == 0 ? !emcy.empty() : emcy != std::set<int>{fault_node})
    check.problems.push_back("EMCY from " + std::to_string(emcy.size()) + " nodes, expected " +
                             (fault_node == 0 ? "none" : "node " + std::to_string(fault_node)));

  // The log's targets (rad, to 1e-7 in its text: under 1 count) among the enabled SYNCs' ones.
  std::vector<std::array<std::int32_t, kNodes>> enabled;
  for (const auto& v : per_sync) {
    bool all = true;
    std::array<std::int32_t, kNodes> t{};
    for (std::size_t j = 0; j < kNodes; ++j) {
      all = all && v[j].first == 0x000F;
      t[j] = v[j].second;
    }
    if (all) enabled.push_back(t);
  }
  check.enabled_syncs = enabled.size();
  check.logged = logged_targets.size();
  std::size_t i = 0;
  for (const auto& want : logged_targets) {
    const auto differs = [&](const std::array<std::int32_t, kNodes>& got) {
      for (std::size_t j = 0; j < kNodes; ++j) {
        if (std::abs(got[j] - want[j] * kRecordedCountsPerRadian) > 1.0) return true;
      }
      return false;
    };
    while (i < enabled.size() && differs(enabled[i]))
      ++i;
    if (i == enabled.size()) break;
    ++check.matched;
  }
  if (check.logged == 0) check.problems.push_back("the runtime log has no controlled cycle");
  if (check.matched != check.logged)
    check.problems.push_back("only " + std::to_string(check.matched) + " of the log's " +
                             std::to_string(check.logged) +
                             " controlled cycles' targets are on the bus in order");
  if (enabled.empty()) {
    check.problems.push_back("no SYNC with every drive enabled");
  } else {
    for (const std::int32_t c : enabled.back())
      check.final_targets.push_back(c / kRecordedCountsPerRadian);
  }
  return check;
}

}  // namespace birp::testing
