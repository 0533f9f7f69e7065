#pragma once
// Ctrl-C and SIGTERM during a long command: the first one only raises a flag that the
// command checks between units of work (it then saves and exits cleanly); a second one
// ends the process at once.

namespace adam::app {

class InterruptGuard {
 public:
  InterruptGuard();   ///< installs the handlers
  ~InterruptGuard();  ///< restores the previous ones
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  static bool interrupted();
  static int signal_number();  ///< the signal that raised the flag, 0 if none
};

}  // namespace adam::app
