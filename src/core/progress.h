#pragma once
// The progress of a run: one line rewritten in place on a terminal, plain lines
// otherwise (a log file, a pipe), nothing when quiet.

#include <iosfwd>
#include <string>

namespace adam::core {

class Progress {
 public:
  Progress(std::ostream& out, bool terminal, bool quiet) : m_out(out), m_terminal(terminal), m_quiet(quiet) {}

  /// "iteration 12/300  best 1.234 m  41.2 evals/s  ETA 4m12s"
  void update(int iteration, int iterations, double best, double evals_per_second, double eta_seconds);
  /// Any progress line, shown as update's are.
  void show(const std::string& line);
  /// A line of its own, after the progress line.
  void say(const std::string& line);
  /// Ends the progress line on a terminal.
  void finish();

  static std::string duration(double seconds);  ///< "4m12s", "1h03m", "9s"

 private:
  std::ostream& m_out;
  bool m_terminal;
  bool m_quiet;
  bool m_open = false;  ///< a progress line is on screen and not ended
};

}  // namespace adam::core
