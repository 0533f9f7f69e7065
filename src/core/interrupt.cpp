#include "core/interrupt.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>

namespace adam::core {

namespace {

// a fixed table, so that the signal handler needs no allocation or lock
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };

}  // namespace

struct InterruptState {
  volatile std::sig_atomic_t signal = 0;
  std::array<std::atomic<int>, kSlots> state{};
  std::array<std::array<char, kPathBytes>, kSlots> paths{};
};

namespace {

InterruptState g_own;
InterruptState* g = &g_own;

}  // namespace

InterruptState* interrupt_state() { return g; }
void use_interrupt_state(InterruptState* host) { g = host ? host : &g_own; }

bool interrupted() { return g->signal != 0; }
int interrupt_signal() { return g->signal; }
void raise_interrupt(int signal_number) { g->signal = signal_number; }
void clear_interrupt() { g->signal = 0; }

TempFileMark::TempFileMark(const std::string& path) {
  if (path.size() >= kPathBytes) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g->state[static_cast<std::size_t>(i)].compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g->paths[static_cast<std::size_t>(i)].data(), path.c_str(), path.size() + 1);
    g->state[static_cast<std::size_t>(i)].store(kReady);
    m_slot = i;
    return;
  }
}

TempFileMark::~TempFileMark() {
  if (m_slot >= 0) g->state[static_cast<std::size_t>(m_slot)].store(kFree);
}

TempFileMark::TempFileMark(TempFileMark&& other) noexcept : m_slot(other.m_slot) { other.m_slot = -1; }

int remove_registered_temp_files() {
  int removed = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kSlots); ++i)
    if (g->state[i].load() == kReady && ::unlink(g->paths[i].data()) == 0) ++removed;
  return removed;
}

}  // namespace adam::core
