#include "core/interrupt.hpp"

#include <csignal>
#include <cstring>

namespace wallforce {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void record_signal(int signal) { received = signal; }

}  // namespace

void catch_interrupts() {
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = record_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  for (int signal : {SIGINT, SIGTERM}) {
    struct sigaction before;
    // A signal the parent ignores stays ignored (nohup, a background job of a non-interactive shell).
    if (sigaction(signal, nullptr, &before) == 0 && before.sa_handler == SIG_IGN) continue;
    sigaction(signal, &action, nullptr);
  }
}

int interrupt_signal() { return received; }

void throw_if_interrupted(const std::string& what_was_kept) {
  if (const int s = received)
    throw Interrupted(s, std::string("stopped by ") + (s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : "a signal") +
                             ": " + what_was_kept);
}

}  // namespace wallforce
