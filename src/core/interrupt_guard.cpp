#include "core/interrupt_guard.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <csignal>
#include <cstring>

#include "core/interrupt.h"

namespace adam::core {

namespace {

struct sigaction g_old_int, g_old_term;
std::array<char, 1024> g_at_once{};  // what the handler writes, as a C string
std::atomic<std::size_t> g_at_once_length{0};  // 0 while the text changes

void on_signal(int sig) {
  if (core::interrupted()) {  // asked twice: stop now
    core::remove_registered_temp_files();
    _exit(128 + sig);
  }
  core::raise_interrupt(sig);
  if (const std::size_t n = g_at_once_length.load(); n > 0) {
    const ssize_t ignored = ::write(STDERR_FILENO, g_at_once.data(), n);
    (void)ignored;
  }
}

}  // namespace

InterruptGuard::InterruptGuard() {
  core::clear_interrupt();
  g_at_once_length = 0;
  struct sigaction sa {};
  sa.sa_handler = &on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  g_at_once_length = 0;
}

void InterruptGuard::say_at_once(const std::string& line) {
  g_at_once_length = 0;
  const std::size_t n = std::min(line.size(), g_at_once.size() - 1);
  std::memcpy(g_at_once.data(), line.data(), n);
  g_at_once[n] = '\0';
  g_at_once_length = n;
}

bool InterruptGuard::interrupted() { return core::interrupted(); }
int InterruptGuard::signal_number() { return core::interrupt_signal(); }

std::string interrupt_name(int signal_number) {
  return signal_number == SIGTERM ? "stopped by SIGTERM" : "interrupted";
}

}  // namespace adam::core
