#include "app/stop_signals.hpp"

#include <signal.h>

#include <atomic>

namespace vesph::cli {
namespace {
std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free, "read in a signal handler");

void on_signal(int number) {
  received.store(number);
  ::signal(number, SIG_DFL);  // a second one ends the process the default way
}
}  // namespace

void install_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (int s : {SIGINT, SIGTERM, SIGUSR1}) ::sigaction(s, &action, nullptr);
}

int stop_signal() { return received.load(); }

}  // namespace vesph::cli
