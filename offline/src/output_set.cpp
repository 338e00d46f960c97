#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <fstream>
#include <offline/output_set.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace birp::offline {

namespace {

// The temporaries a signal handler must remove, in memory it can read without allocating: a
// path is copied in before its slot is marked ready, and unmarked before the slot is reused.
struct TemporarySlot {
  std::atomic<bool> taken{false};
  std::atomic<bool> ready{false};
  std::array<char, 4096> path{};
};
std::array<TemporarySlot, 64> g_temporaries;

std::size_t remember(const std::filesystem::path& temporary) {
  const std::string& text = temporary.native();
  if (text.size() >= TemporarySlot{}.path.size()) {
    throw std::runtime_error(text + ": path too long for an output");
  }
  for (std::size_t i = 0; i < g_temporaries.size(); ++i) {
    bool expected = false;
    if (!g_temporaries[i].taken.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_temporaries[i].path.data(), text.c_str(), text.size() + 1);
    g_temporaries[i].ready.store(true);
    return i;
  }
  throw std::runtime_error("more than 64 outputs staged at once");
}

void forget(std::size_t slot) {
  g_temporaries[slot].ready.store(false);
  g_temporaries[slot].taken.store(false);
}

constexpr std::array<int, 3> kCleanedSignals{SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_temporaries_and_die(int signal) {
  for (TemporarySlot& slot : g_temporaries) {
    if (slot.ready.load()) (void)::unlink(slot.path.data());
  }
  std::signal(signal, SIG_DFL);
  (void)std::raise(signal);
}

// Holds back the cleaned signals for its lifetime: they arrive once the renames are done.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t held;
    sigemptyset(&held);
    for (const int s : kCleanedSignals)
      sigaddset(&held, s);
    (void)sigprocmask(SIG_BLOCK, &held, &previous_);
  }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;
  ~SignalsHeld() { (void)sigprocmask(SIG_SETMASK, &previous_, nullptr); }

 private:
  sigset_t previous_{};
};

}  // namespace

OutputSet::~OutputSet() {
  discard();
}

void OutputSet::discard() {
  for (const Staged& s : staged_) {
    std::error_code ignored;
    std::filesystem::remove(s.temporary, ignored);
    forget(s.slot);
  }
  staged_.clear();
}

void OutputSet::stage(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write) {
  std::random_device entropy;
  const std::filesystem::path temporary =
      path.string() + ".tmp" + std::to_string(entropy() % 1000000U);
  staged_.push_back({path, temporary, remember(temporary)});
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create " + temporary.string());
    write(out);
    out.flush();
    if (!out) throw std::runtime_error("writing " + temporary.string() + " failed");
  } catch (...) {
    discard();
    throw;
  }
}

void OutputSet::stage_bytes(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  stage(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  });
}

void OutputSet::commit() {
  const SignalsHeld held;
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    std::error_code error;
    std::filesystem::rename(staged_[i].temporary, staged_[i].path, error);
    if (error) {
      std::string written;
      for (std::size_t k = 0; k < i; ++k)
        written += (k == 0 ? "" : ", ") + staged_[k].path.string();
      const std::string what = "cannot write " + staged_[i].path.string() + ": " + error.message() +
                               (i == 0 ? "" : " (written before it: " + written + ")");
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
      discard();
      throw std::runtime_error(what);
    }
    forget(staged_[i].slot);
  }
  staged_.clear();
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  OutputSet outputs;
  outputs.stage(path, write);
  outputs.commit();
}

void write_bytes_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  OutputSet outputs;
  outputs.stage_bytes(path, bytes);
  outputs.commit();
}

void remove_temporaries_on_signals() {
  for (const int s : kCleanedSignals) {
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_die;
    sigemptyset(&action.sa_mask);
    (void)sigaction(s, &action, nullptr);
  }
}

}  // namespace birp::offline
