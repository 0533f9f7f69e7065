#pragma once
// Stopping when asked. The command line turns SIGINT and SIGTERM into a flag (app's
// InterruptGuard); long work anywhere checks it between units and stops cleanly, leaving
// nothing half-written. Files being written register their temp names here, so that a
// second signal, which ends the process at once, can still remove them.
//
// NOTE: the flag and the registry are process-wide and async-signal-safe; a process has
// one of each. A plugin (a shared library with its own copy of core) is handed its host's
// with use_interrupt_state, so that both see the same.

#include <string>

namespace adam::core {

/// The flag and the registry of this copy of core (opaque).
struct InterruptState;
/// The state this copy of core uses: its own, or the one given to use_interrupt_state.
InterruptState* interrupt_state();
/// Uses `host` (another copy's interrupt_state()) from now on; call before any other use.
void use_interrupt_state(InterruptState* host);

/// Whether SIGINT or SIGTERM asked the process to stop.
bool interrupted();
/// The signal that did, 0 if none.
int interrupt_signal();
/// Called by the signal handler (async-signal-safe).
void raise_interrupt(int signal_number);
/// Forgets an earlier request (a new command starts).
void clear_interrupt();

/// Registers a temp file's path for as long as it lives (move-only).
class TempFileMark {
 public:
  explicit TempFileMark(const std::string& path);
  ~TempFileMark();
  TempFileMark(TempFileMark&& other) noexcept;
  TempFileMark& operator=(TempFileMark&&) = delete;
  TempFileMark(const TempFileMark&) = delete;
  TempFileMark& operator=(const TempFileMark&) = delete;

 private:
  int m_slot = -1;  ///< -1: nothing registered (all slots busy, or moved from)
};

/// Unlinks every registered temp file; async-signal-safe. Returns how many it removed.
int remove_registered_temp_files();

}  // namespace adam::core
