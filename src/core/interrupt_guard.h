#pragma once
// Ctrl-C and SIGTERM during a command: the first one raises core's interrupt flag, which
// long work checks between units of work (it then stops cleanly, removing what it had not
// finished, or saving a checkpoint); a second one removes the registered temp files and
// ends the process at once.

#include <string>

namespace adam::core {

class InterruptGuard {
 public:
  InterruptGuard();   ///< installs the handlers
  ~InterruptGuard();  ///< restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// A line written to stderr the moment the first signal arrives, for a process that may
  /// be killed before it gets to say anything (an MPI job stopped by its launcher).
  void say_at_once(const std::string& line);

  static bool interrupted();
  static int signal_number();  ///< the signal that raised the flag, 0 if none
};

/// "interrupted" or "stopped by SIGTERM", for messages.
std::string interrupt_name(int signal_number);

}  // namespace adam::core
