#pragma once
// ODE's process-wide set-up: dInitODE2 once, and its message handlers routed into the
// project's diagnostics instead of stderr.

#include <string>
#include <vector>

namespace adam::sim::detail {

/// dInitODE2 and the handlers, once per process (thread-safe).
void ensure_ode_initialized();

/// Adds one ODE message to the innermost live MessageCapture of this thread.
void record_message(const std::string& text);

/// Collects ODE's messages (warnings such as "LCP internal error") while alive; one at a
/// time per thread. ODE errors and debug failures are fatal: they are printed and the
/// process aborts, which a worker pool turns into a scored failure.
class MessageCapture {
 public:
  MessageCapture();
  ~MessageCapture();
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;
  const std::vector<std::string>& messages() const { return m_messages; }
  int count() const { return m_count; }

 private:
  friend void record_message(const std::string& text);
  std::vector<std::string> m_messages;  ///< the first few, verbatim
  int m_count = 0;
  MessageCapture* m_outer = nullptr;
};

}  // namespace adam::sim::detail
