#include "core/progress.h"

#include <cmath>
#include <ostream>

#include "core/numbers.h"

namespace adam::core {

std::string Progress::duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return std::to_string(s) + "s";
  if (s < 3600) return std::to_string(s / 60) + "m" + (s % 60 < 10 ? "0" : "") + std::to_string(s % 60) + "s";
  const long m = (s / 60) % 60;
  return std::to_string(s / 3600) + "h" + (m < 10 ? "0" : "") + std::to_string(m) + "m";
}

void Progress::update(int iteration, int iterations, double best, double evals_per_second, double eta_seconds) {
  show("iteration " + std::to_string(iteration) + "/" + std::to_string(iterations) + "  best " +
       core::format_fixed(best, 3) + " m  " + core::format_fixed(evals_per_second, 1) + " evals/s  ETA " +
       duration(eta_seconds));
}

void Progress::show(const std::string& line) {
  if (m_quiet) return;
  if (m_terminal) {
    m_out << "\r\033[K" << line << std::flush;
    m_open = true;
  } else {
    m_out << line << "\n" << std::flush;
  }
}

void Progress::say(const std::string& line) {
  if (m_quiet) return;
  finish();
  m_out << line << "\n" << std::flush;
}

void Progress::finish() {
  if (m_open) m_out << "\n" << std::flush;
  m_open = false;
}

}  // namespace adam::core
