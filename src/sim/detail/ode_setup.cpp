#include "sim/detail/ode_setup.h"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace adam::sim::detail {

namespace {

constexpr std::size_t kKeptMessages = 8;
thread_local MessageCapture* t_capture = nullptr;

std::string format(int num, const char* msg, va_list ap) {
  char buf[512];
  std::vsnprintf(buf, sizeof buf, msg, ap);
  return "ODE message " + std::to_string(num) + ": " + buf;
}

void on_message(int num, const char* msg, va_list ap) {
  const std::string text = format(num, msg, ap);
  if (t_capture) record_message(text);
}

[[noreturn]] void on_fatal(int num, const char* msg, va_list ap) {
  const std::string text = format(num, msg, ap);
  std::fprintf(stderr, "adam: fatal error in the physics engine: %s\n", text.c_str());
  std::abort();
}

}  // namespace

void record_message(const std::string& text) {
  MessageCapture* c = t_capture;
  ++c->m_count;
  if (c->m_messages.size() < kKeptMessages) c->m_messages.push_back(text);
}

void ensure_ode_initialized() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dAllocateODEDataForThread(static_cast<unsigned>(dAllocateMaskAll));
    dSetMessageHandler(&on_message);
    dSetErrorHandler(&on_fatal);
    dSetDebugHandler(&on_fatal);
  });
}

MessageCapture::MessageCapture() : m_outer(t_capture) { t_capture = this; }
MessageCapture::~MessageCapture() { t_capture = m_outer; }

}  // namespace adam::sim::detail
