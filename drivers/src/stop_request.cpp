#include <csignal>
#include <drivers/stop_request.hpp>

namespace birp::drivers {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;

void request_stop(int /*signal*/) {
  g_stop_requested = 1;
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

bool stop_requested() {
  return g_stop_requested != 0;
}

}  // namespace birp::drivers
