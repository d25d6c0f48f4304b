#pragma once
// SIGINT and SIGTERM during a long run (issue 18, item 10): the handler only records the signal; the run
// polls between chunks, writes its checkpoint and throws Interrupted, which the command line turns into
// exit 128 + the signal number (130 for Ctrl-C, 143 for SIGTERM), the shell's convention. A second
// signal of the same kind ends the process at once (the handler is reset after the first).
#include <exception>
#include <string>

namespace wallforce {

/// Makes SIGINT and SIGTERM recorded rather than fatal, for commands whose runs poll interrupt_signal().
void catch_interrupts();

/// The signal received since catch_interrupts(), or 0.
int interrupt_signal();

/// A run stopped on a signal after writing its checkpoint. Not a runtime_error, so that the handlers that
/// turn a run's failures into RunFailure let it through.
class Interrupted : public std::exception {
 public:
  Interrupted(int signal, std::string message) : signal_(signal), message_(std::move(message)) {}
  const char* what() const noexcept override { return message_.c_str(); }
  int signal() const { return signal_; }
  int exit_code() const { return 128 + signal_; }

 private:
  int signal_;
  std::string message_;
};

/// Throws Interrupted with `what_was_kept` (e.g. where the checkpoint is) if a signal was received.
void throw_if_interrupted(const std::string& what_was_kept);

}  // namespace wallforce
