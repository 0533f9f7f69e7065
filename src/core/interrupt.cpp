#include "core/interrupt.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>

namespace adam::core {

namespace {

volatile std::sig_atomic_t g_signal = 0;

// a fixed table, so that the signal handler needs no allocation or lock
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2 };
std::array<std::atomic<int>, kSlots> g_state{};
std::array<std::array<char, kPathBytes>, kSlots> g_paths{};

}  // namespace

bool interrupted() { return g_signal != 0; }
int interrupt_signal() { return g_signal; }
void raise_interrupt(int signal_number) { g_signal = signal_number; }
void clear_interrupt() { g_signal = 0; }

TempFileMark::TempFileMark(const std::string& path) {
  if (path.size() >= kPathBytes) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_state[static_cast<std::size_t>(i)].compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_paths[static_cast<std::size_t>(i)].data(), path.c_str(), path.size() + 1);
    g_state[static_cast<std::size_t>(i)].store(kReady);
    m_slot = i;
    return;
  }
}

TempFileMark::~TempFileMark() {
  if (m_slot >= 0) g_state[static_cast<std::size_t>(m_slot)].store(kFree);
}

TempFileMark::TempFileMark(TempFileMark&& other) noexcept : m_slot(other.m_slot) { other.m_slot = -1; }

int remove_registered_temp_files() {
  int removed = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kSlots); ++i)
    if (g_state[i].load() == kReady && ::unlink(g_paths[i].data()) == 0) ++removed;
  return removed;
}

}  // namespace adam::core
